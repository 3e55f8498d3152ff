// Wall distance (turbulence::WallDistance) against exact distances: a flat plate starting at
// x = 0 behind a symmetry plane (exact: the wall facets are the plane itself), the same grid in
// three blocks, the gap between two cylinders (exact to the facets, and second order to the
// circles), and a rigidly moved grid.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "flow/box_grid.hpp"
#include "flow/ring_grid.hpp"
#include "grid/split.hpp"
#include "turbulence/wall_distance.hpp"

namespace carena::turbulence {
namespace {

constexpr int kNx = 41, kNy = 21, kLeadingEdge = 10;  // x = -1 + 4 i / 40: x(10) = 0

/// x in [-1, 3], y in [0, 2], one cell thick; j = 0 is a symmetry plane for x < 0 and the plate
/// (a wall) from x = 0 on.
grid::Block plate_block() {
  flow::BoxSpec spec;
  spec.points = {kNx, kNy, 2};
  spec.lower = {-1.0, 0.0, 0.0};
  spec.upper = {3.0, 2.0, 0.1};
  grid::Block b = flow::make_box(spec);
  b.patches().clear();
  b.set_face(grid::Face::IMin, grid::BoundaryKind::Inflow, "in");
  b.set_face(grid::Face::IMax, grid::BoundaryKind::Outflow, "out");
  b.set_face(grid::Face::JMax, grid::BoundaryKind::Symmetry, "top");
  b.set_face(grid::Face::JMin, grid::BoundaryKind::Symmetry, "sym");
  b.patches().back().end[0] = kLeadingEdge + 1;
  b.set_face(grid::Face::JMin, grid::BoundaryKind::Wall, "plate");
  b.patches().back().begin[0] = kLeadingEdge;
  b.set_face(grid::Face::KMin, grid::BoundaryKind::Periodic, "thin");
  b.set_face(grid::Face::KMax, grid::BoundaryKind::Periodic, "thin");
  return b;
}

std::vector<flow::BoundaryCondition> plate_conditions() {
  std::vector<flow::BoundaryCondition> bcs(5);
  const std::array<std::pair<const char*, grid::BoundaryKind>, 5> kinds{
      {{"in", grid::BoundaryKind::Inflow},
       {"out", grid::BoundaryKind::Outflow},
       {"top", grid::BoundaryKind::Symmetry},
       {"sym", grid::BoundaryKind::Symmetry},
       {"plate", grid::BoundaryKind::Wall}}};
  for (std::size_t c = 0; c < bcs.size(); ++c) {
    bcs[c].patch = kinds[c].first;
    bcs[c].kind = kinds[c].second;
  }
  return bcs;
}

double plate_exact(const Eigen::Vector3d& x) {
  return x.x() >= 0.0 ? x.y() : std::hypot(x.x(), x.y());
}

/// The largest departure from plate_exact over the stored points of a grid.
double plate_error(const grid::Grid& grid) {
  const flow::Layout lay(grid);
  const flow::Geometry geo(grid, lay);
  const flow::BoundaryMap bcs(grid, geo, plate_conditions());
  const WallDistance wd(geo, bcs);
  EXPECT_EQ(wd.wall_triangles(), 2u * (kNx - 1 - kLeadingEdge));  // one quad per plate cell
  double e = 0.0;
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (lay.empty(q)) continue;
    e = std::max(e, std::abs(wd.distance()[q] - plate_exact(geo.point(q))));
  }
  return e;
}

// A plane wall is its own facets, so the distance is exact to round-off: above the plate the
// height, ahead of it the distance to the leading edge.
TEST(WallDistance, FlatPlateIsExact) {
  EXPECT_LT(plate_error(grid::single_block_grid(plate_block())), 1e-12);
}

// Split into blocks across the plate: the wall quads that straddle an interface come from the
// copies' wall flags, so the wall has no gap and the distances stay exact.
TEST(WallDistance, FlatPlateOnThreeBlocksIsExact) {
  EXPECT_LT(plate_error(grid::split_block(plate_block(), {3, 1, 1})), 1e-12);
}

// The gap between cylinders of radii 0.5 (j = 0) and 1 (the last j), both walls, N chords
// around. The facets are chords, and the grid points lie on the vertices' rays: there the
// inner (convex) wall's nearest point is a vertex, at r - r1, and the outer (concave) wall's
// nearest points are on the two adjacent chords, at (r2 - r) cos(pi / N). So the distance to
// the faceted walls is known exactly, and the distance to the true circles, min(r - r1, r2 - r),
// differs from it by (r2 - r)(1 - cos(pi / N)) where the outer wall is nearer: second order.
TEST(WallDistance, CurvedWallsCostTheFacetsSagittaOnly) {
  const double r1 = 0.5, r2 = 1.0;
  std::vector<double> err;
  const std::vector<int> chords{32, 64, 128};
  for (int n : chords) {
    const grid::Block b = flow::testing::ring_block(n + 1, 9, r1, r2, 0.1);
    const flow::Layout lay(b);
    const flow::Geometry geo(b, lay);
    std::vector<flow::BoundaryCondition> bcs(2);
    bcs[0].patch = "inner";
    bcs[1].patch = "outer";
    const flow::BoundaryMap map(b, geo, bcs);
    const WallDistance wd(geo, map);
    EXPECT_EQ(wd.wall_triangles(), 4u * static_cast<std::size_t>(n));
    const double c = std::cos(std::numbers::pi / n);
    double e = 0.0;
    for (std::size_t q = 0; q < lay.size(); ++q) {
      const double r = geo.point(q).head<2>().norm();
      EXPECT_NEAR(wd.distance()[q], std::min(r - r1, (r2 - r) * c), 1e-12);
      e = std::max(e, std::abs(wd.distance()[q] - std::min(r - r1, r2 - r)));
    }
    err.push_back(e);
  }
  for (std::size_t g = 1; g < err.size(); ++g) {
    const double order = std::log2(err[g - 1] / err[g]);
    std::printf("%d -> %d chords: error against the circles %.3e -> %.3e, order %.2f\n",
                chords[g - 1], chords[g], err[g - 1], err[g], order);
    EXPECT_GE(order, 1.95);
  }
}

// A wavy wall, periodic along it: the wall quad across the seam joins the last plane to the
// first one shifted by the period (without the shift it spanned the whole period, and points
// above mid-channel were given distances of 0.005 instead of about 1). Exact: the distance to
// the same polyline, periodic images included, by brute force.
TEST(WallDistance, PeriodicWavyWallIsExactToItsFacets) {
  const int ni = 33, nj = 17;
  const double pi = std::numbers::pi;
  grid::Block b("wavy", ni, nj, 2);
  const auto floor = [](double x) { return 0.5 * (1.0 + std::cos(x)); };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) {
        const double x = 2.0 * pi * i / (ni - 1), yw = floor(x);
        b.set_point(i, j, k, {x, yw + (2.0 - yw) * j / (nj - 1), 0.1 * k});
      }
  b.set_face(grid::Face::IMin, grid::BoundaryKind::Periodic, "seam");
  b.set_face(grid::Face::IMax, grid::BoundaryKind::Periodic, "seam");
  b.set_face(grid::Face::JMin, grid::BoundaryKind::Wall, "wall");
  b.set_face(grid::Face::JMax, grid::BoundaryKind::Symmetry, "top");
  b.set_face(grid::Face::KMin, grid::BoundaryKind::Periodic, "thin");
  b.set_face(grid::Face::KMax, grid::BoundaryKind::Periodic, "thin");
  const flow::Layout lay(b);
  const flow::Geometry geo(b, lay);
  std::vector<flow::BoundaryCondition> bcs(2);
  bcs[0].patch = "wall";
  bcs[1].patch = "top";
  bcs[1].kind = grid::BoundaryKind::Symmetry;
  const flow::BoundaryMap map(b, geo, bcs);
  const WallDistance wd(geo, map);
  EXPECT_EQ(wd.wall_triangles(), 2u * (ni - 1));
  double worst = 0.0;
  for (std::size_t q = 0; q < lay.size(); ++q) {
    const Eigen::Vector2d x = geo.point(q).head<2>();
    double d = std::numeric_limits<double>::infinity();
    for (int image = -1; image <= 1; ++image) {
      for (int i = 0; i + 1 < ni; ++i) {
        const double x0 = 2.0 * pi * (i / (ni - 1.0) + image);
        const double x1 = 2.0 * pi * ((i + 1) / (ni - 1.0) + image);
        const Eigen::Vector2d a(x0, floor(x0)), c(x1, floor(x1));
        const double s = std::clamp((x - a).dot(c - a) / (c - a).squaredNorm(), 0.0, 1.0);
        d = std::min(d, (x - (a + s * (c - a))).norm());
      }
    }
    worst = std::max(worst, std::abs(wd.distance()[q] - d));
  }
  EXPECT_LT(worst, 1e-12);
}

// After a rigid motion of the whole grid its walls move with it: the distances do not change.
// The axis is oblique, so that the thin direction's period turns too.
TEST(WallDistance, RigidMotionLeavesDistancesUnchanged) {
  const grid::Block b = plate_block();
  const flow::Layout lay(b);
  flow::Geometry geo(b, lay);
  const flow::BoundaryMap bcs(b, geo, plate_conditions());
  WallDistance wd(geo, bcs);
  const std::vector<double> before = wd.distance();
  const Eigen::Matrix3d rot =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  geo.place(rot, Eigen::Vector3d::Zero(), Eigen::Vector3d(5.0, -2.0, 1.0));
  wd.update();
  for (std::size_t q = 0; q < lay.size(); ++q) EXPECT_NEAR(wd.distance()[q], before[q], 1e-12);
}

}  // namespace
}  // namespace carena::turbulence
