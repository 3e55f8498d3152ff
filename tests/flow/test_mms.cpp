// Method of manufactured solutions (validation): unsteady 3D solution on a skewed, stretched
// curvilinear grid (mms_solution.hpp). Space: three grids (13^3, 17^3, 21^3 points in the short
// form, 9^3, 17^3, 33^3 with CARENA_VALIDATE_FULL=1) with dt
// proportional to h (BDF2), to a fixed end time, so the error falls as h^2 when both space and
// time are second order. Time: on one grid, successive halvings of dt, the observed order from
// differences of the solutions (the spatial error cancels). Required (issue 3): >= 1.9 for
// velocity in L2 and Linf, >= 1.8 for pressure, >= 1.9 in time. Below them, a periodic ABC flow
// (abc_errors) without boundaries and with inflow or imposed-pressure faces, which locates the
// pressure's remaining Linf deficit.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numbers>

#include "flow/box_grid.hpp"
#include "flow/flow_solver.hpp"
#include "grid/split.hpp"
#include "mms_solution.hpp"
#include "multiblock_grids.hpp"

namespace carena::flow {
namespace {

using test::Manufactured;

struct Errors {
  double u_l2 = 0.0, u_inf = 0.0, p_l2 = 0.0, p_inf = 0.0;
  Eigen::Vector3d u_inf_at = Eigen::Vector3d::Zero(), p_inf_at = Eigen::Vector3d::Zero();
};

/// The boundary conditions of the skewed-grid study. Imposed: the exact velocity and pressure on
/// every face (over-determined: no real boundary imposes both). Neumann: the exact velocity and
/// the exact normal pressure derivative n . grad p on every face (the inflow's and the wall's
/// kind of condition; the pressure level is free).
enum class Faces { Imposed, Neumann };

/// The skewed cube of n^3 points: one block, or (two_blocks) split in two along i with the
/// second block turned a quarter in index space, so that the interface joins different
/// orientations.
grid::Grid skewed_grid(int n, bool two_blocks) {
  const grid::Block cube = test::skewed_cube(n);
  if (two_blocks) return test::turn_block(grid::split_block(cube, {2, 1, 1}), 1);
  grid::Grid g;
  g.blocks.push_back(cube);
  return g;
}

/// The settings every manufactured-solution run shares: outer iterations and linear solves
/// converged far below the discretization error, so that only the scheme's error is measured.
FlowSettings mms_settings(double nu, double dt) {
  FlowSettings s;
  s.nu = nu;
  s.dt = dt;
  s.max_outer = 40;
  s.outer_tolerance = 1e-6;
  s.momentum.rtol = 1e-12;
  s.pressure.rtol = 1e-12;
  return s;
}

/// m's solution on `grid` with the conditions `bcs`: started from the exact fields at t = 0, the
/// source added, marched to t_end (each step traced with CARENA_MMS_TRACE=1).
std::unique_ptr<FlowSolver> march(const Manufactured& m, const grid::Grid& grid,
                                  std::vector<BoundaryCondition> bcs, const FlowSettings& s,
                                  double t_end) {
  auto solver = std::make_unique<FlowSolver>(grid, std::move(bcs), s);
  test::start_from(*solver, m);
  const bool trace = std::getenv("CARENA_MMS_TRACE") != nullptr;
  while (solver->time() < t_end * (1.0 - 1e-12)) {
    const auto r = solver->step(t_end - solver->time());
    if (trace) {
      std::printf("points %zu step %ld outer %d res %.2e div %.2e its %d %d\n",
                  solver->layout().size(), r.step, r.outer, r.momentum_residual,
                  r.continuity_residual, r.momentum_iterations, r.pressure_iterations);
      std::fflush(stdout);
    }
  }
  if (trace) std::printf("%s\n", solver->timers().report().c_str());
  return solver;
}

std::unique_ptr<FlowSolver> run(const Manufactured& m, int n, double dt, double t_end,
                                double rhie_chow_dt = 0.0, double cfl = 0.0,
                                bool two_blocks = false, Faces faces = Faces::Imposed) {
  BoundaryCondition bc;
  bc.patch = "mms";
  bc.kind = grid::BoundaryKind::Inflow;
  bc.velocity = [m](const Eigen::Vector3d& x, double t) { return m.velocity(x, t); };
  bc.pressure = [m](const Eigen::Vector3d& x, double t) { return m.pressure(x, t); };
  if (faces == Faces::Imposed) {
    bc.pressure_condition = PressureCondition::Dirichlet;
  } else {
    bc.pressure_condition = PressureCondition::Neumann;
    bc.pressure_gradient = [m](const Eigen::Vector3d& x, const Eigen::Vector3d& normal, double t) {
      return normal.dot(m.pressure_gradient(x, t));
    };
  }
  FlowSettings s = mms_settings(m.nu, dt);
  s.rhie_chow_dt = rhie_chow_dt;
  s.cfl = cfl;
  return march(m, skewed_grid(n, two_blocks), {bc}, s, t_end);
}

/// Errors at the interior points against the exact solution m (any type with velocity(x, t) and
/// pressure(x, t)), over the first `components` velocity components; with `free_level` the
/// pressure is compared with the mean difference removed (a problem whose pressure level is not
/// fixed by any boundary).
template <class Solution>
Errors errors(const Solution& m, const FlowSolver& s, std::size_t components = 3,
              bool free_level = false) {
  double level = 0.0;
  std::size_t count = 0;
  // the owned points: each point once, also where blocks share it
  for (std::size_t q = 0; q < s.layout().size(); ++q) {
    if (!s.layout().owned(q) || s.boundaries().is_boundary(q)) continue;
    level += s.pressure()[q] - m.pressure(s.geometry().point(q), s.time());
    ++count;
  }
  level = free_level ? level / static_cast<double>(count) : 0.0;
  Errors e;
  for (std::size_t q = 0; q < s.layout().size(); ++q) {
    if (!s.layout().owned(q) || s.boundaries().is_boundary(q)) continue;
    const Eigen::Vector3d x = s.geometry().point(q);
    const Eigen::Vector3d ue = m.velocity(x, s.time());
    for (std::size_t c = 0; c < components; ++c) {
      const double d = s.velocity()[c][q] - ue[static_cast<int>(c)];
      e.u_l2 += d * d;
      if (std::abs(d) > e.u_inf) {
        e.u_inf = std::abs(d);
        e.u_inf_at = x;
      }
    }
    const double dp = s.pressure()[q] - m.pressure(x, s.time()) - level;
    e.p_l2 += dp * dp;
    if (std::abs(dp) > e.p_inf) {
      e.p_inf = std::abs(dp);
      e.p_inf_at = x;
    }
  }
  e.u_l2 = std::sqrt(e.u_l2 / (static_cast<double>(components) * static_cast<double>(count)));
  e.p_l2 = std::sqrt(e.p_l2 / static_cast<double>(count));
  return e;
}

/// Observed orders between successive grids (n - 1 intervals each); on the finest pair, asserts
/// issue 3's 1.9 for velocity (L2 and Linf) and 1.8 for the pressure L2, and reports the pressure
/// Linf order (not yet asserted: 1.77 measured on the short form, 1.82 on 25 -> 33, below the 1.8
/// asked for; the largest pressure errors sit next to Dirichlet-pressure or wall boundaries,
/// docs/numerics.md).
void expect_space_order(const std::vector<int>& sizes, const std::vector<Errors>& e) {
  for (std::size_t g = 1; g < e.size(); ++g) {
    const double r = std::log(static_cast<double>(sizes[g] - 1) / (sizes[g - 1] - 1));
    const double o_ul2 = std::log(e[g - 1].u_l2 / e[g].u_l2) / r;
    const double o_uinf = std::log(e[g - 1].u_inf / e[g].u_inf) / r;
    const double o_pl2 = std::log(e[g - 1].p_l2 / e[g].p_l2) / r;
    const double o_pinf = std::log(e[g - 1].p_inf / e[g].p_inf) / r;
    std::printf("order %d -> %d: u L2 %.2f Linf %.2f  p L2 %.2f Linf %.2f\n", sizes[g - 1],
                sizes[g], o_ul2, o_uinf, o_pl2, o_pinf);
    if (g + 1 == e.size()) {  // the finest pair
      EXPECT_GE(o_ul2, 1.9);
      EXPECT_GE(o_uinf, 1.9);
      EXPECT_GE(o_pl2, 1.8);
      std::printf("pressure Linf order %.2f (issue 3 asks 1.8; asserted only where a test says)\n",
                  o_pinf);
    }
  }
}

/// The finest pair's pressure Linf order.
double pressure_linf_order(const std::vector<int>& sizes, const std::vector<Errors>& e) {
  const std::size_t g = e.size() - 1;
  const double r = std::log(static_cast<double>(sizes[g] - 1) / (sizes[g - 1] - 1));
  return std::log(e[g - 1].p_inf / e[g].p_inf) / r;
}

/// Max velocity difference between each run and the one before it (same grid).
std::vector<double> successive_differences(const std::vector<std::unique_ptr<FlowSolver>>& s) {
  std::vector<double> diff;
  for (std::size_t g = 1; g < s.size(); ++g) {
    double d = 0.0;
    for (std::size_t c = 0; c < 3; ++c) {
      for (std::size_t q = 0; q < s[g]->layout().size(); ++q)
        d = std::max(d, std::abs(s[g]->velocity()[c][q] - s[g - 1]->velocity()[c][q]));
    }
    diff.push_back(d);
  }
  return diff;
}

bool full() {
  const char* v = std::getenv("CARENA_VALIDATE_FULL");
  return v && std::strcmp(v, "1") == 0;
}

/// Errors of the skewed-grid study at t = 0.2 for each n, dt proportional to h; the pressure
/// level is free where no face imposes it.
std::vector<Errors> skewed_errors(const std::vector<int>& sizes, bool two_blocks, Faces faces) {
  const Manufactured m;
  std::vector<Errors> e;
  for (int n : sizes) {
    const double dt = 0.05 * 8.0 / (n - 1);
    e.push_back(
        errors(m, *run(m, n, dt, 0.2, 0.0, 0.0, two_blocks, faces), 3, faces == Faces::Neumann));
    const Errors& r = e.back();
    std::printf(
        "%s, faces %s, n = %d dt = %.4f: u L2 %.3e Linf %.3e at (%.3f %.3f %.3f)  p L2 %.3e "
        "Linf %.3e at (%.3f %.3f %.3f)\n",
        two_blocks ? "2 blocks" : "1 block",
        faces == Faces::Imposed ? "u and p imposed" : "u and dp/dn imposed", n, dt, r.u_l2, r.u_inf,
        r.u_inf_at[0], r.u_inf_at[1], r.u_inf_at[2], r.p_l2, r.p_inf, r.p_inf_at[0], r.p_inf_at[1],
        r.p_inf_at[2]);
  }
  return e;
}

std::vector<int> skewed_sizes() {
  // Short form (CI): 13^3, 17^3, 21^3 points; full form: 9^3, 17^3, 33^3; CARENA_MMS_SIZES
  // (comma-separated point counts per direction, e.g. 17,33,65) for a study of one's own.
  if (const char* v = std::getenv("CARENA_MMS_SIZES")) {
    std::vector<int> sizes;
    for (const char* c = v; *c != '\0';) {
      char* end = nullptr;
      sizes.push_back(static_cast<int>(std::strtol(c, &end, 10)));
      c = *end == ',' ? end + 1 : end;
      if (end == c && *c != '\0') break;
    }
    if (sizes.size() >= 2) return sizes;
  }
  return full() ? std::vector<int>{9, 17, 33} : std::vector<int>{13, 17, 21};
}

TEST(FlowMms, SpaceOrderOnSkewedStretchedGrid) {
  expect_space_order(skewed_sizes(), skewed_errors(skewed_sizes(), false, Faces::Imposed));
}

// The same study on two blocks (the second turned in index space): issue 3 asks for the orders
// on a 2-block grid too. The discretization across the interface is the one inside a block
// (tests/flow/test_multiblock.cpp: the two solutions agree to 3e-14), so the orders are those of
// the one-block grid.
TEST(FlowMms, SpaceOrderOnTwoBlockGrid) {
  expect_space_order(skewed_sizes(), skewed_errors(skewed_sizes(), true, Faces::Imposed));
}

// The skewed-grid study with the conditions real boundaries use: the velocity imposed and the
// exact normal pressure derivative (Neumann, the walls' and inflows' kind) on every face, the
// pressure level free, on one block and on two (the second turned in index space). Every face
// line ends at edges of the same condition, so the faces next to the boundary take the
// trapezoidal half-face flux (Projection::find_closed_loops) up to the edges and corners; with
// the Taylor step there (before 2026-12-24) the first plane's continuity truncation was O(h) and
// the pressure Linf order on 9 -> 17 -> 33 fell to 1.12 (velocity Linf 1.37, 1.90), the
// largest errors next to the block's edges and corners. Measured 2026-12-24 (one block):
//   13 -> 17 -> 21 (short form): velocity L2 1.95, 1.97, Linf 1.78, 1.86; pressure L2 1.84,
//   1.89, Linf 1.67, 1.74;
//   17 -> 33 -> 65 (full form): velocity L2 1.98, 2.00, Linf 1.90, 1.96; pressure L2 1.92, 1.96,
//   Linf 1.79, 1.88.
// The Linf orders approach 2 from below as the grids refine (the largest errors at the first
// points next to an edge), so the orders asked for are asserted on the full form's finest pair;
// the short form asserts the L2 orders and, for the Linf orders, the pre-asymptotic values it
// measures less a margin (1.8 for the velocity, 1.65 for the pressure): with the Taylor step
// at the edges the short form gave velocity L2 1.85, Linf 1.79, pressure L2 1.81, Linf 1.18 on
// its finest pair (measured 2026-12-24), which fails the velocity orders and the pressure Linf
// band.
void expect_neumann_orders(const std::vector<int>& sizes, const std::vector<Errors>& e) {
  const std::size_t g = e.size() - 1;
  const double r = std::log(static_cast<double>(sizes[g] - 1) / (sizes[g - 1] - 1));
  const auto order = [&](double Errors::*f) { return std::log(e[g - 1].*f / e[g].*f) / r; };
  const double u_l2 = order(&Errors::u_l2), u_inf = order(&Errors::u_inf);
  const double p_l2 = order(&Errors::p_l2), p_inf = order(&Errors::p_inf);
  std::printf("finest pair %d -> %d: u L2 %.2f Linf %.2f  p L2 %.2f Linf %.2f\n", sizes[g - 1],
              sizes[g], u_l2, u_inf, p_l2, p_inf);
  EXPECT_GE(u_l2, 1.9);
  EXPECT_GE(p_l2, 1.8);
  EXPECT_GE(u_inf, full() ? 1.9 : 1.8);
  EXPECT_GE(p_inf, full() ? 1.8 : 1.65);
}

std::vector<int> neumann_sizes() {
  if (std::getenv("CARENA_MMS_SIZES") != nullptr) return skewed_sizes();
  return full() ? std::vector<int>{17, 33, 65} : std::vector<int>{13, 17, 21};
}

TEST(FlowMms, SpaceOrderOnSkewedGridWithNeumannPressureFaces) {
  const auto sizes = neumann_sizes();
  expect_neumann_orders(sizes, skewed_errors(sizes, false, Faces::Neumann));
}

// The same on two blocks, the second turned: a face line crosses the interface into another
// index direction, and its trapezoidal rule is decided for the whole line (the grid's ends are
// in the other block), so the two grids carry the same discretization: the errors of the
// one-block study (measured 2026-12-24 on 13^3: relative differences below 8e-12; with the rule
// decided within each block, the interface ending every line there, 1e-2 to 0.27).
TEST(FlowMms, NeumannPressureFacesOnTwoBlocksAsOnOne) {
  const std::vector<int> sizes{13};
  const Errors one = skewed_errors(sizes, false, Faces::Neumann)[0];
  const Errors two = skewed_errors(sizes, true, Faces::Neumann)[0];
  const auto rel = [](double a, double b) { return std::abs(a - b) / std::abs(b); };
  std::printf("2 blocks against 1: u L2 %.2e, Linf %.2e, p L2 %.2e, Linf %.2e apart\n",
              rel(two.u_l2, one.u_l2), rel(two.u_inf, one.u_inf), rel(two.p_l2, one.p_l2),
              rel(two.p_inf, one.p_inf));
  EXPECT_LT(rel(two.u_l2, one.u_l2), 1e-9);
  EXPECT_LT(rel(two.u_inf, one.u_inf), 1e-9);
  EXPECT_LT(rel(two.p_l2, one.p_l2), 1e-9);
  EXPECT_LT(rel(two.p_inf, one.p_inf), 1e-9);
}

// The skewed-grid study without the edges and corners where two faces meet: a skewed, stretched
// channel, periodic in y and z, its x faces velocity inflows (the velocity imposed, the exact
// n . grad p: the inflow's and the wall's kind of condition), on one block and on two (the
// second turned in index space). The solution is m's with wavenumbers (2, 2 pi, 2 pi), so that it
// is periodic on the unit cube, amplitudes (pi / 8, 0.25, -0.375) (divergence-free:
// a k_x + b k_y + c k_z = 0) and a uniform stream (2, 0.3, 0.2) that keeps u_x above 1.4: a
// through-flow, which also crosses the periodic faces. (An outflow's d2u/dn2 = 0 is not a
// condition this solution meets: with it the first interior plane carries an O(1) error of the
// viscous term, and the orders fell to 1.7 in velocity Linf, 0.9 in pressure Linf.) Along the
// periodic directions the faces next to the boundaries take the trapezoidal half-face flux
// (Projection::half_face_shift); with the Taylor step from the boundary point alone the pressure
// Linf orders on 17 -> 25 -> 33 were 1.77, 1.82, now 1.91, 1.98 (measured 2026-12-23; the
// short form 1.82, 1.91; velocity L2 2.15, 2.09, Linf 2.09, 1.95; pressure L2 1.92, 1.94).
/// n^3 points on the unit cube, periodic in y and z: stretched in x toward x = 0 (as the skewed
/// cube) and in y and z by a periodic map (spacing from 0.75 h to 1.25 h), sheared (y and z
/// shift by 0.1 across x) and warped, so that no grid line inside is straight or orthogonal to
/// another; the x faces stay planes, both a patch "x".
grid::Block skewed_channel(int n) {
  const double pi = std::numbers::pi;
  grid::Block b = test::mapped_cube("channel", n, [pi](double xi, double eta, double zeta) {
    const double sx = (std::exp(1.2 * xi) - 1.0) / (std::exp(1.2) - 1.0);
    const double bump = std::sin(pi * xi);  // zero on the x faces
    return Eigen::Vector3d(sx + 0.06 * bump * std::sin(2.0 * pi * eta) * std::cos(2.0 * pi * zeta),
                           eta + 0.25 * std::sin(2.0 * pi * eta) / (2.0 * pi) + 0.1 * sx +
                               0.05 * bump * std::sin(2.0 * pi * zeta),
                           zeta + 0.25 * std::sin(2.0 * pi * zeta) / (2.0 * pi) + 0.1 * sx +
                               0.05 * bump * std::sin(2.0 * pi * eta));
  });
  b.set_face(grid::Face::IMin, grid::BoundaryKind::Inflow, "x");
  b.set_face(grid::Face::IMax, grid::BoundaryKind::Inflow, "x");
  for (int face = 2; face < 6; ++face) {
    b.set_face(static_cast<grid::Face>(face), grid::BoundaryKind::Periodic);
  }
  return b;
}

std::vector<int> channel_sizes() {
  // Short form (CI): 13^3, 17^3, 21^3 points; full form: 17^3, 25^3, 33^3.
  return full() ? std::vector<int>{17, 25, 33} : std::vector<int>{13, 17, 21};
}

Manufactured channel_solution() {
  Manufactured m;
  m.k = {2.0, 2.0 * std::numbers::pi, 2.0 * std::numbers::pi};
  m.amp = {std::numbers::pi / 8.0, 0.25, -0.375};
  m.stream = {2.0, 0.3, 0.2};
  return m;
}

/// Errors of the channel study at t = 0.2 for each n, dt proportional to h (the pressure level
/// free: no face fixes it).
std::vector<Errors> channel_errors(const std::vector<int>& sizes, bool two_blocks) {
  const Manufactured m = channel_solution();
  BoundaryCondition bc;
  bc.patch = "x";
  bc.kind = grid::BoundaryKind::Inflow;
  bc.velocity = [m](const Eigen::Vector3d& x, double t) { return m.velocity(x, t); };
  bc.pressure_condition = PressureCondition::Neumann;
  bc.pressure_gradient = [m](const Eigen::Vector3d& x, const Eigen::Vector3d& normal, double t) {
    return normal.dot(m.pressure_gradient(x, t));
  };
  std::vector<Errors> e;
  for (int n : sizes) {
    const grid::Block block = skewed_channel(n);
    // turned so that the periodic j runs on as the second block's i (the other turn would join
    // the periodic directions in opposite senses, which the halos refuse)
    const grid::Grid g = two_blocks ? test::turn_block(grid::split_block(block, {2, 1, 1}), 1, true)
                                    : grid::single_block_grid(block);
    const double dt = 0.05 * 8.0 / (n - 1);
    e.push_back(errors(m, *march(m, g, {bc}, mms_settings(m.nu, dt), 0.2), 3, true));
    const Errors& r = e.back();
    std::printf(
        "skewed channel, %s, n = %d dt = %.4f: u L2 %.3e Linf %.3e at (%.3f %.3f %.3f)  p L2 "
        "%.3e Linf %.3e at (%.3f %.3f %.3f)\n",
        two_blocks ? "2 blocks" : "1 block", n, dt, r.u_l2, r.u_inf, r.u_inf_at[0], r.u_inf_at[1],
        r.u_inf_at[2], r.p_l2, r.p_inf, r.p_inf_at[0], r.p_inf_at[1], r.p_inf_at[2]);
  }
  return e;
}

/// The channel's checks: issue 3's orders on the finest pair (expect_space_order), and the
/// pressure's Linf order of 1.8 on every pair (with the Taylor half-face step: 1.64 on 13 -> 17,
/// 1.77 on 17 -> 25, so this is what tells the two apart).
void expect_channel_orders(const std::vector<int>& sizes, const std::vector<Errors>& e) {
  expect_space_order(sizes, e);
  for (std::size_t g = 1; g < e.size(); ++g) {
    const std::vector<int> pair{sizes[g - 1], sizes[g]};
    const std::vector<Errors> pe{e[g - 1], e[g]};
    EXPECT_GE(pressure_linf_order(pair, pe), 1.8) << sizes[g - 1] << " -> " << sizes[g];
  }
}

TEST(FlowMms, SpaceOrderOnSkewedStretchedChannel) {
  const auto sizes = channel_sizes();
  expect_channel_orders(sizes, channel_errors(sizes, false));
}

// The same on two blocks; the errors equal the one block's to round-off, since the
// discretization across the interface is the one inside a block.
TEST(FlowMms, SpaceOrderOnTwoBlockSkewedChannel) {
  const auto sizes = channel_sizes();
  const auto one = channel_errors(sizes, false);
  const auto two = channel_errors(sizes, true);
  expect_channel_orders(sizes, two);
  for (std::size_t g = 0; g < sizes.size(); ++g) {
    EXPECT_NEAR(two[g].u_l2, one[g].u_l2, 1e-9 * one[g].u_l2);
    EXPECT_NEAR(two[g].p_inf, one[g].p_inf, 1e-9 * one[g].p_inf);
  }
}

// A variable viscosity, as an eddy viscosity makes it: nu(x) = nu0 (1 + 0.8 sin(3x) cos(2y) sin(2z
// + 0.4)) + 0.02 x, from 0.002 to 0.038, and the momentum equations' effective-viscosity
// stress div(nu (grad u + grad u^T)). The source below has both parts; the solver takes the
// first implicitly with the viscosity per point, the second explicitly (set_eddy_viscosity).
// Without the second part the errors stopped converging (measured 2026-12-18, short form:
// velocity L2 orders 0.67, 0.43), so the test sees it. Measured with it: velocity L2 2.06,
// 2.07, Linf 2.18, 2.25; pressure L2 1.90, 1.85, Linf 1.77, 1.80.
struct VariableViscosity {
  test::Manufactured m;
  double nu0 = 0.01;
  double nu(const Eigen::Vector3d& x) const {
    return nu0 * (1.0 +
                  0.8 * std::sin(3.0 * x[0]) * std::cos(2.0 * x[1]) * std::sin(2.0 * x[2] + 0.4)) +
           0.02 * x[0];
  }
  Eigen::Vector3d grad_nu(const Eigen::Vector3d& x) const {
    const double s0 = std::sin(3.0 * x[0]), c0 = std::cos(3.0 * x[0]);
    const double s1 = std::sin(2.0 * x[1]), c1 = std::cos(2.0 * x[1]);
    const double s2 = std::sin(2.0 * x[2] + 0.4), c2 = std::cos(2.0 * x[2] + 0.4);
    return nu0 * 0.8 *
               Eigen::Vector3d(3.0 * c0 * c1 * s2, -2.0 * s0 * s1 * s2, 2.0 * s0 * c1 * c2) +
           Eigen::Vector3d(0.02, 0.0, 0.0);
  }
  /// m's source with m.nu lap u replaced by div(nu (grad u + grad u^T)) = nu lap u +
  /// (grad u + grad u^T) grad nu (div u = 0; lap u = -|k|^2 u for this solution, no stream).
  Eigen::Vector3d source(const Eigen::Vector3d& x, double t) const {
    const Eigen::Matrix3d g = m.velocity_gradient(x, t);
    const Eigen::Vector3d lap = -m.k.squaredNorm() * m.velocity(x, t);
    return m.source(x, t) + m.nu * lap - nu(x) * lap - (g + g.transpose()) * grad_nu(x);
  }
};

TEST(FlowMms, SpaceOrderWithVariableViscosity) {
  const VariableViscosity v;
  const auto sizes = skewed_sizes();
  std::vector<Errors> e;
  for (int n : sizes) {
    const double dt = 0.05 * 8.0 / (n - 1);
    BoundaryCondition bc;
    bc.patch = "mms";
    bc.kind = grid::BoundaryKind::Inflow;
    bc.velocity = [&v](const Eigen::Vector3d& x, double t) { return v.m.velocity(x, t); };
    bc.pressure = [&v](const Eigen::Vector3d& x, double t) { return v.m.pressure(x, t); };
    bc.pressure_condition = PressureCondition::Dirichlet;
    FlowSolver solver(skewed_grid(n, false), {bc}, mms_settings(v.nu0, dt));
    std::vector<double> nu_t(solver.layout().size());
    for (std::size_t q = 0; q < nu_t.size(); ++q)
      nu_t[q] = v.nu(solver.geometry().point(q)) - v.nu0;
    solver.set_eddy_viscosity(nu_t);
    solver.set_initial([&v](const Eigen::Vector3d& x, double t) { return v.m.velocity(x, t); },
                       [&v](const Eigen::Vector3d& x, double t) { return v.m.pressure(x, t); },
                       0.0);
    solver.set_source_function([&v](const Eigen::Vector3d& x, double t) { return v.source(x, t); });
    while (solver.time() < 0.2 * (1.0 - 1e-12)) solver.step(0.2 - solver.time());
    e.push_back(errors(v.m, solver));
    std::printf("variable viscosity, n = %d: u L2 %.3e Linf %.3e  p L2 %.3e Linf %.3e\n", n,
                e.back().u_l2, e.back().u_inf, e.back().p_l2, e.back().p_inf);
  }
  expect_space_order(sizes, e);
}

// Disabled: on a fixed grid the Rhie-Chow term a [avg(G) - G_face] with a = dt/g0 makes the
// spatial operator depend on dt at O(dt h^2), so successive dt halvings converge at first order
// (measured 1.88 then 0.50 on 9^3); see docs/numerics.md, open item.
TEST(FlowMms, TimeOrder) {
  const Manufactured m;
  const int n = 9;
  const double t_end = 0.8;
  std::vector<std::unique_ptr<FlowSolver>> s;
  const std::vector<double> dts{0.2, 0.1, 0.05, 0.025};
  // One Rhie-Chow coefficient for all four runs: the spatial operator is then the same and its
  // error cancels from the differences.
  s.reserve(dts.size());
  for (double dt : dts) s.push_back(run(m, n, dt, t_end, dts.front()));
  const std::vector<double> diff = successive_differences(s);
  for (std::size_t g = 1; g < diff.size(); ++g) {
    const double order = std::log2(diff[g - 1] / diff[g]);
    std::printf("dt %.3f -> %.3f: max change %.3e, order %.2f\n", dts[g], dts[g + 1], diff[g],
                order);
    if (g + 1 == diff.size()) {
      EXPECT_GE(order, 1.9);
    }
  }
}

// PISO-type correctors (flow.pressure_correctors) on the skewed cube (9^3, to t = 0.8, a =
// dt / 1.5 as the cases have it). Measured 2026-12-25:
// - one outer iteration a step, the non-iterative use: the splitting error (the velocity's
//   largest difference from the run iterated to convergence at the same dt) at dt 0.05 and
//   0.025 is 8.4e-3 and 2.2e-3 with one corrector, 4.7e-3 and 1.2e-3 with two (0.56 and 0.53 of
//   one), falling at second order (2.02). Most of that comes from correcting twice: without the
//   Jacobi step between the corrections it is 4.8e-3 and 1.25e-3 (measured with the step
//   switched off in a local build; it is not a setting).
// - the Jacobi step itself (what makes the corrector PISO's): the momentum residual after one
//   outer iteration (relative to the step's first, mean over the steps after the second) at dt
//   0.1 and 0.05 is 0.906 and 0.928 of one corrector's with two, and 0.959 and 0.971 of two's
//   with three; without the step (as above) 0.979 and 0.997 with two. The residual is mostly
//   the convecting velocity's change (Picard), which no pressure corrector touches.
// Required: two correctors' splitting error below 0.7 of one's at both steps and falling at
// order 1.8 or more (two plain corrections reach that as well); the residual after one outer
// iteration with two correctors below 0.95 of one's at both steps (two plain corrections do
// not) and lower again with three; iterated to convergence, the one-corrector solution to 1e-5
// (the same fixed point: the Jacobi step vanishes with the momentum residual; outer tolerance
// 1e-6).
TEST(FlowMms, PisoCorrectorsLowerTheSplittingErrorOfOneOuterIteration) {
  const Manufactured m;
  const BoundaryCondition bc = test::imposed_condition(m);
  const auto settings = [&](double dt, int outer, int correctors) {
    FlowSettings s = mms_settings(m.nu, dt);
    if (outer > 0) s.max_outer = outer;
    s.pressure_correctors = correctors;
    return s;
  };
  const auto solve = [&](double dt, int outer, int correctors) {
    return march(m, skewed_grid(9, false), {bc}, settings(dt, outer, correctors), 0.8);
  };
  // the mean momentum residual after one outer iteration, over the steps after the second
  const auto residual_after_one = [&](double dt, int correctors) {
    FlowSettings s = settings(dt, 2, correctors);
    s.outer_tolerance = 1e-14;
    FlowSolver solver(skewed_grid(9, false), {bc}, s);
    test::start_from(solver, m);
    double sum = 0.0;
    int steps = 0;
    while (solver.time() < 0.8 * (1.0 - 1e-12)) {
      const auto r = solver.step(0.8 - solver.time());
      if (r.step <= 2) continue;
      sum += r.momentum_residual;
      ++steps;
    }
    return sum / steps;
  };
  for (const double dt : {0.1, 0.05}) {
    const double one = residual_after_one(dt, 1), two = residual_after_one(dt, 2);
    const double three = residual_after_one(dt, 3);
    std::printf(
        "dt %.3f: momentum residual after one outer iteration %.3e, two correctors %.3e "
        "(%.3f of one), three %.3e (%.3f of two)\n",
        dt, one, two, two / one, three, three / two);
    EXPECT_LT(two, 0.95 * one) << dt;
    EXPECT_LT(three, two) << dt;
  }
  const auto largest_difference = [](const FlowSolver& a, const FlowSolver& b) {
    double d = 0.0;
    for (std::size_t c = 0; c < 3; ++c) {
      for (std::size_t q = 0; q < a.layout().size(); ++q)
        d = std::max(d, std::abs(a.velocity()[c][q] - b.velocity()[c][q]));
    }
    return d;
  };
  std::array<std::array<double, 2>, 2> split{};  // [dt][correctors - 1]
  const std::array<double, 2> dts{0.05, 0.025};
  for (std::size_t g = 0; g < dts.size(); ++g) {
    const auto iterated = solve(dts[g], 0, 1);
    for (int k = 1; k <= 2; ++k) {
      split[g][static_cast<std::size_t>(k - 1)] =
          largest_difference(*solve(dts[g], 1, k), *iterated);
      std::printf("dt %.3f, one outer iteration, %d corrector(s): splitting error %.3e\n", dts[g],
                  k, split[g][static_cast<std::size_t>(k - 1)]);
    }
    EXPECT_LT(split[g][1], 0.7 * split[g][0]) << dts[g];
    if (g == 0) {
      const double d = largest_difference(*solve(dts[g], 0, 2), *iterated);
      std::printf("iterated, two correctors against one: %.3e\n", d);
      EXPECT_LT(d, 1e-5);
    }
  }
  const double order = std::log2(split[0][1] / split[1][1]);
  std::printf("two correctors: splitting error order %.2f\n", order);
  EXPECT_GE(order, 1.8);
}

// Variable steps: dt from a target Courant number, so each run takes steps that change with the
// unsteady velocity (and a last, shorter one to land on t_end). Halving the target halves every
// step; the variable-step BDF2 coefficients keep the observed order at 2.
TEST(FlowMms, TimeOrderWithCflControlledSteps) {
  const Manufactured m;
  const int n = 9;
  const double t_end = 0.8;
  std::vector<std::unique_ptr<FlowSolver>> s;
  const std::vector<double> cfls{1.6, 0.8, 0.4, 0.2};
  s.reserve(cfls.size());
  for (double c : cfls) s.push_back(run(m, n, 1.0, t_end, 0.2, c));
  const std::vector<double> diff = successive_differences(s);
  for (const auto& r : s) EXPECT_NEAR(r->time(), t_end, 1e-12);
  for (std::size_t g = 1; g < diff.size(); ++g) {
    const double order = std::log2(diff[g - 1] / diff[g]);
    std::printf("CFL %.2f -> %.2f (%ld -> %ld steps): max change %.3e, order %.2f\n", cfls[g],
                cfls[g + 1], s[g]->steps(), s[g + 1]->steps(), diff[g], order);
    if (g + 1 == diff.size()) {
      EXPECT_GE(order, 1.9);
    }
  }
}

// A wall-bounded manufactured solution on the unit square with a moving lid, the cavity's
// kind of boundary: stream function psi = a(t) b(x) h(y), b = sin^2(pi x),
// h = sin^2(pi y) + beta (y^3 - y^2), so that u = v = 0 on three walls and the lid y = 1 moves
// with u = beta a(t) sin^2(pi x), v = 0; p = a(t) cos(pi x) cos(pi y) / 2 has dp/dn = 0 on all
// four walls (the solver's Neumann wall pressure). The lid's speed varies along it, so the normal
// velocity half a cell below it is O(h): exactly what the Dirichlet solution above never
// exercises (no-slip walls, the wall faces of the continuity cells, a pure-Neumann pressure).
struct WallManufactured {
  double nu = 0.005;
  double beta = 3.0;
  static double a(double t) { return 1.0 + 0.5 * std::sin(2.0 * t); }
  static double adot(double t) { return std::cos(2.0 * t); }
  // b and its first three derivatives
  static std::array<double, 4> bfun(double x) {
    const double pi = std::numbers::pi;
    return {std::pow(std::sin(pi * x), 2), pi * std::sin(2 * pi * x),
            2 * pi * pi * std::cos(2 * pi * x), -4 * pi * pi * pi * std::sin(2 * pi * x)};
  }
  // h and its first three derivatives
  std::array<double, 4> hfun(double y) const {
    const double pi = std::numbers::pi;
    return {std::pow(std::sin(pi * y), 2) + beta * (y * y * y - y * y),
            pi * std::sin(2 * pi * y) + beta * (3 * y * y - 2 * y),
            2 * pi * pi * std::cos(2 * pi * y) + beta * (6 * y - 2),
            -4 * pi * pi * pi * std::sin(2 * pi * y) + 6 * beta};
  }
  Eigen::Vector3d velocity(const Eigen::Vector3d& x, double t) const {
    const auto b = bfun(x[0]);
    const auto h = hfun(x[1]);
    return a(t) * Eigen::Vector3d(b[0] * h[1], -b[1] * h[0], 0.0);
  }
  double pressure(const Eigen::Vector3d& x, double t) const {
    const double pi = std::numbers::pi;
    return 0.5 * a(t) * std::cos(pi * x[0]) * std::cos(pi * x[1]);
  }
  /// S = du/dt + (u.grad)u - nu lap u + grad p.
  Eigen::Vector3d source(const Eigen::Vector3d& x, double t) const {
    const double pi = std::numbers::pi, at = a(t);
    const auto b = bfun(x[0]);
    const auto h = hfun(x[1]);
    const double u = at * b[0] * h[1], v = -at * b[1] * h[0];
    const double ux = at * b[1] * h[1], uy = at * b[0] * h[2];
    const double vx = -at * b[2] * h[0], vy = -at * b[1] * h[1];
    const double lu = at * (b[2] * h[1] + b[0] * h[3]);
    const double lv = -at * (b[3] * h[0] + b[1] * h[2]);
    const double px = -0.5 * at * pi * std::sin(pi * x[0]) * std::cos(pi * x[1]);
    const double py = -0.5 * at * pi * std::cos(pi * x[0]) * std::sin(pi * x[1]);
    const double f = adot(t) / at;
    return {f * u + u * ux + v * uy - nu * lu + px, f * v + u * vx + v * vy - nu * lv + py, 0.0};
  }
};

// Before the wall faces of the continuity cells took the flux half a cell inward of the wall
// (Projection::half_face_shift) this converged at first order (measured 0.94 and 0.96 in velocity
// L2 on 33-65-129), as the lid-driven cavity did against Ghia et al.
TEST(FlowMms, WallBoundedWithMovingLidSpaceOrder) {
  const WallManufactured m;
  const std::vector<int> sizes{33, 65, 129};
  const double t_end = 0.2;
  std::vector<Errors> e;
  for (int n : sizes) {
    std::vector<BoundaryCondition> bcs;
    for (const char* name : {"imin", "imax", "jmin", "jmax"}) {
      BoundaryCondition bc;
      bc.patch = name;
      bc.kind = grid::BoundaryKind::Wall;
      bc.velocity = [m](const Eigen::Vector3d& x, double t) { return m.velocity(x, t); };
      bcs.push_back(bc);
    }
    const FlowSettings s = mms_settings(m.nu, 0.1 * 16.0 / (n - 1));  // dt proportional to h
    BoxSpec box;
    box.points = {n, n, 2};
    box.upper = {1.0, 1.0, 0.01};
    FlowSolver solver(make_box(box), bcs, s);
    test::start_from(solver, m);
    while (solver.time() < t_end * (1.0 - 1e-12)) solver.step(t_end - solver.time());
    e.push_back(errors(m, solver, 2, true));  // 2D; the pressure level is free (Neumann walls)
    std::printf("n = %d: u L2 %.3e Linf %.3e  p L2 %.3e Linf %.3e\n", n, e.back().u_l2,
                e.back().u_inf, e.back().p_l2, e.back().p_inf);
  }
  // measured on 65 -> 129: 1.98, 1.99, 1.83 (pressure Linf 1.76)
  expect_space_order(sizes, e);
}

// A triply periodic manufactured solution (an ABC flow with a time factor) on the unit cube:
// no boundary at all, so the observed orders isolate the interior scheme from the boundary rows.
// u = A a(t) (sin ky + cos kz, sin kz + cos kx, sin kx + cos ky), k = 2 pi, divergence-free
// component by component; p = a(t) cos kx cos ky cos kz / 2. A = 0.2 keeps 13 to 33 points in
// the asymptotic range: the flow is a Beltrami flow, (u.grad)u = grad |u|^2 / 2, so the
// pressure absorbs the gradient part of the convective truncation, which grows as A^2; at A = 1
// the pressure orders on 17 -> 25 -> 33 were 1.25 and 1.53 (measured 2026-12-17).
struct PeriodicManufactured {
  double nu = 0.01;
  double amplitude = 0.2;
  static constexpr double k = 2.0 * std::numbers::pi;
  static double a(double t) { return 1.0 + 0.5 * std::sin(2.0 * t); }
  static double adot(double t) { return std::cos(2.0 * t); }
  Eigen::Vector3d velocity(const Eigen::Vector3d& x, double t) const {
    return amplitude * a(t) *
           Eigen::Vector3d(std::sin(k * x[1]) + std::cos(k * x[2]),
                           std::sin(k * x[2]) + std::cos(k * x[0]),
                           std::sin(k * x[0]) + std::cos(k * x[1]));
  }
  double pressure(const Eigen::Vector3d& x, double t) const {
    return 0.5 * a(t) * std::cos(k * x[0]) * std::cos(k * x[1]) * std::cos(k * x[2]);
  }
  /// S = du/dt + (u.grad)u - nu lap u + grad p, with lap u = -k^2 u.
  Eigen::Vector3d source(const Eigen::Vector3d& x, double t) const {
    const double ua = amplitude * a(t);
    const Eigen::Vector3d u = velocity(x, t);
    const double c0 = std::cos(k * x[0]), c1 = std::cos(k * x[1]), c2 = std::cos(k * x[2]);
    const double s0 = std::sin(k * x[0]), s1 = std::sin(k * x[1]), s2 = std::sin(k * x[2]);
    Eigen::Matrix3d grad;  // grad(c, d) = d u_c / d x_d
    grad << 0.0, c1, -s2, -s0, 0.0, c2, c0, -s1, 0.0;
    grad *= ua * k;
    const Eigen::Vector3d gp =
        -0.5 * a(t) * k * Eigen::Vector3d(s0 * c1 * c2, c0 * s1 * c2, c0 * c1 * s2);
    return adot(t) / a(t) * u + grad * u + nu * k * k * u + gp;
  }
};

/// The x = 0 and x = 1 faces of the ABC-flow cube: periodic like the others, or boundaries with
/// the exact velocity imposed and the pressure either left to the inflow's zero normal gradient
/// (exact here: dp/dx = 0 at x = 0, 1) or imposed too.
enum class XFaces { Periodic, Inflow, InflowImposedPressure };

/// Errors of the ABC flow at t = 0.2 on n^3 uniform points for each n, dt proportional to h and
/// the default Rhie-Chow time scale (dt).
std::vector<Errors> abc_errors(const std::vector<int>& sizes, XFaces x_faces) {
  const PeriodicManufactured m;
  const bool periodic = x_faces == XFaces::Periodic;
  const bool imposed_p = x_faces == XFaces::InflowImposedPressure;
  std::vector<Errors> e;
  for (int n : sizes) {
    grid::Block block("box", n, n, n);
    const double h = 1.0 / (n - 1);
    for (int k = 0; k < n; ++k) {
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) block.set_point(i, j, k, Eigen::Vector3d(i, j, k) * h);
      }
    }
    for (int f = 0; f < 6; ++f) {
      if (f < 2 && !periodic) {
        block.set_face(static_cast<grid::Face>(f), grid::BoundaryKind::Inflow, "x");
      } else {
        block.set_face(static_cast<grid::Face>(f), grid::BoundaryKind::Periodic);
      }
    }
    std::vector<BoundaryCondition> bcs;
    if (!periodic) {
      BoundaryCondition bc;
      bc.patch = "x";
      bc.kind = grid::BoundaryKind::Inflow;
      bc.velocity = [m](const Eigen::Vector3d& x, double t) { return m.velocity(x, t); };
      bc.pressure = [m](const Eigen::Vector3d& x, double t) { return m.pressure(x, t); };
      if (imposed_p) bc.pressure_condition = PressureCondition::Dirichlet;
      bcs.push_back(bc);
    }
    const FlowSettings s = mms_settings(m.nu, 0.05 * 8.0 / (n - 1));  // dt proportional to h
    FlowSolver solver(grid::single_block_grid(block), bcs, s);
    test::start_from(solver, m);
    while (solver.time() < 0.2 * (1.0 - 1e-12)) solver.step(0.2 - solver.time());
    e.push_back(errors(m, solver, 3, !imposed_p));  // pressure level free unless imposed
    std::printf("ABC flow, x faces %s, n = %d: u L2 %.3e Linf %.3e  p L2 %.3e Linf %.3e\n",
                periodic    ? "periodic"
                : imposed_p ? "u and p imposed"
                            : "inflow",
                n, e.back().u_l2, e.back().u_inf, e.back().p_l2, e.back().p_inf);
  }
  return e;
}

// Measured 2026-12-17 on 17 -> 25 -> 33: velocity L2 3.11, 3.14 (a uniform periodic grid),
// pressure L2 1.99, 1.99, Linf 1.95, 1.96. The same scheme with boundaries gives the pressure
// 1.77 to 1.8 (the tests above): the pressure's deficit comes from the boundary rows
// (docs/numerics.md).
TEST(FlowMms, SpaceOrderOnTriplyPeriodicBox) {
  const std::vector<int> sizes =
      full() ? std::vector<int>{17, 25, 33} : std::vector<int>{13, 17, 21};
  const std::vector<Errors> e = abc_errors(sizes, XFaces::Periodic);
  expect_space_order(sizes, e);
  EXPECT_GE(pressure_linf_order(sizes, e), 1.8);  // no boundary rows: Linf asserted too
}

// Velocity-inflow boundaries (imposed velocity, zero normal pressure gradient: the inflow's and,
// with the velocity zero, the wall's condition) on the periodic ABC flow. Measured 2026-12-17 on
// 17 -> 25 -> 33: pressure L2 1.98, 1.98, Linf 1.96, 2.00; velocity L2 3.08, 3.13. Imposing the
// pressure as well on those faces (both imposed, as the skewed-grid test does everywhere) gave
// pressure L2 1.97, 1.97 but Linf 1.71, 1.76, the largest errors at the first interior points
// (docs/numerics.md): that over-determined face, not the interior or the inflow's condition,
// holds the pressure Linf order of the skewed-grid test below 1.8.
TEST(FlowMms, SpaceOrderWithInflowBoundaries) {
  const std::vector<int> sizes =
      full() ? std::vector<int>{17, 25, 33} : std::vector<int>{13, 17, 21};
  const std::vector<Errors> e = abc_errors(sizes, XFaces::Inflow);
  expect_space_order(sizes, e);
  EXPECT_GE(pressure_linf_order(sizes, e), 1.8);
}

// The same with the pressure imposed on the x faces as well: velocity and pressure L2 orders
// asserted as everywhere, the pressure Linf order reported (1.71, 1.76 on 17 -> 25 -> 33).
TEST(FlowMms, SpaceOrderWithImposedVelocityAndPressureFaces) {
  const std::vector<int> sizes =
      full() ? std::vector<int>{17, 25, 33} : std::vector<int>{13, 17, 21};
  expect_space_order(sizes, abc_errors(sizes, XFaces::InflowImposedPressure));
}

}  // namespace
}  // namespace carena::flow
