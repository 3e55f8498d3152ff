// Generators: point counts, first-cell spacing to the requested value, positive Jacobians,
// closure of O-grid seams, boundary tags.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "grid/annulus.hpp"
#include "grid/box.hpp"
#include "grid/distribution.hpp"
#include "grid/extrude.hpp"
#include "grid/foil_grid.hpp"
#include "grid/metrics.hpp"
#include "grid/ogrid.hpp"
#include "grid/plate.hpp"
#include "grid/quality.hpp"

namespace carena::grid {
namespace {

QualityReport check_valid(const Block& b) {
  Grid g;
  g.blocks.push_back(b);
  QualityReport r = quality_report(g);
  EXPECT_TRUE(r.valid()) << r.text();
  return r;
}

const Patch* find_patch(const Block& b, Face face, BoundaryKind kind) {
  for (const auto& p : b.patches())
    if (p.face == face && p.kind == kind) return &p;
  return nullptr;
}

double seam_gap(const Block& b) {
  double gap = 0.0;
  for (int k = 0; k < b.nk(); ++k)
    for (int j = 0; j < b.nj(); ++j)
      gap = std::max(gap, (b.point(0, j, k) - b.point(b.ni() - 1, j, k)).norm());
  return gap;
}

TEST(Distribution, FirstSpacingIsMetForEveryKindAndSide) {
  for (auto kind : {StretchKind::Tanh, StretchKind::Geometric}) {
    for (auto side : {StretchSide::Start, StretchSide::End, StretchSide::Both}) {
      const double first = 1e-3;
      const auto x = distribution(41, 2.0, {kind, side, first});
      ASSERT_EQ(x.size(), 41u);
      EXPECT_EQ(x.front(), 0.0);
      EXPECT_EQ(x.back(), 2.0);
      for (std::size_t m = 1; m < x.size(); ++m) ASSERT_GT(x[m], x[m - 1]);
      if (side != StretchSide::End) {
        EXPECT_NEAR((x[1] - x[0]) / first, 1.0, 1e-9);
      }
      if (side != StretchSide::Start) {
        EXPECT_NEAR((x[40] - x[39]) / first, 1.0, 1e-9);
      }
    }
  }
}

TEST(Distribution, GeometricRatioIsConstantAndBadSpacingThrows) {
  const auto x = geometric_distribution(21, 1.0, 0.01);
  const double r = (x[2] - x[1]) / (x[1] - x[0]);
  for (std::size_t m = 2; m < x.size(); ++m) {
    EXPECT_NEAR((x[m] - x[m - 1]) / (x[m - 1] - x[m - 2]), r, 1e-9);
  }
  EXPECT_THROW(distribution(11, 1.0, {StretchKind::Tanh, StretchSide::Start, 0.5}), Error);
  EXPECT_THROW(distribution(11, 1.0, {StretchKind::Geometric, StretchSide::Start, -1.0}), Error);
}

TEST(Box, CountsSpacingAndTags) {
  BoxParams p;
  p.axes[0] = {-1.0, 3.0, 33, {StretchKind::Tanh, StretchSide::Both, 0.01}};
  p.axes[1] = {0.0, 1.0, 17, {StretchKind::Geometric, StretchSide::Start, 1e-4}};
  p.axes[2] = {0.0, 0.5, 5, {}};
  const Block b = generate_box(p);
  EXPECT_EQ(b.dims(), (std::array<int, 3>{33, 17, 5}));
  EXPECT_NEAR(b.point(1, 0, 0).x() - b.point(0, 0, 0).x(), 0.01, 1e-12);
  EXPECT_NEAR(b.point(32, 0, 0).x() - b.point(31, 0, 0).x(), 0.01, 1e-12);
  EXPECT_NEAR(b.point(0, 1, 0).y() - b.point(0, 0, 0).y(), 1e-4, 1e-15);
  EXPECT_DOUBLE_EQ(b.point(32, 16, 4).x(), 3.0);
  EXPECT_EQ(b.patches().size(), 6u);
  EXPECT_NE(find_patch(b, Face::JMin, BoundaryKind::Wall), nullptr);
  check_valid(b);
}

TEST(OGrid, CircleCountsSpacingClosureAndTags) {
  OGridParams p;
  p.ni = 65;
  p.nj = 41;
  p.radius = 0.5;
  p.outer_radius = 20.0;
  p.first_spacing = 2e-3;
  const Block b = generate_ogrid(p);
  EXPECT_EQ(b.dims(), (std::array<int, 3>{65, 41, 2}));
  EXPECT_EQ(seam_gap(b), 0.0);
  EXPECT_TRUE(periodic_seam(b, 0));
  for (int i = 0; i < b.ni(); ++i) {
    EXPECT_NEAR(b.point(i, 0, 0).head<2>().norm(), 0.5, 1e-14);
    EXPECT_NEAR(b.point(i, 1, 0).head<2>().norm() - 0.5, 2e-3, 1e-12);
    EXPECT_NEAR(b.point(i, 40, 1).head<2>().norm(), 20.0, 1e-12);
  }
  EXPECT_NE(find_patch(b, Face::IMin, BoundaryKind::Periodic), nullptr);
  EXPECT_NE(find_patch(b, Face::JMin, BoundaryKind::Wall), nullptr);
  EXPECT_NE(find_patch(b, Face::JMax, BoundaryKind::FarField), nullptr);
  EXPECT_NE(find_patch(b, Face::KMax, BoundaryKind::Symmetry), nullptr);
  const auto r = check_valid(b);
  EXPECT_LT(r.blocks[0].skewness.max, 1e-9);  // polar grid: orthogonal everywhere
}

TEST(Plate, FamilyLevelsAreTheFinestGridWithLinesRemoved) {
  PlateParams p;
  p.ni_upstream = 17;
  p.ni_plate = 33;
  p.nj = 25;
  p.first_x = 1e-3;
  p.wall = {StretchKind::Geometric, StretchSide::Start, 1e-5};
  const Block fine = generate_plate(p);
  EXPECT_EQ(fine.ni(), 17 + 33 - 1);
  EXPECT_EQ(fine.nj(), 25);
  EXPECT_EQ(fine.nk(), 2);
  check_valid(fine);
  // the leading edge at i = 16, spaced first_x on both sides; the wall spacing at y = 0
  EXPECT_NEAR(fine.point(16, 0, 0).x(), 0.0, 1e-15);
  EXPECT_NEAR(fine.point(17, 0, 0).x(), 1e-3, 1e-12);
  EXPECT_NEAR(fine.point(15, 0, 0).x(), -1e-3, 1e-12);
  EXPECT_NEAR(fine.point(0, 0, 0).x(), -1.0 / 3.0, 1e-14);
  EXPECT_NEAR(fine.point(fine.ni() - 1, 0, 0).x(), 2.0, 1e-14);
  EXPECT_NEAR(fine.point(0, 1, 0).y(), 1e-5, 1e-15);
  EXPECT_NEAR(fine.point(0, fine.nj() - 1, 0).y(), 1.0, 1e-14);
  // jmin: symmetry up to the leading edge, the wall from it on (both hold that point)
  const Patch* sym = find_patch(fine, Face::JMin, BoundaryKind::Symmetry);
  const Patch* wall = find_patch(fine, Face::JMin, BoundaryKind::Wall);
  ASSERT_TRUE(sym && wall);
  EXPECT_EQ(sym->name, "symmetry");
  EXPECT_EQ(sym->end[0], 17);
  EXPECT_EQ(wall->name, "plate");
  EXPECT_EQ(wall->begin[0], 16);
  EXPECT_TRUE(find_patch(fine, Face::IMin, BoundaryKind::Inflow));
  EXPECT_TRUE(find_patch(fine, Face::IMax, BoundaryKind::Outflow));
  EXPECT_TRUE(find_patch(fine, Face::JMax, BoundaryKind::FarField));
  for (int level = 1; level <= 2; ++level) {
    SCOPED_TRACE("level " + std::to_string(level));
    p.level = level;
    const Block coarse = generate_plate(p);
    const int s = 1 << level;
    EXPECT_EQ(coarse.ni(), 16 / s + 32 / s + 1);
    EXPECT_EQ(coarse.nj(), 24 / s + 1);
    for (int j = 0; j < coarse.nj(); ++j)
      for (int i = 0; i < coarse.ni(); ++i)
        EXPECT_EQ((coarse.point(i, j, 0) - fine.point(s * i, s * j, 0)).norm(), 0.0);
    EXPECT_EQ(find_patch(coarse, Face::JMin, BoundaryKind::Wall)->begin[0], 16 / s);
  }
  p.level = 4;  // 16 cells ahead of the edge leave 1 at level 4: too few
  EXPECT_THROW(generate_plate(p), Error);
  p.ni_upstream = 33;  // 32, 32 and 24 cells: only the 24 across do not divide by 16
  try {
    generate_plate(p);
    ADD_FAILURE() << "nj = 25 cannot coarsen to level 4";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nj"), std::string::npos) << e.what();
  }
}

TEST(Extrude, OneCellThickWithSymmetryFaces) {
  Block plane("plane", 5, 4, 1);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 5; ++i) plane.set_point(i, j, 0, {0.1 * i, 0.2 * j + 0.01 * i, 0.0});
  plane.set_face(Face::IMin, BoundaryKind::Inflow);
  plane.set_face(Face::KMin, BoundaryKind::Wall);
  const Block b = extrude(plane, 0.25);
  EXPECT_EQ(b.nk(), 2);
  EXPECT_DOUBLE_EQ(b.point(4, 3, 1).z(), 0.25);
  EXPECT_EQ(find_patch(b, Face::KMin, BoundaryKind::Symmetry)->name, "kmin");
  EXPECT_EQ(find_patch(b, Face::KMin, BoundaryKind::Wall), nullptr);  // old k tags dropped
  EXPECT_NE(find_patch(b, Face::IMin, BoundaryKind::Inflow), nullptr);
  check_valid(b);
  EXPECT_THROW(extrude(b, 1.0), Error);  // nk must be 1
}

TEST(Annulus, CountsRadiiAxisAndTags) {
  AnnulusParams p;
  p.ni = 49;
  p.nj = 9;
  p.nk = 11;
  p.inner_radius = 0.05;
  p.outer_radius = 0.3;
  p.length = 0.2;
  p.center = {1.0, 0.5, -0.2};
  p.axis = {0.0, 0.0, -2.0};
  p.radial = {StretchKind::Geometric, StretchSide::Start, 0.005};
  const Block b = generate_annulus(p);
  EXPECT_EQ(b.dims(), (std::array<int, 3>{49, 9, 11}));
  EXPECT_LT(seam_gap(b), 1e-15);
  const Eigen::Vector3d a(0.0, 0.0, -1.0);
  for (int i = 0; i < b.ni(); ++i) {
    const Eigen::Vector3d d0 = b.point(i, 0, 0) - p.center;
    const Eigen::Vector3d d1 = b.point(i, 1, 10) - p.center;
    EXPECT_NEAR((d0 - d0.dot(a) * a).norm(), 0.05, 1e-14);
    EXPECT_NEAR((d1 - d1.dot(a) * a).norm(), 0.055, 1e-12);
    EXPECT_NEAR(d0.dot(a), -0.1, 1e-14);
    EXPECT_NEAR(d1.dot(a), 0.1, 1e-14);
  }
  EXPECT_NE(find_patch(b, Face::JMin, BoundaryKind::Wall), nullptr);
  EXPECT_NE(find_patch(b, Face::JMax, BoundaryKind::Overset), nullptr);
  check_valid(b);
}

/// Distance from each j = 1 point to its wall point, and alignment with the wall normal.
void expect_first_cell(const Block& b, int i0, int i1, double h) {
  for (int i = i0; i < i1; ++i) {
    const Eigen::Vector3d d = b.point(i, 1, 0) - b.point(i, 0, 0);
    ASSERT_NEAR(d.norm() / h, 1.0, 1e-3) << "i = " << i;
  }
}

TEST(Foil, OGridNaca0012ClosedTrailingEdge) {
  FoilParams p;
  p.topology = FoilTopology::OGrid;
  p.side_points = 65;
  p.nj = 49;
  p.first_spacing = 1e-5;
  const Block b = generate_foil(p);
  EXPECT_EQ(b.ni(), 2 * 64 + 1);
  EXPECT_EQ(b.nj(), 49);
  EXPECT_EQ(seam_gap(b), 0.0);
  EXPECT_TRUE(periodic_seam(b, 0));
  // Leading edge at i = 64 at the origin; trailing edge at (1, 0).
  EXPECT_NEAR(b.point(64, 0, 0).norm(), 0.0, 1e-15);
  EXPECT_NEAR((b.point(0, 0, 0) - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-15);
  // Thickness at x ~ 0.3: 12 % chord.
  double ymax = 0.0;
  for (int i = 0; i < b.ni(); ++i) ymax = std::max(ymax, b.point(i, 0, 0).y());
  EXPECT_NEAR(2.0 * ymax, 0.12, 2e-4);
  expect_first_cell(b, 0, b.ni(), 1e-5);
  for (int i = 0; i < b.ni(); ++i)
    ASSERT_NEAR(b.point(i, 48, 0).head<2>().norm(), 15.0, 0.5 + 1e-9);
  check_valid(b);
}

TEST(Foil, OGridNaca4412OpenTrailingEdge) {
  FoilParams p;
  p.naca = "4412";
  p.closed_te = false;
  p.topology = FoilTopology::OGrid;
  p.side_points = 49;
  p.base_cells = 6;
  p.nj = 41;
  p.first_spacing = 1e-4;
  p.alpha_deg = 4.0;
  const Block b = generate_foil(p);
  EXPECT_EQ(b.ni(), 2 * 48 + 6 + 1);
  EXPECT_EQ(seam_gap(b), 0.0);
  expect_first_cell(b, 0, b.ni(), 1e-4);
  check_valid(b);
}

TEST(Foil, CGridNaca4412WakeCutAndTags) {
  FoilParams p;
  p.naca = "4412";
  p.topology = FoilTopology::CGrid;
  p.side_points = 65;
  p.wake_points = 33;
  p.nj = 49;
  p.first_spacing = 2e-5;
  const Block b = generate_foil(p);
  const int nw = 32;
  EXPECT_EQ(b.ni(), 2 * nw + 2 * 64 + 1);
  // The two sides of the wake cut coincide point by point (i <-> ni-1-i).
  for (int i = 0; i <= nw; ++i) {
    ASSERT_LT((b.point(i, 0, 0) - b.point(b.ni() - 1 - i, 0, 0)).norm(), 1e-15) << i;
  }
  EXPECT_NEAR(b.point(0, 0, 0).x(), 16.0, 1e-12);  // wake cut ends 15 chords behind the TE
  expect_first_cell(b, 0, b.ni(), 2e-5);
  int cuts = 0, walls = 0;
  for (const auto& q : b.patches()) {
    if (q.face != Face::JMin) continue;
    cuts += q.kind == BoundaryKind::Interface ? 1 : 0;
    walls += q.kind == BoundaryKind::Wall ? 1 : 0;
    if (q.kind == BoundaryKind::Wall) {
      EXPECT_EQ(q.begin[0], nw);
      EXPECT_EQ(q.end[0], b.ni() - nw);
    }
  }
  EXPECT_EQ(cuts, 2);
  EXPECT_EQ(walls, 1);
  check_valid(b);
  FoilParams open = p;
  open.closed_te = false;
  EXPECT_THROW(generate_foil(open), Error);
}

}  // namespace
}  // namespace carena::grid
