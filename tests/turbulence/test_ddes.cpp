// DDES on SST (turbulence::DdesModel): the shielding function against the log layer (r_d = 1:
// shielded, RANS however fine the grid), the LES branch away from walls on a fine grid and the
// RANS branch on a coarse one, and the model run by the flow solver on decaying homogeneous
// turbulence in the LES branch, whose k has an exact solution.
#include <gtest/gtest.h>

#include <cmath>

#include "flow/flow_solver.hpp"
#include "log_layer.hpp"
#include "turbulence/ddes.hpp"

namespace carena::turbulence {
namespace {

const SstConstants kC;
const DdesConstants kD;

// The log layer (as in test_sst.cpp): nu_t = kappa u_tau y and S = Omega = u_tau / (kappa y),
// so r_d = (nu_t + nu) / (kappa^2 y^2 S) = 1 + nu / (kappa u_tau y) >= 1 and
// f_d = 1 - tanh(20^3 r_d^3) = 0: the boundary layer stays RANS even where h_max is far below
// the RANS length (the grid-induced separation that DDES was made to prevent).
TEST(DdesBlend, LogLayerIsShielded) {
  const double ut = 0.05, y = 0.01, nu = 1e-6;
  SstPoint p = test::log_layer_point(kC, ut, y, nu);
  const SstTerms t = SstModel::closure(kC, p);
  const DdesTerms d = DdesModel::blend(kC, kD, p, t, 1e-4 * y);
  EXPECT_NEAR(d.r_d, 1.0 + nu / (kC.kappa * ut * y), 1e-9);
  EXPECT_LT(d.f_d, 1e-12);
  EXPECT_LT(d.l_les, d.l_rans);  // the grid alone would switch to LES
  EXPECT_NEAR(d.l_ddes, d.l_rans, 1e-12 * d.l_rans);
  EXPECT_EQ(d.k_destruction, t.k_destruction);  // beta* omega
}

// Far from walls, in shear: r_d << 1, f_d = 1. On a fine grid (l_LES < l_RANS) k is destroyed
// at sqrt(k) / (C_DES h_max) with the outer set's C_DES = 0.61; on a coarse grid
// (l_LES > l_RANS) the model stays SST.
TEST(DdesBlend, AwayFromWallsTheGridChoosesLesOrRans) {
  SstPoint p;
  p.k = 1e-2;
  p.omega = 1.0;
  p.nu = 1e-6;
  p.wall_distance = 100.0;
  p.grad_u(0, 1) = 2.0;
  const SstTerms t = SstModel::closure(kC, p);
  ASSERT_LT(t.f1, 1e-7);
  const double l_rans = std::sqrt(p.k) / (kC.beta_star * p.omega);  // 1.11
  const DdesTerms fine = DdesModel::blend(kC, kD, p, t, 0.1);
  const double rate = std::sqrt(0.5 * (t.strain * t.strain + t.vorticity * t.vorticity));
  EXPECT_NEAR(fine.r_d, (t.nu_t + p.nu) / (kC.kappa * kC.kappa * 1e4 * rate), 1e-15);
  EXPECT_NEAR(fine.f_d, 1.0 - std::tanh(std::pow(20.0 * fine.r_d, 3.0)), 1e-15);
  EXPECT_GT(fine.f_d, 0.999);
  EXPECT_NEAR(fine.l_rans, l_rans, 1e-12);
  EXPECT_NEAR(fine.l_les, (0.78 * t.f1 + 0.61 * (1.0 - t.f1)) * 0.1, 1e-15);
  EXPECT_NEAR(fine.l_ddes, fine.l_rans - fine.f_d * (fine.l_rans - fine.l_les), 1e-15);
  EXPECT_NEAR(fine.k_destruction, std::sqrt(p.k) / fine.l_ddes, 1e-12);
  EXPECT_GT(fine.k_destruction, 15.0 * t.k_destruction);
  const DdesTerms coarse = DdesModel::blend(kC, kD, p, t, 5.0);
  EXPECT_EQ(coarse.l_ddes, coarse.l_rans);
  EXPECT_EQ(coarse.k_destruction, t.k_destruction);
  // on the wall, and with no wall at all
  p.wall_distance = 0.0;
  EXPECT_EQ(DdesModel::blend(kC, kD, p, SstModel::closure(kC, p), 0.1).f_d, 0.0);
  p.wall_distance = std::numeric_limits<double>::infinity();
  EXPECT_EQ(DdesModel::blend(kC, kD, p, SstModel::closure(kC, p), 0.1).f_d, 1.0);
}

// Decaying homogeneous turbulence with no wall (f_d = 1) on a grid of spacing 0.25 (h_max =
// 0.25, l_LES = 0.61 h = 0.1525) from k0 = 1, omega0 = 5 (l_RANS = 2.2): the LES branch holds to
// t = 0.2 (l_RANS 1.45 there), where
//   dk/dt = -k^(3/2) / l_LES  ->  1 / sqrt(k) = 1 / sqrt(k0) + t / (2 l_LES),
//   d omega/dt = -beta2 omega^2  ->  omega = w0 / (1 + beta2 w0 t).
// Reached at second order in time (BDF2) inside the flow's outer iterations.
TEST(DdesModel, DecayingTurbulenceInTheLesBranchFollowsTheExactSolution) {
  const double k0 = 1.0, w0 = 5.0, t_end = 0.2, l_les = 0.61 * 0.25;
  std::vector<double> err;
  const std::vector<double> dts{0.02, 0.01, 0.005};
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
    fs.max_outer = 6;
    fs.outer_tolerance = 1e-8;
    flow::FlowSolver flow(b, {}, fs);
    flow.set_initial({}, {}, 0.0);
    SstSettings ss;
    ss.solver.rtol = 1e-13;
    DdesModel ddes(flow, ss);
    ddes.set([k0](const Eigen::Vector3d&, double) { return k0; },
             [w0](const Eigen::Vector3d&, double) { return w0; });
    while (flow.time() < t_end * (1.0 - 1e-12)) flow.step(t_end - flow.time());
    const double sk = 1.0 / (1.0 / std::sqrt(k0) + t_end / (2.0 * l_les));
    const double k_exact = sk * sk, w_exact = w0 / (1.0 + kC.beta2 * w0 * t_end);
    double e = 0.0;
    for (std::size_t q = 0; q < flow.layout().size(); ++q) {
      e = std::max(e, std::abs(ddes.k()[q] - k_exact) / k_exact);
      e = std::max(e, std::abs(ddes.omega()[q] - w_exact) / w_exact);
      EXPECT_NEAR(ddes.largest_edge()[q], 0.25, 1e-12);
      EXPECT_EQ(ddes.shielding()[q], 1.0);
    }
    err.push_back(e);
  }
  for (std::size_t g = 1; g < err.size(); ++g) {
    const double order = std::log2(err[g - 1] / err[g]);
    std::printf("dt %.4f -> %.4f: relative error %.3e -> %.3e, order %.2f\n", dts[g - 1], dts[g],
                err[g - 1], err[g], order);
    EXPECT_GE(order, 1.9);
  }
}

}  // namespace
}  // namespace carena::turbulence
