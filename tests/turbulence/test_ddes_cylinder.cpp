// DDES switching on the circular cylinder at Re 3900 (the set-up of
// cases/cylinder_re3900_ddes.toml, built here in-process so that the fields can be inspected): the
// shielding function f_d must hold the attached boundary layer on the front of the cylinder in RANS
// (f_d near 0) while the separated wake runs in the LES branch (f_d near 1 and l_DDES below
// l_RANS). A one-cell-thick grid cannot carry three-dimensional turbulence: what is checked is the
// model's switching, not a resolved Re 3900 wake. The map of f_d goes to docs/validation.md.
//
// Regions: the boundary layer is the points between 20 and 70 degrees from the front
// stagnation point (either side) within 0.02 D of the wall (inside the layer: its thickness
// there is about 0.05 D); the wake is 1 < x/D < 4, |y|/D < 1. Required: f_d below 0.1 at every
// boundary-layer point (shielded), above 0.9 on the wake's mean, and the LES branch active
// (l_DDES < 0.99 l_RANS) at half of the wake's points or more. Measured figures are printed and
// reported.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "flow/flow_config.hpp"
#include "flow/flow_solver.hpp"
#include "grid/ogrid.hpp"
#include "io/plot.hpp"
#include "support/validation.hpp"
#include "turbulence/ddes.hpp"

namespace carena::turbulence {
namespace {

struct Regions {
  double bl_max_fd = 0.0, bl_mean_fd = 0.0, bl_les = 0.0;
  double wake_mean_fd = 0.0, wake_les = 0.0;
  int bl_points = 0, wake_points = 0;
};

struct Outcome {
  Regions r;
  std::vector<double> x, y, fd, ratio;  ///< the window x in [-1, 5], |y| < 2.5 for the maps
};

Outcome run(int ni, int nj, double t_end) {
  grid::OGridParams g;
  g.radius = 0.5;
  g.outer_radius = 20.0;
  g.ni = ni;
  g.nj = nj;
  g.first_spacing = 0.002;
  g.span = 0.1;
  grid::Block block = grid::generate_ogrid(g);
  auto& ps = block.patches();
  std::erase_if(ps, [](const grid::Patch& p) {
    return p.face == grid::Face::KMin || p.face == grid::Face::KMax;
  });
  block.set_face(grid::Face::KMin, grid::BoundaryKind::Periodic, "thin");
  block.set_face(grid::Face::KMax, grid::BoundaryKind::Periodic, "thin");
  flow::BoundaryCondition wall, far;
  wall.patch = "cylinder";
  far.patch = "farfield";
  far.kind = grid::BoundaryKind::FarField;
  far.velocity = [](const Eigen::Vector3d&, double) { return Eigen::Vector3d(1.0, 0.0, 0.0); };
  far.pressure_condition = flow::default_pressure_condition(far.kind);
  flow::FlowSettings fs;
  fs.nu = 1.0 / 3900.0;
  fs.dt = 0.02;
  fs.max_outer = 4;
  fs.scheme = flow::ConvectionScheme::FourthOrderUpwindBiased;
  fs.pressure.amg_coarsening = "HMIS";
  fs.pressure.amg_interpolation = "ext+i";
  flow::FlowSolver flow(block, {wall, far}, fs);
  flow::InitialSpec init;
  init.velocity = {1.0, 0.0, 0.0};
  init.circulation = 0.5;
  init.vortex_centre = {1.5, 0.5, 0.0};
  init.vortex_core = 0.5;
  flow.set_initial([&init](const Eigen::Vector3d& x, double) { return init.at(x); }, {}, 0.0);
  SstSettings ss;
  ss.intensity = 0.01;
  ss.viscosity_ratio = 1.0;
  DdesModel ddes(flow, ss);
  while (flow.time() < t_end * (1.0 - 1e-12)) flow.step(t_end - flow.time());

  Outcome out;
  Regions& r = out.r;
  const auto& lay = flow.layout();
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (!lay.owned(q)) continue;
    const Eigen::Vector3d x = flow.geometry().point(q);
    if (x.z() > 1e-9) continue;  // one plane
    const double fd = ddes.shielding()[q], ratio = ddes.length_ratio()[q];
    const double d = ddes.wall_distance().distance()[q];
    const double from_front = std::atan2(std::abs(x.y()), -x.x()) * 180.0 / std::numbers::pi;
    if (d > 0.0 && d < 0.02 && from_front > 20.0 && from_front < 70.0) {
      r.bl_max_fd = std::max(r.bl_max_fd, fd);
      r.bl_mean_fd += fd;
      r.bl_les += ratio < 0.99 ? 1.0 : 0.0;
      ++r.bl_points;
    }
    if (x.x() > 1.0 && x.x() < 4.0 && std::abs(x.y()) < 1.0) {
      r.wake_mean_fd += fd;
      r.wake_les += ratio < 0.99 ? 1.0 : 0.0;
      ++r.wake_points;
    }
    if (x.x() > -1.0 && x.x() < 5.0 && std::abs(x.y()) < 2.5) {
      out.x.push_back(x.x());
      out.y.push_back(x.y());
      out.fd.push_back(fd);
      out.ratio.push_back(ratio);
    }
  }
  r.bl_mean_fd /= std::max(1, r.bl_points);
  r.bl_les /= std::max(1, r.bl_points);
  r.wake_mean_fd /= std::max(1, r.wake_points);
  r.wake_les /= std::max(1, r.wake_points);
  std::printf(
      "%d x %d, t = %g: boundary layer (%d points) f_d max %.3e mean %.3e, LES share %.3f; "
      "wake (%d points) f_d mean %.3f, LES share %.3f\n",
      ni, nj, t_end, r.bl_points, r.bl_max_fd, r.bl_mean_fd, r.bl_les, r.wake_points,
      r.wake_mean_fd, r.wake_les);
  return out;
}

TEST(DdesCylinder, AttachedLayerShieldedWakeInTheLesBranch) {
  const bool full = testing::full_validation();
  const int ni = full ? 129 : 97, nj = full ? 97 : 65;
  const double t_end = full ? 60.0 : 30.0;
  const Outcome res = run(ni, nj, t_end);
  const Regions& r = res.r;
  ASSERT_GT(r.bl_points, 20);
  ASSERT_GT(r.wake_points, 20);
  EXPECT_LT(r.bl_max_fd, 0.1);
  EXPECT_GT(r.wake_mean_fd, 0.9);
  EXPECT_GE(r.wake_les, 0.5);
  char buf[700];
  std::snprintf(buf, sizeof buf,
                "### DDES on SST: cylinder at Re 3900, shielding and switching\n\n"
                "%s: %d x %d O-grid to 20 D, one cell thick, dt = 0.02, t = %g (the set-up of "
                "cases/cylinder_re3900_ddes.toml). Required: f_d < 0.1 everywhere in the attached "
                "boundary layer (20 to 70 degrees from the front stagnation point, within "
                "0.02 D of the wall), mean f_d > 0.9 and the LES branch at half the points or "
                "more in the wake (1 < x/D < 4, |y|/D < 1).\n\n"
                "| region | points | f_d max | f_d mean | LES share |\n|---|---|---|---|---|\n"
                "| boundary layer | %d | %.2e | %.2e | %.3f |\n| wake | %d | | %.3f | %.3f |\n\n"
                "![f_d map](ddes_cylinder_fd.png)\n",
                full ? "Full form" : "Short form", ni, nj, t_end, r.bl_points, r.bl_max_fd,
                r.bl_mean_fd, r.bl_les, r.wake_points, r.wake_mean_fd, r.wake_les);
  const auto dir = testing::write_validation_section("turbulence_ddes_cylinder", buf);
  if (dir.empty()) return;
  io::Panel fd, ratio;
  fd.title = "DDES shielding function f_d (0: RANS, shielded; 1: LES branch open)";
  ratio.title = "l_DDES / l_RANS (1: RANS; below 1: LES)";
  fd.xlabel = ratio.xlabel = "x / D";
  fd.ylabel = ratio.ylabel = "y / D";
  fd.equal_axes = ratio.equal_axes = true;
  io::Series a{"f_d", res.x, res.y, "."};
  a.colour = res.fd;
  io::Series b{"l_DDES / l_RANS", res.x, res.y, "."};
  b.colour = res.ratio;
  fd.series = {a};
  ratio.series = {b};
  io::plot_png(dir / "ddes_cylinder_fd.png", {fd, ratio}, "Cylinder, Re 3900, DDES");
}

}  // namespace
}  // namespace carena::turbulence
