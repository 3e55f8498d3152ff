// Wall forces and moments of a flow field (flow::wall_loads) against exact values: the torque
// of circular Couette (Taylor-Couette) flow between two cylinders on a ring grid, converging at
// second order; the Archimedes force of a
// linear pressure on each cylinder; plane Couette shear, exact on a box; bad patch names.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "flow/box_grid.hpp"
#include "flow/flow_solver.hpp"
#include "flow/ring_grid.hpp"
#include "flow/wall_loads.hpp"

namespace carena::flow {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR1 = 0.5, kR2 = 1.0, kDz = 0.1, kOmega = 2.0, kNu = 0.01, kRho = 1000.0;

/// The ring between kR1 (j = 0) and kR2, one cell thick in z.
grid::Block ring(int ni, int nj) {
  return testing::ring_block(ni, nj, kR1, kR2, kDz);
}

Eigen::Vector3d couette(const Eigen::Vector3d& x, double);

/// The inner wall turns at kOmega (the Couette solution's own wall velocity), the outer rests.
std::vector<BoundaryCondition> walls() {
  BoundaryCondition inner, outer;
  inner.patch = "inner";
  inner.velocity = couette;
  outer.patch = "outer";
  return {inner, outer};
}

FlowSettings settings() {
  FlowSettings s;
  s.nu = kNu;
  return s;
}

// Inner cylinder turning at kOmega, outer at rest: u_theta = A r + B / r.
constexpr double kB = kOmega * kR1 * kR1 * kR2 * kR2 / (kR2 * kR2 - kR1 * kR1);
constexpr double kA = -kOmega * kR1 * kR1 / (kR2 * kR2 - kR1 * kR1);

Eigen::Vector3d couette(const Eigen::Vector3d& x, double) {
  const double r = std::hypot(x.x(), x.y());
  const double ut = kA * r + kB / r;
  return {-ut * x.y() / r, ut * x.x() / r, 0.0};
}

TEST(WallLoadsTest, TaylorCouetteTorqueConvergesAtSecondOrder) {
  // Torque of the fluid on the inner cylinder -4 pi mu B L, on the outer +4 pi mu B L (the
  // shear stress tau_r_theta = -2 mu B / r^2); no net force on either.
  const double exact = 4.0 * kPi * kRho * kNu * kB * kDz;
  {
    double err[3];
    for (int level = 0; level < 3; ++level) {
      const int ni = 32 * (1 << level) + 1, nj = 8 * (1 << level) + 1;
      const grid::Block b = ring(ni, nj);
      FlowSolver solver(b, walls(), settings());
      solver.set_initial(couette, {}, 0.0);
      const forces::Loads in = wall_loads(solver, b, {{"inner"}, Eigen::Vector3d::Zero(), kRho});
      const forces::Loads out = wall_loads(solver, b, {{"outer"}, Eigen::Vector3d::Zero(), kRho});
      err[level] = std::abs(in.moment().z() + exact) / exact;
      EXPECT_NEAR(out.moment().z(), exact, 2.0 * err[level] * exact + 1e-12);
      EXPECT_LT(in.force().norm(), 1e-9 * exact / kR1);
      EXPECT_NEAR(in.area, 2.0 * kPi * kR1 * kDz, 2e-2 * kR1 * kDz);
      // Pressure zero: the whole load is viscous.
      EXPECT_EQ(in.pressure_moment.norm(), 0.0);
    }
    for (int k = 0; k < 2; ++k) EXPECT_GE(std::log2(err[k] / err[k + 1]), 1.9) << "level " << k;
    // Finest grid (129 x 33): 0.25 % measured. A first-order wall gradient would leave about
    // h / r1 = 3 %.
    EXPECT_LT(err[2], 5e-3);
  }
}

TEST(WallLoadsTest, LinearPressureGivesTheArchimedesForceOnEachCylinder) {
  // p = g x (kinematic): the inner body feels -pi r1^2 L rho g e_x, the outer wall (a body
  // around the fluid) +pi r2^2 L rho g e_x. The cell rule on the polygonal section converges
  // at second order; 129 points around leave 4e-4 relative.
  const double g = 3.0;
  {
    const grid::Block b = ring(129, 9);
    FlowSolver solver(b, walls(), settings());
    solver.set_initial(
        {}, [&](const Eigen::Vector3d& x, double) { return g * x.x(); }, 0.0);
    const forces::Loads in = wall_loads(solver, b, {{"inner"}, Eigen::Vector3d::Zero(), kRho});
    const forces::Loads out = wall_loads(solver, b, {{"outer"}, Eigen::Vector3d::Zero(), kRho});
    const double fi = -kPi * kR1 * kR1 * kDz * kRho * g, fo = kPi * kR2 * kR2 * kDz * kRho * g;
    EXPECT_NEAR(in.force().x(), fi, 1e-3 * std::abs(fi));
    EXPECT_NEAR(out.force().x(), fo, 1e-3 * std::abs(fo));
    EXPECT_LT(std::abs(in.force().y()), 1e-9 * std::abs(fi));
    // Both together: the force of the pressure on the fluid annulus, reversed.
    const forces::Loads all = wall_loads(solver, b, {{}, Eigen::Vector3d::Zero(), kRho});
    EXPECT_NEAR(all.force().x(), in.force().x() + out.force().x(), 1e-9 * std::abs(fo));
  }
}

TEST(WallLoadsTest, PlaneCouetteShearIsExactOnEveryPairOfFaces) {
  // Walls normal to index direction d (the min face at rest, the max face moving along
  // t = d + 1), periodic in the other two: u_t = U x_d / H, p = p0. Min wall: F = rho nu U / H A
  // along t and -rho p0 A along d; max wall: the opposite. Linear fields: exact differences.
  // Every direction, so the orientation of i, j and k faces is checked.
  const double u0 = 1.5, h = 0.5, p0 = 0.25;
  for (int d = 0; d < 3; ++d) {
    const int t = (d + 1) % 3, o = (d + 2) % 3;
    BoxSpec spec;
    spec.points = {6, 6, 6};
    spec.thin = false;
    std::array<double, 3> len{1.0, 1.0, 1.0};
    len[static_cast<std::size_t>(d)] = h;
    len[static_cast<std::size_t>(t)] = 2.0;
    len[static_cast<std::size_t>(o)] = 0.8;
    for (std::size_t c = 0; c < 3; ++c) spec.upper[c] = len[c];
    grid::Block block = make_box(spec);
    block.patches().clear();
    for (int e = 0; e < 3; ++e) {
      const auto lo = static_cast<grid::Face>(2 * e), hi = static_cast<grid::Face>(2 * e + 1);
      if (e == d) {
        block.set_face(lo, grid::BoundaryKind::Wall, "bottom");
        block.set_face(hi, grid::BoundaryKind::Wall, "top");
      } else {
        const std::string name = "periodic" + std::to_string(e);
        block.set_face(lo, grid::BoundaryKind::Periodic, name);
        block.set_face(hi, grid::BoundaryKind::Periodic, name);
      }
    }
    Eigen::Vector3d lid = Eigen::Vector3d::Zero();
    lid[t] = u0;
    BoundaryCondition bottom, top;
    bottom.patch = "bottom";
    top.patch = "top";
    top.velocity = [lid](const Eigen::Vector3d&, double) { return lid; };
    FlowSolver solver(block, {bottom, top}, settings());
    solver.set_initial(
        [&](const Eigen::Vector3d& x, double) { return Eigen::Vector3d(lid * x[d] / h); },
        [&](const Eigen::Vector3d&, double) { return p0; }, 0.0);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // the bottom plate's centre
    centre[t] = 0.5 * len[static_cast<std::size_t>(t)];
    centre[o] = 0.5 * len[static_cast<std::size_t>(o)];
    const forces::Loads lb = wall_loads(solver, block, {{"bottom"}, centre, kRho});
    const forces::Loads lt = wall_loads(solver, block, {{"top"}, centre, kRho});
    const double area = len[static_cast<std::size_t>(t)] * len[static_cast<std::size_t>(o)];
    const double tau = kRho * kNu * u0 / h, scale = tau * area;
    SCOPED_TRACE("walls normal to direction " + std::to_string(d));
    EXPECT_NEAR(lb.viscous_force[t], scale, 1e-10 * scale);
    EXPECT_NEAR(lb.pressure_force[d], -kRho * p0 * area, 1e-12);
    EXPECT_NEAR(lt.viscous_force[t], -scale, 1e-10 * scale);
    EXPECT_NEAR(lt.pressure_force[d], kRho * p0 * area, 1e-12);
    EXPECT_NEAR(lb.area, area, 1e-12);
    // The bottom loads act in the plane of the centre, symmetrically: no moment. The top
    // plate's shear acts at height h above it: M = h e_d x F_t e_t = h F_t e_o.
    EXPECT_LT(lb.moment().norm(), 1e-9 * scale);
    EXPECT_NEAR(lt.moment()[o], h * lt.force()[t], 1e-9 * scale);
    // The distribution: at every point of each wall's first grid line the shear is tau along
    // t (the drag of the fluid on the wall, +t on the bottom, -t on the top) and p = p0.
    for (const auto& [name, sign] : {std::pair{"bottom", 1.0}, std::pair{"top", -1.0}}) {
      const auto samples =
          wall_samples(solver, grid::single_block_grid(block), {{name}, centre, kRho});
      const int t1 = d == 0 ? 1 : 0;
      ASSERT_EQ(samples.size(), static_cast<std::size_t>(block.dim(t1)));
      for (const WallSample& w : samples) {
        EXPECT_EQ(w.patch, name);
        Eigen::Vector3d expected = Eigen::Vector3d::Zero();
        expected[t] = sign * tau;
        EXPECT_LT((w.shear - expected).norm(), 1e-10 * tau);
        EXPECT_NEAR(w.p, kRho * p0, 1e-12);
      }
    }
  }
}

TEST(WallLoadsTest, UnknownOrNonWallPatchesAreErrors) {
  const grid::Block b = ring(17, 5);
  FlowSolver solver(b, walls(), settings());
  solver.set_initial({}, {}, 0.0);
  try {
    wall_loads(solver, b, {{"hull"}, Eigen::Vector3d::Zero(), 1.0});
    FAIL() << "no error for an unknown patch";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'hull'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(wall_loads(solver, b, {{"seam"}, Eigen::Vector3d::Zero(), 1.0}), Error);
}

}  // namespace
}  // namespace carena::flow
