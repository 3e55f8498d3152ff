// Method of manufactured solutions on two overlapping curvilinear grids (issue 7, validation):
// the unsteady 3D solution of mms_solution.hpp on the skewed, stretched cube (exact velocity and
// pressure on its faces) with a warped box inside it, rotated 0.5 rad about z and 0.3 rad about
// x and shifted off the centre, whose faces are overset boundaries (priority over the cube).
// Three grid pairs refined together, dt proportional to h, to t = 0.2: the observed order of the
// velocity error over the active points of both grids must be at least 1.8 (L2 and Linf), as
// issue 7 asks; the pressure is reported. The interpolation at the fringes is trilinear (second
// order), so a lower order would point at the coupling, not at the single-grid scheme (which
// reaches 1.9 and more, test_mms.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "flow/flow_solver.hpp"
#include "mms_solution.hpp"
#include "overset_grids.hpp"

namespace carena::flow {
namespace {

using test::Manufactured;

struct Errors {
  double u_l2 = 0.0, u_inf = 0.0, p_l2 = 0.0, p_inf = 0.0;
  std::size_t receptors = 0, orphans = 0, cube_receptors = 0;
  long activated = 0;  ///< receptors that turned active (a moving box left them), all steps
};

bool full() {
  const char* v = std::getenv("CARENA_VALIDATE_FULL");
  return v && std::strcmp(v, "1") == 0;
}

/// The cube of n^3 points with the box of m^3 points (side 0.5) inside it, centred at `centre`.
grid::Grid overlapping(int n, int m, const Eigen::Vector3d& centre) {
  grid::Grid g;
  g.blocks.push_back(test::skewed_cube(n));
  g.blocks.push_back(test::rotated_box("box", m, 0.5, centre));
  return g;
}

/// How the box sits: fixed off the centre, or translating through the cube (it starts nearer
/// the centre, so that its fringe stays inside the cube to t = 0.2).
struct Placement {
  Eigen::Vector3d centre{0.58, 0.52, 0.56};
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

Errors run(int n, int m, bool conservative, const Placement& at = {}) {
  const Manufactured mm;
  BoundaryCondition bc;
  bc.patch = "mms";
  bc.kind = grid::BoundaryKind::Inflow;
  bc.velocity = [mm](const Eigen::Vector3d& x, double t) { return mm.velocity(x, t); };
  bc.pressure = [mm](const Eigen::Vector3d& x, double t) { return mm.pressure(x, t); };
  bc.pressure_condition = PressureCondition::Dirichlet;
  FlowSettings s;
  s.nu = mm.nu;
  s.dt = 0.05 * 8.0 / (n - 1);
  s.max_outer = 40;
  s.outer_tolerance = 1e-6;
  s.momentum.rtol = 1e-12;
  s.pressure.rtol = 1e-12;
  s.overset.priority = {0, 1};
  s.overset.conservative = conservative;
  const bool moving = at.velocity.norm() > 0.0;
  if (moving) {
    s.motion.velocity = at.velocity;
    s.moving_blocks = {1};
  }
  FlowSolver solver(overlapping(n, m, at.centre), std::vector{bc}, s);
  solver.set_initial([mm](const Eigen::Vector3d& x, double t) { return mm.velocity(x, t); },
                     [mm](const Eigen::Vector3d& x, double t) { return mm.pressure(x, t); }, 0.0);
  solver.set_source_function([mm](const Eigen::Vector3d& x, double t) { return mm.source(x, t); });
  Errors e;
  double imbalance = 0.0, worst_residual = 0.0;
  std::vector<OversetRole> before(solver.layout().size());
  while (solver.time() < 0.2 * (1.0 - 1e-12)) {
    for (std::size_t q = 0; q < before.size(); ++q) before[q] = solver.overset().role(q);
    const auto r = solver.step(0.2 - solver.time());
    for (std::size_t q = 0; q < before.size(); ++q) {
      e.activated +=
          before[q] == OversetRole::Interpolated && solver.overset().role(q) == OversetRole::Active;
    }
    imbalance = std::max(imbalance, r.fringe_imbalance);
    worst_residual = std::max(worst_residual, r.momentum_residual);
    if (std::getenv("CARENA_MMS_TRACE")) {
      std::printf("step %ld outer %d res %.2e div %.2e imbalance %.2e (uncorrected %.2e)\n", r.step,
                  r.outer, r.momentum_residual, r.continuity_residual, r.fringe_imbalance,
                  r.fringe_imbalance_uncorrected);
    }
  }
  std::size_t count = 0, worst = 0;
  const auto& lay = solver.layout();
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (!lay.owned(q) || !solver.boundaries().solved(q)) continue;
    const Eigen::Vector3d x = solver.geometry().point(q);
    const Eigen::Vector3d ue = mm.velocity(x, solver.time());
    for (std::size_t c = 0; c < 3; ++c) {
      const double d = solver.velocity()[c][q] - ue[static_cast<int>(c)];
      e.u_l2 += d * d;
      if (std::abs(d) > e.u_inf) worst = q;
      e.u_inf = std::max(e.u_inf, std::abs(d));
    }
    const double dp = solver.pressure()[q] - mm.pressure(x, solver.time());
    e.p_l2 += dp * dp;
    e.p_inf = std::max(e.p_inf, std::abs(dp));
    ++count;
  }
  e.u_l2 = std::sqrt(e.u_l2 / (3.0 * static_cast<double>(count)));
  if (std::getenv("CARENA_MMS_TRACE")) {
    const Ijk w = lay.ijk(worst);
    int replaced = 0;
    for (int d = 0; d < 3; ++d)
      for (int sg = -1; sg <= 1; sg += 2) {
        const long nb = lay.neighbour(w, d, sg);
        replaced += nb >= 0 && solver.boundaries().replaced(static_cast<std::size_t>(nb));
      }
    const Eigen::Vector3d x = solver.geometry().point(worst);
    std::printf(
        "largest velocity error at block %d (%d, %d, %d), x = (%.3f, %.3f, %.3f), %d "
        "replaced neighbours, boundary neighbour %d\n",
        w.block, w[0], w[1], w[2], x.x(), x.y(), x.z(), replaced, lay.on_boundary(w) ? 1 : 0);
  }
  e.p_l2 = std::sqrt(e.p_l2 / static_cast<double>(count));
  e.receptors = solver.overset().receptors();
  e.orphans = solver.overset().orphans();
  e.cube_receptors = solver.connectivity().blocks[0].fringe;
  std::printf(
      "cube %d^3, box %d^3%s%s: %zu receptors (%zu in the cube), %zu orphans, %ld activated; u L2 "
      "%.3e Linf %.3e  p L2 %.3e Linf %.3e; largest fringe imbalance %.2e\n",
      n, m, conservative ? " (conservative)" : "", moving ? " (box moving)" : "", e.receptors,
      e.cube_receptors, e.orphans, e.activated, e.u_l2, e.u_inf, e.p_l2, e.p_inf, imbalance);
  if (conservative) {
    EXPECT_LT(imbalance, 1e-6);
  }
  // Every step's outer iterations end at least four decades below their start (the tolerance
  // asks six; the first step, which starts from the exact fields, gets to about 1e-5 in the
  // 40 allowed). Before the first step's pressure increment was scaled to the BDF1 coefficient
  // (Projection::project), the conservative coupling's lagged faces grew a mode there from
  // n = 25 on: 1.8 after 40 iterations at n = 25, an error of order one at n = 33.
  EXPECT_LT(worst_residual, 1e-4) << "the outer iterations of some step did not converge";
  return e;
}

void order_study(bool conservative, const Placement& box = {}) {
  // cube and box of n^3 points each (the box's cells half the cube's mean size)
  // short form (CI): 13, 17, 21 points per side, the conservative variant 13, 17
  // Full form: a family refined by 2 (9, 17, 33), the constant ratio an order study wants, for
  // both couplings (the conservative one about 13 minutes). On the non-nested 13, 17, 21, 25 the
  // velocity's Linf order falls to 1.45 (implicit) and 1.59 (conservative) on the last pair:
  // open, docs/overset.md. CARENA_OVERSET_MMS_GRIDS="13,17,21,25" runs another family.
  // The moving box runs 13, 17 in both forms: its point is the history of the receptors that
  // turn active, and re-interpolated histories gave it a velocity Linf order of 0.19 there (2.00
  // now). On 9, 17, 33 (measured once, 23 December) its orders were L2 1.97, 1.95 and Linf 2.01,
  // 1.79, the largest error at a corner of the box's own first active layer (block 1,
  // (2, 2, 18)), not at a point that turned active; the fixed box gives 1.81 on that family.
  const bool moving = box.velocity.norm() > 0.0;
  std::vector<int> n = moving         ? std::vector<int>{13, 17}
                       : full()       ? std::vector<int>{9, 17, 33}
                       : conservative ? std::vector<int>{13, 17}
                                      : std::vector<int>{13, 17, 21};
  if (const char* v = std::getenv("CARENA_OVERSET_MMS_GRIDS")) {
    n.clear();
    std::string list(v);
    for (std::size_t at = 0; at < list.size();) {
      const std::size_t comma = std::min(list.find(',', at), list.size());
      n.push_back(std::stoi(list.substr(at, comma - at)));
      at = comma + 1;
    }
  }
  std::vector<Errors> e;
  for (int k : n) e.push_back(run(k, k, conservative, box));
  for (std::size_t g = 1; g < e.size(); ++g) {
    const double r = std::log(static_cast<double>(n[g] - 1) / (n[g - 1] - 1));
    const double ul2 = std::log(e[g - 1].u_l2 / e[g].u_l2) / r;
    const double uinf = std::log(e[g - 1].u_inf / e[g].u_inf) / r;
    const double pl2 = std::log(e[g - 1].p_l2 / e[g].p_l2) / r;
    const double pinf = std::log(e[g - 1].p_inf / e[g].p_inf) / r;
    std::printf("order %d -> %d: u L2 %.2f Linf %.2f  p L2 %.2f Linf %.2f\n", n[g - 1], n[g], ul2,
                uinf, pl2, pinf);
    EXPECT_EQ(e[g].orphans, 0u);
    // the two grids exchange both ways: the cube is blanked where the box is active
    EXPECT_GT(e[g].cube_receptors, 0u);
    if (moving) {
      EXPECT_GT(e[g].activated, 0);
    }
    if (g + 1 == e.size()) {
      EXPECT_GE(ul2, 1.8);
      EXPECT_GE(uinf, 1.8);
    }
  }
}

TEST(OversetMms, SpaceOrderOnTwoOverlappingGrids) {
  order_study(false);
}

TEST(OversetMms, SpaceOrderWithTheConservativeCorrection) {
  order_study(true);
}

TEST(OversetMms, SpaceOrderWithTheBoxMovingThroughTheCube) {
  // The box translates at (0.4, 0.2, 0) (0.09 by t = 0.2, one to two of the cube's cells), the
  // connectivity assembled again every step: the cube's points it leaves turn from holes into
  // receptors and then active, and take their BDF2 history with them. Their history must be
  // their own interpolation at each time level, not a re-interpolation from the moved donors
  // (a shift of U dt, first order: docs/overset.md).
  Placement at;
  at.centre = {0.52, 0.49, 0.56};
  at.velocity = {0.4, 0.2, 0.0};
  order_study(false, at);
}

}  // namespace
}  // namespace carena::flow
