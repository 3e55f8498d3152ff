// Moving grids (FlowSettings::motion): the rigid motion's kinematics; a translating grid gives
// the fixed grid's solution shifted by the translation velocity (the discrete equations are
// the same up to that shift, so to linear-solver tolerance); a grid rotating with the inner
// cylinder of a Taylor-Couette flow gives the fixed grid's torque.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "flow/flow_solver.hpp"
#include "flow/ring_grid.hpp"
#include "flow/wall_loads.hpp"

namespace carena::flow {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR1 = 0.5, kR2 = 1.0, kDz = 0.1, kOmega = 2.0;

/// The ring between kR1 (j = 0, "inner") and r2 ("outer"), one cell thick.
grid::Block ring(int ni, int nj, double r2 = kR2) {
  return testing::ring_block(ni, nj, kR1, r2, kDz);
}

/// omega x (x - c) in the plane
Eigen::Vector3d spin(double omega, const Eigen::Vector3d& x, const Eigen::Vector3d& c) {
  return {-omega * (x.y() - c.y()), omega * (x.x() - c.x()), 0.0};
}

TEST(MovingGrid, RigidMotionKinematicsAreConsistent) {
  GridMotion m;
  m.velocity = {0.3, -0.2, 0.1};
  m.angular_velocity = {0.2, -0.5, 1.5};
  m.centre = {1.0, 2.0, -1.0};
  const Eigen::Vector3d x0(0.4, -0.7, 2.0);
  for (double t : {0.0, 0.7, 3.1}) {
    // the velocity of a point is the time derivative of its position (central difference)
    const double h = 1e-5;
    const Eigen::Vector3d v = (m.position(x0, t + h) - m.position(x0, t - h)) / (2.0 * h);
    EXPECT_LT((v - m.point_velocity(m.position(x0, t), t)).norm(), 1e-8) << t;
    // distances to the centre are kept
    EXPECT_NEAR((m.position(x0, t) - m.origin(t)).norm(), (x0 - m.centre).norm(), 1e-12);
  }
  EXPECT_TRUE(m.moving());
  EXPECT_FALSE(GridMotion{}.moving());
}

// Flow past a cylinder (a ring whose inner wall is the body and whose outer circle, 6 D away,
// is a far field) started impulsively: once with the grid at rest in a stream U, once with the
// grid translating at -U through fluid at rest. Walls move with the grid, so the second run is
// the first seen from the body and its velocity must be the first's minus U at every point and
// step, and its forces the same, to the linear solvers' tolerance (1e-10 here; 1e-8 allows for
// its accumulation over 40 steps). The outer iterations run to max_outer in both (a tolerance
// test that stops one run an iteration earlier than the other would differ by the outer
// tolerance instead).
TEST(MovingGrid, TranslatingGridIsTheFixedSolutionSeenFromTheBody) {
  const grid::Block b = ring(33, 13, 3.0);
  const Eigen::Vector3d U(1.0, 0.3, 0.0);
  auto run = [&](bool moving) {
    FlowSettings s;
    s.nu = 0.02;
    s.dt = 0.05;
    s.max_outer = 4;
    s.outer_tolerance = 1e-14;
    s.momentum.rtol = 1e-10;
    s.pressure.rtol = 1e-10;
    if (moving) s.motion.velocity = -U;
    BoundaryCondition body, far;
    body.patch = "inner";
    far.patch = "outer";
    far.kind = grid::BoundaryKind::FarField;
    far.pressure_condition = PressureCondition::Freestream;
    const Eigen::Vector3d stream = moving ? Eigen::Vector3d::Zero() : U;
    far.velocity = [stream](const Eigen::Vector3d&, double) { return stream; };
    auto solver = std::make_unique<FlowSolver>(b, std::vector{body, far}, s);
    solver->set_initial([stream](const Eigen::Vector3d&, double) { return stream; }, {}, 0.0);
    return solver;
  };
  auto fixed = run(false);
  auto moving = run(true);
  double worst = 0.0;
  for (int n = 0; n < 40; ++n) {
    fixed->step();
    moving->step();
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t q = 0; q < fixed->layout().size(); ++q)
        worst = std::max(worst, std::abs(moving->velocity()[c][q] + U[static_cast<int>(c)] -
                                         fixed->velocity()[c][q]));
  }
  EXPECT_LT(worst, 1e-8);
  EXPECT_NEAR(moving->time(), 2.0, 1e-12);
  // the grid has moved by -U t, and the moment centre with it
  EXPECT_LT((moving->geometry().point(0) - fixed->geometry().point(0) + U * 2.0).norm(), 1e-12);
  const forces::Loads lf = wall_loads(*fixed, b, {{"inner"}, Eigen::Vector3d::Zero(), 1.0});
  const forces::Loads lm = wall_loads(*moving, b, {{"inner"}, Eigen::Vector3d::Zero(), 1.0});
  ASSERT_GT(lf.force().norm(), 0.01);  // the body does feel the stream
  EXPECT_LT((lm.force() - lf.force()).norm(), 1e-7 * lf.force().norm());
  EXPECT_LT((lm.moment() - lf.moment()).norm(), 1e-7 * lf.force().norm() * kR1);
}

// Taylor-Couette flow (inner cylinder turning at Omega, outer at rest) computed on a fixed
// ring and on the ring turning with the inner cylinder (omega = Omega: the inner wall rests on
// the grid, the outer wall moves at -omega x r relative to it). The steady inertial flow is the
// same, u_theta = A r + B / r, so the torque on the inner cylinder must agree with the fixed
// grid's and with the exact -4 pi rho nu B L. On the turning grid the nodal Cartesian
// components turn with the grid, so the steady state is a periodic one in the grid's frame,
// carried by the relative convection and the BDF2 time derivative.
TEST(MovingGrid, TurningGridGivesTheCouetteTorque) {
  const grid::Block b = ring(65, 17);
  const double nu = 0.2;
  // u_theta = A r + B / r with u(r1) = Omega r1, u(r2) = 0
  const double B = kOmega * kR1 * kR1 * kR2 * kR2 / (kR2 * kR2 - kR1 * kR1);
  const double exact = -4.0 * kPi * nu * B * kDz;  // rho = 1
  auto torque = [&](bool turning) {
    FlowSettings s;
    s.nu = nu;
    s.dt = 0.02;
    s.max_outer = 4;
    if (turning) s.motion.angular_velocity = {0.0, 0.0, kOmega};
    BoundaryCondition inner, outer;
    inner.patch = "inner";
    outer.patch = "outer";
    if (turning) {
      outer.velocity = [](const Eigen::Vector3d& x, double) {
        return Eigen::Vector3d(-spin(kOmega, x, Eigen::Vector3d::Zero()));
      };
    } else {
      inner.velocity = [](const Eigen::Vector3d& x, double) {
        return spin(kOmega, x, Eigen::Vector3d::Zero());
      };
    }
    FlowSolver solver(b, {inner, outer}, s);
    solver.set_initial({}, {}, 0.0);
    for (int n = 0; n < 250; ++n) solver.step();  // t = 5: four diffusion times (r2 - r1)^2 / nu
    return wall_loads(solver, b, {{"inner"}, Eigen::Vector3d::Zero(), 1.0}).moment().z();
  };
  const double fixed = torque(false), turning = torque(true);
  std::printf("torque: exact %.6f, fixed grid %.6f (%.2e), turning grid %.6f (%.2e)\n", exact,
              fixed, fixed / exact - 1.0, turning, turning / exact - 1.0);
  // 65 x 17 points: second order from the 0.25 % of 129 x 33 (test_wall_loads) gives about 1 %
  // (measured 1.03 %); the turning grid agrees with the fixed one to 1e-5 (measured), 1e-3 is
  // the bound: a grid velocity left out of the convection or of the walls costs the whole
  // torque.
  EXPECT_NEAR(fixed, exact, 1.5e-2 * std::abs(exact));
  EXPECT_NEAR(turning, fixed, 1e-3 * std::abs(fixed));
}

}  // namespace
}  // namespace carena::flow
