// The SST k-omega model (turbulence::SstModel): its closure against the log layer, the free
// stream and the limiters, and the model run by the flow solver on decaying homogeneous
// turbulence, whose k and omega have an exact solution.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "../flow/overset_grids.hpp"
#include "flow/box_grid.hpp"
#include "flow/flow_solver.hpp"
#include "log_layer.hpp"
#include "turbulence/sst.hpp"

namespace carena::turbulence {
namespace {

const SstConstants kC;

// The log layer (Wilcox 2006, section 4.6.1): with the friction velocity u_tau at height y,
// k = u_tau^2 / sqrt(beta*), omega = u_tau / (sqrt(beta*) kappa y), du/dy = u_tau / (kappa y).
// The closure must give the inner layer (F1 = 1), nu_t = kappa u_tau y (a1 omega exceeds S,
// so the limiter is off), and production equal to dissipation, u_tau^3 / (kappa y).
TEST(SstClosure, LogLayerIsInEquilibrium) {
  const double ut = 0.05, y = 0.01, nu = 1e-6;
  SstPoint p = test::log_layer_point(kC, ut, y, nu);
  p.grad_k.setZero();
  p.grad_omega = Eigen::Vector3d(0.0, -p.omega / y, 0.0);
  const SstTerms t = SstModel::closure(kC, p);
  EXPECT_NEAR(t.f1, 1.0, 1e-12);
  EXPECT_NEAR(t.nu_t, kC.kappa * ut * y, 1e-15);
  EXPECT_NEAR(t.k_production, ut * ut * ut / (kC.kappa * y), 1e-12);
  EXPECT_NEAR(t.k_destruction * p.k, t.k_production, 1e-12);
  EXPECT_NEAR(t.sigma_k, kC.sigma_k1, 1e-12);
  EXPECT_NEAR(t.sigma_w, kC.sigma_w1, 1e-12);
  EXPECT_NEAR(t.w_destruction, kC.beta1 * p.omega, 1e-9);  // no cross diffusion in the inner set
}

// Far from any wall (no wall distance) the outer set holds, and where grad k . grad omega < 0
// the cross-diffusion term is a destruction, so the omega solve keeps its sign.
TEST(SstClosure, FreeStreamTakesTheOuterSetAndNegativeCrossDiffusionDestroys) {
  SstPoint p;
  p.k = 0.01;
  p.omega = 2.0;
  p.nu = 1e-5;
  p.wall_distance = std::numeric_limits<double>::infinity();
  p.grad_k = Eigen::Vector3d(0.1, 0.0, 0.0);
  p.grad_omega = Eigen::Vector3d(-3.0, 0.0, 0.0);
  p.grad_u(0, 1) = 0.5;
  const SstTerms t = SstModel::closure(kC, p);
  EXPECT_EQ(t.f1, 0.0);
  EXPECT_EQ(t.f2, 0.0);
  EXPECT_NEAR(t.sigma_k, kC.sigma_k2, 1e-15);
  EXPECT_NEAR(t.sigma_w, kC.sigma_w2, 1e-15);
  const double cross = 2.0 * kC.sigma_w2 * p.grad_k.dot(p.grad_omega) / p.omega;  // < 0
  EXPECT_NEAR(t.w_production, kC.alpha2 * 0.25, 1e-15);                           // S = 0.5
  EXPECT_NEAR(t.w_destruction, kC.beta2 * p.omega - cross / p.omega, 1e-15);
  EXPECT_NEAR(t.nu_t, p.k / p.omega, 1e-15);  // F2 = 0: no limiter
}

// In strong shear near a wall (F2 = 1, S > a1 omega) the eddy viscosity is a1 k / S (Bradshaw's
// assumption), and the production limiter caps P at 10 beta* k omega.
TEST(SstClosure, LimitersActInStrongShear) {
  SstPoint p;
  p.k = 1.0;
  p.omega = 1.0;
  p.nu = 1e-3;
  p.wall_distance = 1e-3;  // 500 nu / (d^2 omega) = 5e5: F2 = 1
  p.grad_u(0, 1) = 100.0;  // S = 100
  const SstTerms t = SstModel::closure(kC, p);
  EXPECT_NEAR(t.f2, 1.0, 1e-12);
  EXPECT_NEAR(t.nu_t, kC.a1 * p.k / 100.0, 1e-15);
  EXPECT_NEAR(t.k_production, 10.0 * kC.beta_star * p.k * p.omega, 1e-12);  // nu_t S^2 = 31
}

// Wall values of omega in a closed box (the four walls of a one-cell-thick cavity): every wall
// point, corners included, takes 60 nu / (beta1 d1^2) with d1 the wall distance of the interior
// point next to it (the diagonal one at a corner), never the free-stream value; k is 0 there.
TEST(SstModel, WallOmegaIsSetAtEveryWallPointIncludingCorners) {
  flow::BoxSpec spec;
  spec.points = {9, 9, 2};
  grid::Block b = flow::make_box(spec);
  std::vector<flow::BoundaryCondition> walls;
  for (const char* name : {"imin", "imax", "jmin", "jmax"}) {
    flow::BoundaryCondition w;
    w.patch = name;
    walls.push_back(w);
  }
  flow::FlowSettings fs;
  fs.nu = 1e-3;
  fs.dt = 0.01;
  flow::FlowSolver flow(b, walls, fs);
  flow.set_initial({}, {}, 0.0);
  SstModel sst(flow, SstSettings{});
  flow.step();
  const double h = 1.0 / 8.0;
  int corners = 0;
  for (const auto& bp : flow.boundaries().points()) {
    const Eigen::Vector3d x = flow.geometry().point(bp.node);
    const bool corner =
        std::min(x.x(), 1.0 - x.x()) < 1e-12 && std::min(x.y(), 1.0 - x.y()) < 1e-12;
    corners += corner ? 1 : 0;
    // the interior neighbour is h from the nearest wall, also diagonally at a corner
    EXPECT_NEAR(sst.omega()[bp.node], 60.0 * fs.nu / (kC.beta1 * h * h), 1e-9) << x.transpose();
    EXPECT_EQ(sst.k()[bp.node], 0.0);
  }
  EXPECT_EQ(corners, 4);
}

// Decaying homogeneous turbulence (no mean flow, triply periodic, no wall: the outer set):
//   d omega/dt = -beta2 omega^2,  dk/dt = -beta* k omega,
//   omega = w0 / (1 + beta2 w0 t),  k = k0 (1 + beta2 w0 t)^(-beta*/beta2)
// (Wilcox 2006, section 4.5.1). The model's solves inside the flow's outer iterations must
// reach it at second order in time (BDF2).
TEST(SstModel, DecayingTurbulenceFollowsTheExactSolution) {
  const double k0 = 1e-2, w0 = 5.0, t_end = 1.0;
  std::vector<double> err;
  const std::vector<double> dts{0.1, 0.05, 0.025};
  for (double dt : dts) {
    grid::Block b("box", 5, 5, 5);
    for (int k = 0; k < 5; ++k) {
      for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) b.set_point(i, j, k, Eigen::Vector3d(i, j, k) * 0.25);
    }
    for (int f = 0; f < 6; ++f)
      b.set_face(static_cast<grid::Face>(f), grid::BoundaryKind::Periodic);
    flow::FlowSettings fs;
    fs.nu = 1e-5;
    fs.dt = dt;
    fs.max_outer = 4;
    flow::FlowSolver flow(b, {}, fs);
    flow.set_initial({}, {}, 0.0);
    SstSettings ss;
    ss.solver.rtol = 1e-13;
    SstModel sst(flow, ss);
    sst.set([k0](const Eigen::Vector3d&, double) { return k0; },
            [w0](const Eigen::Vector3d&, double) { return w0; });
    while (flow.time() < t_end * (1.0 - 1e-12)) flow.step(t_end - flow.time());
    const double s = 1.0 + kC.beta2 * w0 * t_end;
    const double k_exact = k0 * std::pow(s, -kC.beta_star / kC.beta2), w_exact = w0 / s;
    double e = 0.0;
    for (std::size_t q = 0; q < flow.layout().size(); ++q) {
      e = std::max(e, std::abs(sst.k()[q] - k_exact) / k_exact);
      e = std::max(e, std::abs(sst.omega()[q] - w_exact) / w_exact);
    }
    err.push_back(e);
  }
  for (std::size_t g = 1; g < err.size(); ++g) {
    const double order = std::log2(err[g - 1] / err[g]);
    std::printf("dt %.3f -> %.3f: relative error %.3e -> %.3e, order %.2f\n", dts[g - 1], dts[g],
                err[g - 1], err[g], order);
    EXPECT_GE(order, 1.9);
  }
}

// The same decaying turbulence with a warped, rotated box grid moving through the periodic box
// (overset, assembled again every step, 4.4 background cells a step, so that holes turn active
// at once): k and omega stay uniform only if every re-assembly carries both time levels BDF2
// keeps onto the new receptors and onto those points, and holes keep omega finite. Every point
// that is not a hole must hold one value to round-off.
TEST(SstModel, DecayingTurbulenceStaysUniformAroundAMovingOversetGrid) {
  const double k0 = 1e-2, w0 = 5.0;
  const auto periodic_box = [] {
    grid::Block b("box", 33, 33, 33);
    for (int k = 0; k < 33; ++k)
      for (int j = 0; j < 33; ++j)
        for (int i = 0; i < 33; ++i) b.set_point(i, j, k, Eigen::Vector3d(i, j, k) * 0.25);
    for (int f = 0; f < 6; ++f)
      b.set_face(static_cast<grid::Face>(f), grid::BoundaryKind::Periodic);
    return b;
  };
  const auto run = [&](bool overset, long* uncovered) {
    grid::Grid g;
    g.blocks.push_back(periodic_box());
    flow::FlowSettings fs;
    fs.nu = 1e-5;
    fs.dt = 0.05;
    fs.max_outer = 4;
    if (overset) {
      g.blocks.push_back(flow::test::rotated_box("inner", 33, 3.2, {2.9, 4.0, 4.0}));
      fs.overset.priority = {0, 1};
      fs.motion.velocity = {22.0, 0.0, 0.0};
      fs.moving_blocks = {1};
    }
    auto flow = std::make_unique<flow::FlowSolver>(g, std::vector<flow::BoundaryCondition>{}, fs);
    flow->set_initial({}, {}, 0.0);
    SstSettings ss;
    ss.solver.rtol = 1e-13;
    auto sst = std::make_unique<SstModel>(*flow, ss);
    sst->set([k0](const Eigen::Vector3d&, double) { return k0; },
             [w0](const Eigen::Vector3d&, double) { return w0; });
    for (int step = 0; step < 2; ++step) flow->step();
    if (uncovered != nullptr) *uncovered = flow->uncovered_at_once();
    return std::make_pair(std::move(flow), std::move(sst));
  };
  const auto [one_flow, one] = run(false, nullptr);
  long uncovered = 0;
  const auto [flow, sst] = run(true, &uncovered);
  const double k_one = one->k()[0], w_one = one->omega()[0];
  EXPECT_LT(k_one, 0.98 * k0);  // it decayed
  EXPECT_GT(uncovered, 0);      // 1.1 m a step: holes turn active at once
  // Uniform to round-off within the overset run (against its first active point); against the
  // one-grid run to what the outer iterations leave (the two runs may stop after different
  // counts, and omega's destruction is linearized at the iterate: measured 4.3e-7).
  std::size_t first = 0;
  while (flow->overset().role(first) != flow::OversetRole::Active) ++first;
  const double k_ref = sst->k()[first], w_ref = sst->omega()[first];
  EXPECT_NEAR(k_ref / k_one, 1.0, 1e-5);
  EXPECT_NEAR(w_ref / w_one, 1.0, 1e-5);
  double dk = 0.0, dw = 0.0;
  std::size_t holes = 0;
  for (std::size_t q = 0; q < flow->layout().size(); ++q) {
    if (flow->overset().role(q) == flow::OversetRole::Hole) {
      ++holes;
      EXPECT_EQ(sst->k()[q], 0.0);
      EXPECT_EQ(sst->omega()[q], sst->freestream_omega());
      continue;
    }
    dk = std::max(dk, std::abs(sst->k()[q] / k_ref - 1.0));
    dw = std::max(dw, std::abs(sst->omega()[q] / w_ref - 1.0));
  }
  EXPECT_GT(holes, 0u);
  EXPECT_LT(dk, 1e-11);
  EXPECT_LT(dw, 1e-11);
  std::printf(
      "moving overset box: %ld holes turned active at once, k and omega uniform to %.1e and %.1e\n",
      uncovered, dk, dw);
}

}  // namespace
}  // namespace carena::turbulence
