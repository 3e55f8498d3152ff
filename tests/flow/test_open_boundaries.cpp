// Open boundaries (outflow, convective outflow, far field) on a channel with exact discrete
// answers: a uniform inflow between walls develops into plane Poiseuille flow, whose parabola
// the second-order differences reproduce exactly, so the exit profile, the mass balance and the
// linear pressure gradient are checked to solver tolerance. These set-ups diverged within three
// steps (outflow, Dirichlet pressure) or never settled (outflow, zero-gradient pressure) before
// the open-boundary faces entered the pressure correction (docs/numerics.md).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "flow/box_grid.hpp"
#include "flow/flow_solver.hpp"

namespace carena::flow {
namespace {

constexpr int kNx = 41, kNy = 17;
constexpr double kLength = 5.0, kNu = 0.1;

grid::Block channel_block() {
  BoxSpec spec;
  spec.points = {kNx, kNy, 2};
  spec.upper = {kLength, 1.0, 0.05};
  return make_box(spec);
}

/// Inflow u = 1 at imin, walls at jmin and jmax, `exit` at imax.
std::vector<BoundaryCondition> channel_conditions(const BoundaryCondition& exit) {
  BoundaryCondition in, lo, hi;
  in.patch = "imin";
  in.kind = grid::BoundaryKind::Inflow;
  in.velocity = [](const Eigen::Vector3d&, double) { return Eigen::Vector3d(1.0, 0.0, 0.0); };
  lo.patch = "jmin";
  hi.patch = "jmax";
  BoundaryCondition e = exit;
  e.patch = "imax";
  return {in, lo, hi, e};
}

FlowSettings channel_settings() {
  FlowSettings s;
  s.nu = kNu;
  s.dt = 0.05;
  s.max_outer = 20;
  s.momentum.rtol = 1e-10;
  s.pressure.rtol = 1e-10;
  return s;
}

double at(const FlowSolver& f, int c, int i, int j) {
  return f.velocity()[static_cast<std::size_t>(c)][f.layout().index(i, j, 0)];
}

/// The developed profile the scheme must reach: the interior inflow points carry (ny - 2) h of
/// flux (the wall corners take the inflow's end points), a parabola 4 U y (1 - y) carries
/// U (4 h) sum_j y_j (1 - y_j) of it on the nodes, which fixes U.
double developed(double y) {
  const double h = 1.0 / (kNy - 1);
  double s = 0.0;
  for (int j = 1; j < kNy - 1; ++j) s += 4.0 * h * (j * h) * (1.0 - j * h);
  const double peak = (kNy - 2) * h / s;
  return peak * 4.0 * y * (1.0 - y);
}

struct Outcome {
  std::vector<double> profile_error;   ///< per column i: max_j |u - developed|
  std::vector<double> cross_velocity;  ///< per column i: max_j |v|
  std::vector<double> u;               ///< the final u at every point
  double exit_flux_error = 0.0;        ///< |sum_j u_exit(j) - (ny - 2)|
  double gradient_error = 0.0;         ///< |dp/dx + 8 nu U| relative, last quarter (Poiseuille)
  int second_step_outer = 0;           ///< outer iterations of step 2 (of at most 10)
  double second_step_residual = 0.0;
};

double largest(const std::vector<double>& v, int from, int to) {
  double m = 0.0;
  for (int i = from; i < to; ++i) m = std::max(m, v[static_cast<std::size_t>(i)]);
  return m;
}

Outcome run_channel(const BoundaryCondition& exit) {
  FlowSolver f(channel_block(), channel_conditions(exit), channel_settings());
  f.set_initial({}, {}, 0.0);
  Outcome o;
  for (int n = 0; n < 300; ++n) {
    const StepReport r = f.step();
    if (n == 1) {
      o.second_step_outer = r.outer;
      o.second_step_residual = r.momentum_residual;
    }
  }
  const double h = 1.0 / (kNy - 1);
  o.profile_error.assign(kNx, 0.0);
  o.cross_velocity.assign(kNx, 0.0);
  for (int i = 0; i < kNx; ++i) {
    auto& e = o.profile_error[static_cast<std::size_t>(i)];
    auto& v = o.cross_velocity[static_cast<std::size_t>(i)];
    for (int j = 0; j < kNy; ++j) {
      e = std::max(e, std::abs(at(f, 0, i, j) - developed(j * h)));
      v = std::max(v, std::abs(at(f, 1, i, j)));
    }
  }
  double flux = 0.0;
  for (int j = 1; j < kNy - 1; ++j) flux += at(f, 0, kNx - 1, j);
  o.exit_flux_error = std::abs(flux - (kNy - 2));
  const double dx = kLength / (kNx - 1);
  const auto& p = f.pressure();
  const int jc = kNy / 2;
  const double dpdx =
      (p[f.layout().index(36, jc, 0)] - p[f.layout().index(30, jc, 0)]) / (6.0 * dx);
  const double expected = -8.0 * kNu * developed(0.5);
  o.gradient_error = std::abs(dpdx - expected) / std::abs(expected);
  o.u = f.velocity()[0];
  return o;
}

// Exits that impose the pressure: the flow reaches the exact developed parabola up to the exit
// point itself, with the pressure gradient of Poiseuille flow and the inflow's mass leaving.
// Tolerances: the linear solvers run to 1e-10 and 300 steps (t = 15, three flow-through times)
// leave du/dt at round-off; the entrance flow's departure from the parabola decays by about
// 3x per two columns (measured 7e-9 at i = 34 with nu = 0.05; nu = 0.1 here halves the entry
// length), so 1e-7 over the last quarter leaves room only for that decay, far below any
// discretization error the scheme could have on this grid (the parabola is exact).
TEST(OpenBoundaries, PressureExitsReachDevelopedPoiseuilleExactly) {
  BoundaryCondition outflow;
  outflow.kind = grid::BoundaryKind::Outflow;
  outflow.pressure_condition = PressureCondition::Dirichlet;
  BoundaryCondition convective = outflow;
  convective.convective = true;
  BoundaryCondition farfield;
  farfield.kind = grid::BoundaryKind::FarField;
  farfield.velocity = [](const Eigen::Vector3d&, double) { return Eigen::Vector3d(1.0, 0.0, 0.0); };
  farfield.pressure_condition = PressureCondition::Freestream;
  for (const auto& [name, exit] : {std::pair<std::string, BoundaryCondition>{"outflow", outflow},
                                   {"convective outflow", convective},
                                   {"far field", farfield}}) {
    SCOPED_TRACE(name);
    const Outcome o = run_channel(exit);
    EXPECT_LT(largest(o.profile_error, 3 * kNx / 4, kNx), 1e-7);
    EXPECT_LT(largest(o.cross_velocity, 3 * kNx / 4, kNx), 1e-6);
    EXPECT_LT(o.exit_flux_error, 1e-7);
    EXPECT_LT(o.gradient_error, 1e-6);
    // The outer iterations converge (they diverged before the open faces entered the
    // pressure correction): the momentum residual drops by the tolerance within the limit of
    // 20 (measured at step 2: 5 iterations for the outflow and the far field, 10 for the
    // convective outflow, whose boundary follows the interior less than the extrapolation
    // that the pressure correction assumes).
    EXPECT_LT(o.second_step_residual, 1e-3);
    EXPECT_LT(o.second_step_outer, 20);
  }
}

// The outflow: d2u/dn2 = 0 and zero normal pressure gradient, no boundary fixing the
// pressure. The exit velocities are shifted along the normal so that the outflow balances the
// inflow (otherwise the pressure equation has no solution); the mass balance then holds to
// solver tolerance. dp/dn = 0 contradicts the developed flow's gradient at the exit itself, so
// the flow differs from the pressure exit's near the exit only: upstream of x = L/2 by less
// than 1e-4 (ten cells from the exit; the difference falls by about an order of magnitude per
// three cells upstream of the exit).
TEST(OpenBoundaries, ZeroGradientOutflowBalancesTheInflow) {
  BoundaryCondition outflow;
  outflow.kind = grid::BoundaryKind::Outflow;
  outflow.pressure_condition = PressureCondition::Neumann;
  const Outcome o = run_channel(outflow);
  EXPECT_LT(o.exit_flux_error, 1e-8);
  EXPECT_LT(o.second_step_outer, 20);
  BoundaryCondition pressure_exit = outflow;
  pressure_exit.pressure_condition = PressureCondition::Dirichlet;
  const Outcome ref = run_channel(pressure_exit);
  const Layout lay(channel_block());
  double upstream = 0.0, exit = 0.0;
  for (int i = 0; i < kNx; ++i) {
    for (int j = 0; j < kNy; ++j) {
      const std::size_t q = lay.index(i, j, 0);
      const double d = std::abs(o.u[q] - ref.u[q]);
      (i <= kNx / 2 ? upstream : exit) = std::max(i <= kNx / 2 ? upstream : exit, d);
    }
  }
  EXPECT_LT(upstream, 1e-4);
  // and the exit is not the pressure exit's (the test compares two different conditions)
  EXPECT_GT(exit, 1e-3);
}

}  // namespace
}  // namespace carena::flow
