// Assembly of overlapping grids: zero orphans when the overlap is sufficient, clear orphan
// reports when it is not, three-level nesting by priorities, second-order interpolation, and
// repeated assemblies (warm start, rigid groups) equal to fresh ones.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "grids.hpp"
#include "overset/assembler.hpp"

namespace carena::overset {
namespace {

using testing::box_block;
using testing::expect_consistent;
using testing::expect_same;
using testing::ogrid_block;
using testing::TwoLevel;

TEST(Assembly, CylinderInBackgroundHasNoOrphans) {
  const TwoLevel g;
  const auto views = g.views();
  Assembler assembler;
  const Connectivity con = assembler.assemble(views);
  EXPECT_EQ(con.stats.orphans, 0u) << con.summary();
  EXPECT_EQ(con.stats.unclean, 0u) << con.summary();
  expect_consistent(views, con, 2);
  // Background points inside the body are holes; the O-grid's two outer layers are fringe.
  std::size_t wrong = 0;
  for (std::size_t p = 0; p < views[0].size(); ++p) {
    if (views[0].point(p).head<2>().norm() < 0.49) wrong += con.iblank[0][p] != 0;
  }
  for (int i = 0; i < views[1].dims[0]; ++i) {
    for (int j : {views[1].dims[1] - 1, views[1].dims[1] - 2}) {
      wrong += con.iblank[1][views[1].index(i, j, 0)] != -1;
    }
    wrong += con.iblank[1][views[1].index(i, 0, 0)] != 1;  // the wall stays active
  }
  EXPECT_EQ(wrong, 0u);
  // Overlap shrinks: the background is cut away beyond the body (implicit holes) and is not
  // active where the finer, higher-priority O-grid is, inside r = 1 (its outer boundary is at
  // 1.5; the background's fringe and donors need the rest, with cells of 0.2).
  EXPECT_GT(con.blocks[0].holes, con.blocks[0].cut);
  std::size_t bg_active_inside = 0;
  for (std::size_t p = 0; p < views[0].size(); ++p) {
    bg_active_inside += con.iblank[0][p] == 1 && views[0].point(p).head<2>().norm() < 1.0;
  }
  EXPECT_EQ(bg_active_inside, 0u);
}

TEST(Assembly, FringeDepthIsConfigurable) {
  const TwoLevel g(2);
  const auto views = g.views();
  for (int depth : {1, 2, 3}) {
    AssemblyOptions options;
    options.fringe_depth = depth;
    const Connectivity con = Assembler(options).assemble(views);
    EXPECT_EQ(con.stats.orphans, 0u) << depth;
    expect_consistent(views, con, depth);
    // The O-grid's outer `depth` layers are fringe, the next one active.
    const int nj = views[1].dims[1];
    std::size_t wrong = 0;
    for (int i = 0; i < views[1].dims[0]; ++i) {
      for (int j = nj - depth; j < nj; ++j) wrong += con.iblank[1][views[1].index(i, j, 1)] != -1;
      wrong += con.iblank[1][views[1].index(i, nj - depth - 1, 1)] != 1;
    }
    EXPECT_EQ(wrong, 0u) << depth;
  }
}

TEST(Assembly, UnderOverlappedCaseReportsItsOrphans) {
  // The O-grid reaches only 0.06 beyond the wall, less than a background cell (0.2): the
  // background cells around its outer fringe all touch holes.
  const TwoLevel g(1, 0.56, 4);
  const auto views = g.views();
  Assembler assembler;
  const Connectivity con = assembler.assemble(views);
  ASSERT_GT(con.blocks[1].orphans, 0u);  // the O-grid's outer fringe
  ASSERT_GT(con.blocks[0].orphans, 0u);  // the background's points around the hole
  const std::string report = con.orphan_report();
  EXPECT_NE(report.find("block 'cyl'"), std::string::npos) << report;
  EXPECT_NE(report.find("outer fringe"), std::string::npos) << report;
  EXPECT_NE(report.find("block 'bg'"), std::string::npos) << report;
  EXPECT_NE(report.find("hole fringe"), std::string::npos) << report;
  EXPECT_NE(report.find("hint: increase the overlap near"), std::string::npos) << report;
  for (const auto& o : con.orphans) {
    const auto b = static_cast<std::size_t>(o.block);
    if (b == 1) {
      EXPECT_EQ(o.kind, FringeKind::Outer);
      EXPECT_GE(o.ijk[1], views[1].dims[1] - 2);  // on the outer fringe layers
    } else {
      EXPECT_EQ(o.kind, FringeKind::Hole);
    }
    EXPECT_FALSE(o.neighbours.empty());  // an averaging stencil exists
    for (auto q : o.neighbours) EXPECT_EQ(con.iblank[b][q], 1);
  }
}

TEST(Assembly, ThreeLevelNestingHasNoOrphans) {
  const grid::Block bg = box_block("bg", -4.0, 4.0, 41, -4.0, 4.0, 41, 0.0, 0.2, 2);
  const grid::Block box = box_block("box", -1.6, 1.6, 41, -1.6, 1.6, 41, 0.0, 0.2, 2, true);
  const grid::Block cyl = ogrid_block("cyl", 0.0, 0.0, 0.5, 1.0, 81, 16, 0.0, 0.2, 2, 1.05);
  const std::vector<BlockView> views{view_of(bg, 0, 0), view_of(box, 0, 1), view_of(cyl, 1, 2)};
  Assembler assembler;
  const Connectivity con = assembler.assemble(views);
  EXPECT_EQ(con.stats.orphans, 0u) << con.summary();
  expect_consistent(views, con, 2);
  std::size_t cyl_from_box = 0, box_from_bg = 0, cyl_fringe = 0, box_outer = 0;
  for (const auto& r : con.receptors) {
    if (r.block == 2) {
      ++cyl_fringe;
      cyl_from_box += r.donor_block == 1;
    }
    if (r.block == 1 && r.kind == FringeKind::Outer) {
      ++box_outer;
      box_from_bg += r.donor_block == 0;
    }
  }
  EXPECT_EQ(cyl_from_box, cyl_fringe);  // the nearest level donates, never the background
  EXPECT_EQ(box_from_bg, box_outer);
  // No active background point inside the box's interior (beyond the fringe overlap).
  std::size_t bg_active_inside = 0;
  for (std::size_t p = 0; p < views[0].size(); ++p) {
    const auto x = views[0].point(p);
    bg_active_inside += con.iblank[0][p] == 1 && std::abs(x.x()) < 1.0 && std::abs(x.y()) < 1.0;
  }
  EXPECT_EQ(bg_active_inside, 0u);
}

TEST(Assembly, FourLevelNestingTakesEachDonorFromTheLevelAbove) {
  // The propeller-in-rudder-box-in-hull-in-background nesting, in 2D: a cylinder O-grid
  // (priority 3) in a box (2) in a larger box (1) in the background (0). The larger box's cells
  // (0.075) are a little finer than the inner box's (0.08), so that the priorities, not the
  // cell sizes, must decide between them. Every level's outer receptors take their donors from
  // the next level out, none is orphaned, and no level stays active in the interior of the
  // next level in.
  const grid::Block bg = box_block("bg", -6.0, 6.0, 41, -6.0, 6.0, 41, 0.0, 0.2, 2);
  const grid::Block outer = box_block("outer", -3.0, 3.0, 81, -3.0, 3.0, 81, 0.0, 0.2, 2, true);
  const grid::Block inner = box_block("inner", -1.6, 1.6, 41, -1.6, 1.6, 41, 0.0, 0.2, 2, true);
  const grid::Block cyl = ogrid_block("cyl", 0.0, 0.0, 0.5, 1.0, 81, 16, 0.0, 0.2, 2, 1.05);
  const std::vector<BlockView> views{view_of(bg, 0, 0), view_of(outer, 0, 1), view_of(inner, 0, 2),
                                     view_of(cyl, 1, 3)};
  const Connectivity con = Assembler().assemble(views);
  EXPECT_EQ(con.stats.orphans, 0u) << con.summary();
  expect_consistent(views, con, 2);
  std::array<std::size_t, 4> outer_fringe{}, from_next_out{};
  for (const auto& r : con.receptors) {
    if (r.block == 0 || r.kind != FringeKind::Outer) continue;
    const auto level = static_cast<std::size_t>(r.block);
    ++outer_fringe[level];
    from_next_out[level] += r.donor_block == r.block - 1;
  }
  for (std::size_t level = 1; level < 4; ++level) {
    EXPECT_GT(outer_fringe[level], 0u) << "level " << level;
    EXPECT_EQ(from_next_out[level], outer_fringe[level]) << "level " << level;
  }
  // No level active inside the next level in, beyond the overlap its fringe and donors need
  // (half widths 3, 1.6 and the O-grid's r = 1, less about two cells of the outer level).
  const std::array<double, 3> half{3.0 - 0.6, 1.6 - 0.15, 1.0 - 0.16};
  for (std::size_t level = 0; level < 3; ++level) {
    std::size_t active_inside = 0;
    for (std::size_t p = 0; p < views[level].size(); ++p) {
      const auto x = views[level].point(p);
      const bool inside = level < 2 ? std::max(std::abs(x.x()), std::abs(x.y())) < half[level]
                                    : x.head<2>().norm() < half[level];
      active_inside += con.iblank[level][p] == 1 && inside;
    }
    EXPECT_EQ(active_inside, 0u) << "level " << level;
  }
}

TEST(Assembly, EqualPrioritiesLetTheFinerGridWin) {
  // Two overlapping boxes of equal priority: the finer one keeps the overlap.
  grid::Block coarse = box_block("coarse", 0.0, 2.0, 21, 0.0, 1.0, 11, 0.0, 0.1, 2);
  grid::Block fine = box_block("fine", 1.0, 3.0, 61, 0.0, 1.0, 31, 0.0, 0.1, 2);
  coarse.set_face(grid::Face::IMax, grid::BoundaryKind::Overset);
  fine.set_face(grid::Face::IMin, grid::BoundaryKind::Overset);
  const std::vector<BlockView> views{view_of(coarse, 0, 0), view_of(fine, 1, 0)};
  const Connectivity con = Assembler().assemble(views);
  EXPECT_EQ(con.stats.orphans, 0u) << con.summary();
  expect_consistent(views, con, 2);
  std::size_t coarse_active_in_overlap = 0;
  for (std::size_t p = 0; p < views[0].size(); ++p) {
    coarse_active_in_overlap += con.iblank[0][p] == 1 && views[0].point(p).x() > 1.4;
  }
  EXPECT_EQ(coarse_active_in_overlap, 0u);
}

TEST(Assembly, WallBoundedGridKeepsItsWallLayersAgainstAFinerEqualGrid) {
  // A coarse O-grid (radial spacing 0.1, cells of about 0.1 x 0.1 at the wall) inside a box
  // of cells 0.025 x 0.025, both priority 1: the box is 16 times finer, so it takes every
  // O-grid point it covers except the first wall_layers index layers next to the wall. Those
  // stay active; the next two (the fringe depth) are receptors and the rest holes. Without
  // the wall layers the finer box would leave the O-grid only the points the donor-quality
  // passes force active (j = 0 and 1 here: the box's own receptors next to the wall need them),
  // so 3 and 4 layers are checked (2 would pass with the layers ignored).
  const grid::Block cyl = ogrid_block("cyl", 0.0, 0.0, 0.5, 1.5, 33, 11, 0.0, 0.2, 2);
  const grid::Block fine = box_block("fine", -1.6, 1.6, 129, -1.6, 1.6, 129, 0.0, 0.2, 2);
  const std::vector<BlockView> views{view_of(fine, 0, 1), view_of(cyl, 1, 1)};
  for (int layers : {3, 4}) {
    AssemblyOptions options;
    options.wall_layers = layers;
    const Connectivity con = Assembler(options).assemble(views);
    EXPECT_EQ(con.stats.orphans, 0u) << con.summary();
    expect_consistent(views, con, 2);
    std::size_t wrong = 0;
    for (int j = 0; j < views[1].dims[1]; ++j) {
      const int expected = j < layers ? 1 : (j < layers + 2 ? -1 : 0);
      for (int i = 0; i < views[1].dims[0]; ++i) {
        for (int k = 0; k < views[1].dims[2]; ++k) {
          wrong += con.iblank[1][views[1].index(i, j, k)] != expected;
        }
      }
    }
    EXPECT_EQ(wrong, 0u) << "wall_layers " << layers;
    // The finer box is never taken over: every box point beyond r = 0.6 (four of its cells
    // from the wall, clear of the forced layers within two cells of its hole) stays active.
    std::size_t box_not_active = 0;
    for (std::size_t p = 0; p < views[0].size(); ++p) {
      box_not_active += con.iblank[0][p] != 1 && views[0].point(p).head<2>().norm() > 0.6;
    }
    EXPECT_EQ(box_not_active, 0u);
  }
}

TEST(Assembly, InterpolationConvergesAtSecondOrder) {
  auto f = [](const Eigen::Vector3d& x) { return std::sin(2.0 * x.x()) * std::cos(1.5 * x.y()); };
  std::vector<double> err;
  for (int n : {1, 2, 4}) {
    const TwoLevel g(n);
    const auto views = g.views();
    const Connectivity con = Assembler().assemble(views);
    ASSERT_EQ(con.stats.orphans, 0u);
    std::vector<std::vector<double>> field(2);
    for (std::size_t b = 0; b < 2; ++b)
      for (std::size_t p = 0; p < views[b].size(); ++p) field[b].push_back(f(views[b].point(p)));
    double e = 0.0;
    for (const auto& r : con.receptors)
      e = std::max(e, std::abs(con.interpolate(r, field) - f(r.x)));
    err.push_back(e);
  }
  const double p1 = std::log2(err[0] / err[1]), p2 = std::log2(err[1] / err[2]);
  // Trilinear interpolation is second order; 1.8 leaves room for the changing mix of donors.
  EXPECT_GT(p1, 1.8) << err[0] << " " << err[1];
  EXPECT_GT(p2, 1.8) << err[1] << " " << err[2];
}

TEST(Assembly, WarmStartAfterMotionEqualsFreshAssembly) {
  TwoLevel g;
  Assembler warm;
  warm.assemble(g.views());
  for (std::size_t p = 0; p < g.cyl.size(); ++p) {
    g.cyl.x()[p] += 0.013;
    g.cyl.y()[p] -= 0.007;
  }
  const Connectivity moved = warm.assemble(g.views());
  EXPECT_GT(moved.stats.warm_hits, moved.stats.candidates / 2);
  const Connectivity fresh = Assembler().assemble(g.views());
  EXPECT_EQ(fresh.stats.warm_hits, 0u);
  expect_same(g.views(), moved, fresh);
}

TEST(Assembly, RigidGroupKeepsItsInternalConnectivity) {
  // A cylinder and a wake box that move together (group 1) in a background.
  grid::Block bg = box_block("bg", -3.0, 5.0, 81, -3.0, 3.0, 61, 0.0, 0.2, 2);
  grid::Block cyl = ogrid_block("cyl", 0.0, 0.0, 0.5, 1.5, 97, 21, 0.0, 0.2, 2, 1.05);
  grid::Block wake = box_block("wake", 0.9, 3.5, 53, -0.8, 0.8, 33, 0.0, 0.2, 2, true);
  auto views = [&] {
    return std::vector<BlockView>{view_of(bg, 0, 0), view_of(cyl, 1, 2), view_of(wake, 1, 1)};
  };
  Assembler assembler;
  const Connectivity first = assembler.assemble(views());
  EXPECT_EQ(first.stats.orphans, 0u) << first.summary();
  EXPECT_EQ(first.stats.group_cache_hits, 0u);
  expect_consistent(views(), first, 2);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.17, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (grid::Block* b : {&cyl, &wake}) {
    for (std::size_t p = 0; p < b->size(); ++p) {
      const Eigen::Vector3d x = rot * Eigen::Vector3d(b->x()[p], b->y()[p], b->z()[p]) +
                                Eigen::Vector3d(0.21, -0.13, 0.0);
      b->x()[p] = x.x();
      b->y()[p] = x.y();
      b->z()[p] = x.z();
    }
  }
  const Connectivity moved = assembler.assemble(views());
  EXPECT_EQ(moved.stats.group_cache_hits, 2u);  // cyl -> wake and wake -> cyl reused
  EXPECT_EQ(moved.stats.orphans, 0u) << moved.summary();
  expect_same(views(), moved, Assembler().assemble(views()));
}

TEST(Assembly, ConnectivityExportsCsvAndIblank) {
  const TwoLevel g;
  const Connectivity con = Assembler().assemble(g.views());
  const auto dir = std::filesystem::path(CARENA_BINARY_DIR) / "tests" / "overset" / "export";
  con.write_csv(dir);
  std::ifstream in(dir / "receptors.csv");
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("block [-],kind [-],i [-]", 0), 0u);
  std::size_t rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, con.receptors.size());
  grid::Grid grid{{g.bg, g.cyl}};
  con.apply_iblank(grid);
  EXPECT_EQ(grid.blocks[1].iblank(), con.iblank[1]);
}

TEST(Assembly, RejectsFlatBlocks) {
  grid::Block flat("flat", 5, 5, 1);
  EXPECT_THROW(Assembler().assemble({view_of(flat, 0, 0)}), Error);
}

}  // namespace
}  // namespace carena::overset
