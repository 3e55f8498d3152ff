// Multi-block grids (unit): a block split into sub-blocks joined by point-matched interfaces,
// some of them re-indexed (the block across turned in index space), must give the one-block
// answer to the linear solvers' tolerance, since across an interface the stencils reach into
// the halo exactly as inside a block (flow::Layout). Compared at every point of the one-block
// grid, through the coordinates.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "core/error.hpp"
#include "flow/box_grid.hpp"
#include "flow/flow_solver.hpp"
#include "grid/foil_grid.hpp"
#include "grid/split.hpp"
#include "mms_solution.hpp"
#include "multiblock_grids.hpp"
#include "parallel/halo.hpp"

namespace carena::flow {
namespace {

using test::Key;
using test::key;

/// Largest difference in velocity and pressure between two solutions of the same domain.
std::array<double, 2> difference(const FlowSolver& a, const FlowSolver& b) {
  std::map<Key, std::size_t> at;
  for (std::size_t q = 0; q < a.layout().size(); ++q) {
    if (a.layout().owned(q)) at[key(a.geometry().point(q))] = q;
  }
  std::array<double, 2> d{0.0, 0.0};
  std::size_t matched = 0;
  for (std::size_t q = 0; q < b.layout().size(); ++q) {
    if (!b.layout().real(q)) continue;
    const auto it = at.find(key(b.geometry().point(q)));
    if (it == at.end()) continue;
    ++matched;
    for (std::size_t c = 0; c < 3; ++c)
      d[0] = std::max(d[0], std::abs(a.velocity()[c][it->second] - b.velocity()[c][q]));
    d[1] = std::max(d[1], std::abs(a.pressure()[it->second] - b.pressure()[q]));
  }
  EXPECT_GE(matched, at.size());  // every point of a is somewhere in b
  return d;
}

/// Three steps of m on grid g (imposed velocity and pressure on every face, tight tolerances).
std::unique_ptr<FlowSolver> three_manufactured_steps(const grid::Grid& g,
                                                     const test::Manufactured& m) {
  auto s = std::make_unique<FlowSolver>(g, std::vector{test::imposed_condition(m)},
                                        test::tight_settings(m.nu, 0.02));
  test::start_from(*s, m);
  for (int k = 0; k < 3; ++k) s->step();
  return s;
}

// Unsteady manufactured flow on the skewed, stretched cube (Dirichlet velocity and pressure):
// the one-block grid, split in two along i, and with the second block turned in index space.
TEST(MultiBlock, TwoBlocksOfASkewedGridMatchOneBlock) {
  const test::Manufactured m;
  const auto run = [&m](const grid::Grid& g) { return three_manufactured_steps(g, m); };
  const grid::Block cube = test::skewed_cube(11);
  grid::Grid one;
  one.blocks.push_back(cube);
  const auto ref = run(one);
  const grid::Grid two = grid::split_block(cube, {2, 1, 1});
  const auto split = run(two);
  EXPECT_EQ(split->layout().unknowns(), ref->layout().unknowns());
  auto d = difference(*ref, *split);
  std::printf("split: du %.3e dp %.3e\n", d[0], d[1]);
  EXPECT_LT(d[0], 1e-10);
  EXPECT_LT(d[1], 1e-10);
  const grid::Grid turned = test::turn_block(two, 1);
  const auto t = run(turned);
  d = difference(*ref, *t);
  std::printf("turned: du %.3e dp %.3e\n", d[0], d[1]);
  EXPECT_LT(d[0], 1e-10);
  EXPECT_LT(d[1], 1e-10);
}

// The two blocks of the skewed cube, the second turned in index space, cut again
// (grid::split_grid): one of them whole against a cut one, both cut across each other's cut
// planes, so that pieces of the interface of two orientations join pieces of the other side.
// Every cut gives the one-block answer.
TEST(MultiBlock, JoinedBlocksCutAgainMatchOneBlock) {
  const test::Manufactured m;
  const auto run = [&m](const grid::Grid& g) { return three_manufactured_steps(g, m); };
  const grid::Block cube = test::skewed_cube(11);
  grid::Grid one;
  one.blocks.push_back(cube);
  const auto ref = run(one);
  const grid::Grid turned = test::turn_block(grid::split_block(cube, {2, 1, 1}), 1);
  for (const auto& parts : std::vector<std::vector<std::array<int, 3>>>{
           {{1, 1, 1}, {3, 1, 1}}, {{1, 2, 1}, {2, 1, 2}}, {{2, 3, 1}, {1, 2, 1}}}) {
    const grid::Grid cut = grid::split_grid(turned, parts);
    const auto s = run(cut);
    EXPECT_EQ(s->layout().unknowns(), ref->layout().unknowns());
    const auto d = difference(*ref, *s);
    std::printf("%zu blocks: du %.3e dp %.3e\n", cut.blocks.size(), d[0], d[1]);
    EXPECT_LT(d[0], 1e-10);
    EXPECT_LT(d[1], 1e-10);
  }
}

// The lid-driven cavity (walls, Neumann pressure, pinned level, a periodic thin direction) on
// 2 x 2 blocks meeting at the centre: the one-block answer after a few steps.
TEST(MultiBlock, CavityOnFourBlocksMatchesOneBlock) {
  const grid::Block box = test::cavity_box(17);
  const auto run = [&](const grid::Grid& g) {
    auto s = std::make_unique<FlowSolver>(g, test::cavity_conditions(),
                                          test::tight_settings(0.01, 0.05));
    s->set_initial({}, {}, 0.0);
    for (int k = 0; k < 4; ++k) s->step();
    return s;
  };
  grid::Grid one;
  one.blocks.push_back(box);
  const auto ref = run(one);
  const auto four = run(grid::split_block(box, {2, 2, 1}));
  EXPECT_EQ(four->layout().unknowns(), ref->layout().unknowns());
  const auto d = difference(*ref, *four);
  std::printf("four blocks: du %.3e dp %.3e\n", d[0], d[1]);
  EXPECT_LT(d[0], 1e-9);
  EXPECT_LT(d[1], 1e-9);
  // the flow has developed: the comparison is not of two fields at rest
  double top = 0.0;
  for (std::size_t q = 0; q < ref->layout().size(); ++q)
    top = std::max(top, std::abs(ref->velocity()[1][q]));
  EXPECT_GT(top, 0.05);
}

TEST(MultiBlock, SplitNamesBlocksAndRejectsAPeriodicCut) {
  BoxSpec spec;
  spec.points = {9, 9, 2};
  const grid::Block box = make_box(spec);
  const auto g = grid::split_block(box, {2, 1, 1});
  ASSERT_EQ(g.blocks.size(), 2u);
  EXPECT_EQ(g.blocks[0].ni() + g.blocks[1].ni(), 10);
  EXPECT_THROW(grid::split_block(box, {1, 1, 2}), Error);  // k is periodic (thin)
  EXPECT_THROW(grid::split_block(box, {5, 1, 1}), Error);  // fewer than 3 points a part
}

// The C-grid's wake cut ends at the closed trailing edge, where the halo continues one line
// (parallel::BlockHalos, pinched edges): the cut's last point reaches its diagonal neighbour
// across the cut, the point beside the trailing edge on the other side; but the trailing
// edge's own two copies are wall points, and a step from them along j must find nothing, as at
// any wall (the wall omega, wall distance and wall shear take one-sided differences there).
TEST(MultiBlock, CGridTrailingEdgeSeesNoHaloAcrossTheWall) {
  grid::FoilParams fp;
  fp.side_points = 17;
  fp.nj = 9;
  fp.wake_points = 7;
  const Layout lay(grid::single_block_grid(grid::generate_foil(fp)));
  const int nw = fp.wake_points - 1;
  const int ni = lay.n(0, 0);
  for (const int te : {nw, ni - 1 - nw}) {
    const Ijk p = lay.ijk(lay.index(0, te, 0, 0));
    EXPECT_EQ(lay.neighbour(p, 1, -1), -1) << te;
    EXPECT_EQ(lay.room(p, 1, -1), 0) << te;
    const Ijk above = lay.ijk(lay.index(0, te, 1, 0));
    EXPECT_EQ(lay.neighbour(above, 1, -2), -1) << te;
    EXPECT_EQ(lay.offset(p, {0, -1, 0}), -1) << te;
  }
  // the cut's last point: its halo neighbour below, and from there the diagonal one
  const Ijk cut = lay.ijk(lay.index(0, nw - 1, 0, 0));
  const long below = lay.neighbour(cut, 1, -1);
  ASSERT_GE(below, 0);
  const long diagonal = lay.neighbour(lay.ijk(static_cast<std::size_t>(below)), 0, 1);
  ASSERT_GE(diagonal, 0);
  EXPECT_EQ(lay.offset(cut, {1, -1, 0}), diagonal);
  // it stands for the point at j = 1 beside the other copy of the trailing edge
  EXPECT_EQ(lay.unknown(static_cast<std::size_t>(diagonal)),
            lay.unknown(lay.index(0, ni - 1 - nw, 1, 0)));
}

// A C-grid cut along i for the ranks: its wake cut, an interface of the block with itself, is
// cut with it, each piece joined to the piece that holds its image. The cut grid must solve
// the same unknowns (every shared plane and both sides of the cut merged, the trailing edge's
// copies apart), its interfaces must match point for point, and its trailing edges must see
// the halo as the uncut grid's do.
TEST(MultiBlock, CGridCutAlongIKeepsItsWakeCut) {
  grid::FoilParams fp;
  fp.side_points = 33;
  fp.nj = 9;
  fp.wake_points = 9;
  const grid::Block foil = grid::generate_foil(fp);
  const std::size_t whole = parallel::BlockHalos(grid::single_block_grid(foil), 2).unknowns();
  for (const int parts : {2, 3, 5, 7, 22}) {  // 7: a cut next to a trailing edge, 22: at both
    const grid::Grid cut = grid::split_block(foil, {parts, 1, 1});
    ASSERT_EQ(cut.blocks.size(), static_cast<std::size_t>(parts));
    const parallel::BlockHalos h(cut, 2);  // matches the interfaces (throws where they do not)
    EXPECT_EQ(h.unknowns(), whole) << parts << " parts";
    const Layout lay(cut);
    const Eigen::Vector3d te = foil.point(fp.wake_points - 1, 0, 0);
    int copies = 0;
    for (int b = 0; b < lay.blocks(); ++b) {
      for (int i = 0; i < lay.n(b, 0); ++i) {
        const std::size_t q = lay.index(b, i, 0, 0);
        if (!lay.owned(q) ||
            (cut.blocks[static_cast<std::size_t>(b)].point(i, 0, 0) - te).norm() > 1e-12)
          continue;
        ++copies;
        const Ijk p = lay.ijk(q);
        EXPECT_EQ(lay.neighbour(p, 1, -1), -1) << parts << " parts";  // a wall point
        // the cut's last point on its side sees the point beside this copy diagonally
        EXPECT_TRUE(lay.offset(p, {1, -1, 0}) >= 0 || lay.offset(p, {-1, -1, 0}) >= 0);
      }
    }
    EXPECT_EQ(copies, 2) << parts << " parts: the trailing edge's two copies, both solved";
  }
}

}  // namespace
}  // namespace carena::flow
