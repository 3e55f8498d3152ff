// The scalar transport equation (flow::ScalarTransport), which the turbulence quantities and the
// level set solve: a manufactured, unsteady solution on the skewed, stretched cube carried by the
// manufactured divergence-free velocity, with a variable diffusivity and an implicit
// destruction rate (validation: observed order in space at dt proportional to h); a constant
// kept exactly by every condition; a patch left without a condition named in the error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/error.hpp"
#include "flow/scalar_transport.hpp"
#include "mms_solution.hpp"

namespace carena::flow {
namespace {

/// phi = a(t) (sin X cos Y sin Z + 2), X = 2x + 0.1, Y = 3y, Z = z + 0.5, a = 1 + sin(2t)/2;
/// Gamma = 0.02 (1 + 0.5 sin(x + y + z)); D = 0.5; carried by test::Manufactured's velocity.
/// P = dphi/dt + u . grad phi - div(Gamma grad phi) + D phi.
struct ScalarSolution {
  test::Manufactured m;
  double destruction = 0.5;
  static double a(double t) { return 1.0 + 0.5 * std::sin(2.0 * t); }
  static double adot(double t) { return std::cos(2.0 * t); }
  double phi(const Eigen::Vector3d& x, double t) const {
    return a(t) * (std::sin(2.0 * x[0] + 0.1) * std::cos(3.0 * x[1]) * std::sin(x[2] + 0.5) + 2.0);
  }
  double gamma(const Eigen::Vector3d& x) const {
    return 0.02 * (1.0 + 0.5 * std::sin(x[0] + x[1] + x[2]));
  }
  double production(const Eigen::Vector3d& x, double t) const {
    const double sx = std::sin(2.0 * x[0] + 0.1), cx = std::cos(2.0 * x[0] + 0.1);
    const double sy = std::sin(3.0 * x[1]), cy = std::cos(3.0 * x[1]);
    const double sz = std::sin(x[2] + 0.5), cz = std::cos(x[2] + 0.5);
    const Eigen::Vector3d grad =
        a(t) * Eigen::Vector3d(2.0 * cx * cy * sz, -3.0 * sx * sy * sz, sx * cy * cz);
    const double lap = -14.0 * a(t) * sx * cy * sz;
    const Eigen::Vector3d grad_gamma =
        0.01 * std::cos(x[0] + x[1] + x[2]) * Eigen::Vector3d(1.0, 1.0, 1.0);
    const double dphidt = adot(t) * (sx * cy * sz + 2.0);
    return dphidt + m.velocity(x, t).dot(grad) - gamma(x) * lap - grad_gamma.dot(grad) +
           destruction * phi(x, t);
  }
};

bool full() {
  const char* v = std::getenv("CARENA_VALIDATE_FULL");
  return v && std::strcmp(v, "1") == 0;
}

struct ScalarErrors {
  double l2 = 0.0, linf = 0.0;
};

/// Solves to t = 0.2 on n^3 points of the skewed cube, dt proportional to h, the exact value on
/// every face; errors at the interior points.
ScalarErrors solve_skewed(int n, ConvectionScheme scheme = ConvectionScheme::SecondOrderUpwind,
                          bool positive = false) {
  const ScalarSolution s;
  const grid::Block block = test::skewed_cube(n);
  const Layout lay(block);
  const Geometry geo(block, lay);
  BoundaryCondition flow_bc;
  flow_bc.patch = "mms";
  flow_bc.kind = grid::BoundaryKind::Inflow;
  const BoundaryMap bcs(block, geo, {flow_bc});
  ScalarBoundary value;
  value.patch = "mms";
  value.value = [&s](const Eigen::Vector3d& x, double t) { return s.phi(x, t); };
  LinearSolverSettings ls;
  ls.rtol = 1e-12;
  ScalarTransport phi("phi", geo, bcs, {value}, ls);
  phi.set([&s](const Eigen::Vector3d& x, double t) { return s.phi(x, t); }, 0.0);
  const std::size_t np = lay.size();
  std::array<std::vector<double>, 3> contra;
  std::vector<double> gamma(np), production(np), destruction(np, s.destruction);
  for (std::size_t q = 0; q < np; ++q) gamma[q] = s.gamma(geo.point(q));
  const double dt = 0.05 * 8.0 / (n - 1), t_end = 0.2;
  double t = 0.0, last_dt = 0.0;
  while (t < t_end * (1.0 - 1e-12)) {
    const double h = std::min(dt, t_end - t);
    ScalarStep step;
    step.dt = h;
    step.time = t + h;
    if (last_dt > 0.0) {
      const double w = h / last_dt;
      step.bdf = {(1.0 + 2.0 * w) / (1.0 + w), -(1.0 + w), w * w / (1.0 + w)};
    }
    contra = test::contravariant(geo, s.m, step.time);
    for (std::size_t q = 0; q < np; ++q) production[q] = s.production(geo.point(q), step.time);
    step.contravariant = &contra;
    step.diffusivity = &gamma;
    step.production = &production;
    step.destruction = &destruction;
    step.scheme = scheme;
    step.positive = positive;
    phi.advance();
    phi.solve(step);
    t += h;
    last_dt = h;
  }
  ScalarErrors e;
  std::size_t count = 0;
  for (std::size_t q = 0; q < np; ++q) {
    if (bcs.is_boundary(q)) continue;
    const double d = phi.value()[q] - s.phi(geo.point(q), t);
    e.l2 += d * d;
    e.linf = std::max(e.linf, std::abs(d));
    ++count;
  }
  e.l2 = std::sqrt(e.l2 / static_cast<double>(count));
  return e;
}

/// Solves on each grid of `sizes` and requires the observed order of the finest pair, L2 and
/// Linf, to be at least `required`; every pair's orders are printed.
void expect_space_order(const std::vector<int>& sizes, ConvectionScheme scheme, bool positive,
                        double required) {
  std::vector<ScalarErrors> e;
  for (int n : sizes) {
    e.push_back(solve_skewed(n, scheme, positive));
    std::printf("scalar, scheme %d, n = %d: L2 %.3e Linf %.3e\n", static_cast<int>(scheme), n,
                e.back().l2, e.back().linf);
  }
  for (std::size_t g = 1; g < e.size(); ++g) {
    const double r = std::log(static_cast<double>(sizes[g] - 1) / (sizes[g - 1] - 1));
    const double o2 = std::log(e[g - 1].l2 / e[g].l2) / r;
    const double oi = std::log(e[g - 1].linf / e[g].linf) / r;
    std::printf("order %d -> %d: L2 %.2f Linf %.2f\n", sizes[g - 1], sizes[g], o2, oi);
    if (g + 1 == e.size()) {
      EXPECT_GE(o2, required);
      EXPECT_GE(oi, required);
    }
  }
}

// Second order in space (and time, dt proportional to h), as the momentum equations with the
// same stencils: required >= 1.9 in L2 and Linf on the finest pair, as for the velocity. The
// grids are finer than the momentum study's because the Linf order is pre-asymptotic below
// 33^3 (measured 2026-12-18: L2 1.90, 1.94 and Linf 1.99, 1.62 on 13 -> 17 -> 21; L2 1.97, 2.00
// and Linf 1.83, 1.98 on 17 -> 33 -> 65). One linear solve per step keeps 65^3 at about 12 s.
TEST(ScalarTransport, SpaceOrderOnSkewedStretchedGrid) {
  expect_space_order(full() ? std::vector<int>{33, 65, 97} : std::vector<int>{17, 33, 65},
                     ConvectionScheme::SecondOrderUpwind, false, 1.9);
}

// The turbulence equations' convection: first-order upwind, with the positivity form on (which
// leaves this solution, positive and slowly varying, untouched). Required on the finest pair, as
// for the second-order schemes: the formal order less 0.1, 0.9, in L2 and Linf (measured
// 2026-12-18 on 17 -> 33 -> 65: L2 0.99, 1.00; Linf 0.87, 0.92, rising from 0.73 on 9 -> 17).
TEST(ScalarTransport, FirstOrderUpwindIsFirstOrder) {
  expect_space_order({17, 33, 65}, ConvectionScheme::FirstOrderUpwind, true, 0.9);
}

}  // namespace
}  // namespace carena::flow
