// The flow solver over MPI ranks (run by CTest under mpirun -np 2; on one process the tests
// skip): a grid split into blocks and distributed over the ranks must give the answer of one
// process on the one-block grid to the linear solvers' tolerance (issue 3: "a run on 1 rank and
// on 2 ranks gives the same answer"). Each rank compares its own points with a one-process
// solve of the whole grid that it runs alongside (PETSc on MPI_COMM_SELF), matched through the
// coordinates; the largest difference over the ranks is checked.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <tuple>

#include "../flow/mms_solution.hpp"
#include "../flow/multiblock_grids.hpp"
#include "../flow/overset_cylinder_grids.hpp"
#include "../flow/projection_check.hpp"
#include "flow/box_grid.hpp"
#include "flow/flow_solver.hpp"
#include "flow/petsc_session.hpp"
#include "flow/wall_loads.hpp"
#include "grid/split.hpp"
#include "parallel/decompose.hpp"
#include "turbulence/wall_distance.hpp"

namespace carena::flow {
namespace {

int world_size() {
  PetscSession::ensure();
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

using test::Key;
using test::key;

/// Largest difference in velocity and pressure over every rank's own points, against the
/// one-process solution `serial`.
std::array<double, 2> difference(const FlowSolver& serial, const FlowSolver& par) {
  std::map<Key, std::size_t> at;
  for (std::size_t q = 0; q < serial.layout().size(); ++q) {
    if (serial.layout().owned(q)) at[key(serial.geometry().point(q))] = q;
  }
  std::array<double, 2> d{0.0, 0.0};
  long missing = 0;
  for (std::size_t q = 0; q < par.layout().size(); ++q) {
    if (!par.layout().real(q)) continue;
    const auto it = at.find(key(par.geometry().point(q)));
    if (it == at.end()) {
      ++missing;
      continue;
    }
    for (std::size_t c = 0; c < 3; ++c)
      d[0] = std::max(d[0], std::abs(serial.velocity()[c][it->second] - par.velocity()[c][q]));
    d[1] = std::max(d[1], std::abs(serial.pressure()[it->second] - par.pressure()[q]));
  }
  EXPECT_EQ(missing, 0);
  std::array<double, 2> global{0.0, 0.0};
  MPI_Allreduce(d.data(), global.data(), 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return global;
}

Distribution over_world(const grid::Grid& g) {
  const auto d = parallel::decompose(g, world_size());
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) std::printf("%s\n", d.report(g).c_str());
  Distribution out;
  out.comm = MPI_COMM_WORLD;
  out.rank_of_block = d.rank_of_block;
  return out;
}

// The lid-driven cavity (walls, a pinned pressure level, a periodic thin direction) on 4 blocks
// over the ranks (issue 3: "the same case on 4 blocks over 2 ranks").
TEST(MpiFlow, CavityOnFourBlocksOverTheRanksMatchesOneProcess) {
  if (world_size() < 2) GTEST_SKIP() << "run under mpirun -np 2";
  const grid::Block box = test::cavity_box(25);
  grid::Grid one;
  one.blocks.push_back(box);
  const grid::Grid four = grid::split_block(box, {2, 2, 1});
  // one pressure correction an outer iteration, and two (PISO-type: the Jacobi step between
  // them reads the momentum rows across the ranks)
  for (const int correctors : {1, 2}) {
    FlowSettings s = test::tight_settings(0.01, 0.05);
    s.pressure_correctors = correctors;
    FlowSolver serial(one, test::cavity_conditions(), s);
    FlowSolver par(four, test::cavity_conditions(), s, over_world(four));
    // and over the ranks with PETSc's three KSP solves in place of the three momentum
    // components solved together (SharedMatrixSolver): the same block Jacobi/ILU(0) method
    FlowSettings petsc = s;
    petsc.momentum.fused = false;
    FlowSolver apart(four, test::cavity_conditions(), petsc, over_world(four));
    EXPECT_LT(par.layout().unknowns(), serial.layout().unknowns());
    EXPECT_TRUE(serial.momentum_components_together());
    EXPECT_TRUE(par.momentum_components_together());
    EXPECT_FALSE(apart.momentum_components_together());
    serial.set_initial({}, {}, 0.0);
    par.set_initial({}, {}, 0.0);
    apart.set_initial({}, {}, 0.0);
    for (int k = 0; k < 5; ++k) {
      const auto rs = serial.step();
      const auto rp = par.step();
      const auto ra = apart.step();
      EXPECT_EQ(rs.outer, rp.outer);
      EXPECT_NEAR(rs.momentum_residual, rp.momentum_residual, 1e-8);
      EXPECT_EQ(ra.outer, rp.outer);
      EXPECT_EQ(ra.momentum_iterations, rp.momentum_iterations);
      EXPECT_NEAR(ra.momentum_residual, rp.momentum_residual, 1e-8);
    }
    const auto d = difference(serial, par), da = difference(serial, apart);
    std::printf(
        "cavity, 4 blocks over the ranks, %d corrector(s): du %.3e dp %.3e (PETSc's momentum "
        "solves over the ranks: du %.3e dp %.3e)\n",
        correctors, d[0], d[1], da[0], da[1]);
    EXPECT_LT(d[0], 1e-9);
    EXPECT_LT(d[1], 1e-9);
    EXPECT_LT(da[0], 1e-9);
    EXPECT_LT(da[1], 1e-9);
  }
}

// The wall distance over the ranks: each rank has only its blocks' walls, and the union of all
// ranks' wall facets must give every point the distance one process finds (the cavity's four
// walls on 4 blocks over the ranks; the same facets, so the same numbers to round-off).
TEST(MpiFlow, WallDistanceOverTheRanksMatchesOneProcess) {
  if (world_size() < 2) GTEST_SKIP() << "run under mpirun -np 2";
  const grid::Block box = test::cavity_box(17);
  grid::Grid one;
  one.blocks.push_back(box);
  const grid::Grid four = grid::split_block(box, {2, 2, 1});
  const FlowSolver serial(one, test::cavity_conditions(), test::tight_settings(0.01, 0.05));
  const FlowSolver par(four, test::cavity_conditions(), test::tight_settings(0.01, 0.05),
                       over_world(four));
  const turbulence::WallDistance ws(serial.geometry(), serial.boundaries());
  const turbulence::WallDistance wp(par.geometry(), par.boundaries());
  EXPECT_EQ(ws.wall_triangles(), wp.wall_triangles());
  std::map<Key, std::size_t> at;
  for (std::size_t q = 0; q < serial.layout().size(); ++q) {
    if (serial.layout().owned(q)) at[key(serial.geometry().point(q))] = q;
  }
  double d = 0.0;
  for (std::size_t q = 0; q < par.layout().size(); ++q) {
    if (!par.layout().real(q)) continue;
    const auto it = at.find(key(par.geometry().point(q)));
    ASSERT_NE(it, at.end());
    d = std::max(d, std::abs(ws.distance()[it->second] - wp.distance()[q]));
  }
  double global = 0.0;
  MPI_Allreduce(&d, &global, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_LT(global, 1e-14);
}

/// Three steps of m (imposed velocity and pressure on every face, tight tolerances) on `one` in
/// this process and on `par` over the ranks: their largest differences (difference()).
std::array<double, 2> manufactured_difference(const test::Manufactured& m, const grid::Grid& one,
                                              const grid::Grid& par) {
  const BoundaryCondition bc = test::imposed_condition(m);
  FlowSolver serial(one, {bc}, test::tight_settings(m.nu, 0.02));
  FlowSolver over(par, {bc}, test::tight_settings(m.nu, 0.02), over_world(par));
  test::start_from(serial, m);
  test::start_from(over, m);
  for (int k = 0; k < 3; ++k) {
    serial.step();
    over.step();
  }
  return difference(serial, over);
}

// The manufactured solution on the skewed cube in two blocks, the second turned in index space,
// one block per rank: an interface of two orientations between ranks.
TEST(MpiFlow, SkewedTwoBlockGridOverTheRanksMatchesOneProcess) {
  if (world_size() < 2) GTEST_SKIP() << "run under mpirun -np 2";
  const test::Manufactured m;
  const grid::Block cube = test::skewed_cube(11);
  grid::Grid one;
  one.blocks.push_back(cube);
  const grid::Grid two = test::turn_block(grid::split_block(cube, {2, 1, 1}), 1);
  const auto d = manufactured_difference(m, one, two);
  std::printf("skewed cube, 2 blocks over the ranks: du %.3e dp %.3e\n", d[0], d[1]);
  EXPECT_LT(d[0], 1e-10);
  EXPECT_LT(d[1], 1e-10);
}

// The skewed cube in three blocks, the last two turned in index space, over the ranks: three
// blocks do not balance over two ranks, so parallel::balancing_cuts cuts them, interfaces and
// all (grid::split_grid), and pieces of the interfaces of two orientations join pieces on
// other ranks.
TEST(MpiFlow, JoinedBlocksCutForTheRanksMatchOneProcess) {
  if (world_size() < 2) GTEST_SKIP() << "run under mpirun -np 2";
  const test::Manufactured m;
  const grid::Block cube = test::skewed_cube(13);
  grid::Grid one;
  one.blocks.push_back(cube);
  const grid::Grid three =
      test::turn_block(test::turn_block(grid::split_block(cube, {3, 1, 1}), 1), 2, true);
  const auto parts = parallel::balancing_cuts(three, world_size());
  const grid::Grid cut = grid::split_grid(three, parts);
  ASSERT_GT(cut.blocks.size(), three.blocks.size());
  EXPECT_LE(parallel::decompose(cut, world_size()).imbalance(), 1.1);
  const auto d = manufactured_difference(m, one, cut);
  std::printf("skewed cube, 3 blocks cut into %zu over the ranks: du %.3e dp %.3e\n",
              cut.blocks.size(), d[0], d[1]);
  EXPECT_LT(d[0], 1e-10);
  EXPECT_LT(d[1], 1e-10);
}

// The p' system with the boundary points' rows taken out (Projection::eliminate_boundary_rows)
// over the ranks: a boundary point that another rank holds a copy of keeps its row (the rows
// there reference it), the others are taken out, and one correction lands where the full
// system's does (tests/flow/test_solver_unit.cpp, on one process). The skewed cube's two blocks,
// the second turned, one per rank. Measured 2026-12-24: below 4e-12 of the correction.
TEST(MpiFlow, TheBoundaryRowsTakenOutOverTheRanksGiveTheCorrectionOfTheFullSystem) {
  if (world_size() < 2) GTEST_SKIP() << "run under mpirun -np 2";
  const test::Manufactured m;
  const grid::Grid two =
      test::turn_block(grid::split_block(test::skewed_cube_with_outlet(9), {2, 1, 1}), 1);
  const Layout lay(two, over_world(two));
  const Geometry geo(two, lay);
  for (const bool dirichlet : {true, false}) {
    const BoundaryMap bcs(two, geo, test::projection_conditions(m, dirichlet));
    const auto d = test::eliminated_against_full_system(geo, bcs);
    std::printf("2 ranks, %s: differences %.2e (velocity), %.2e (p) of the correction\n",
                dirichlet ? "an imposed-pressure face" : "Neumann faces only", d[0], d[1]);
    EXPECT_LT(d[0], 1e-9) << dirichlet;
    EXPECT_LT(d[1], 1e-9) << dirichlet;
  }
}

// Overset grids over the ranks (issue 7: "blocks on different ranks donate to each other"). The
// fields of the one-process run and of the run over the ranks, point by point: grid blocks
// overlap, so points are matched by their (uncut) grid block and their coordinates. The roles
// (iblank) must agree exactly.
std::array<double, 2> overset_difference(const FlowSolver& serial, const FlowSolver& par) {
  const auto keyed = [](const FlowSolver& s, std::size_t q) {
    return std::make_pair(s.uncut_block(s.layout().grid_block(s.layout().ijk(q).block)),
                          key(s.geometry().point(q)));
  };
  std::map<std::pair<int, Key>, std::size_t> at;
  for (std::size_t q = 0; q < serial.layout().size(); ++q) {
    if (serial.layout().owned(q)) at[keyed(serial, q)] = q;
  }
  std::array<double, 2> d{0.0, 0.0};
  long missing = 0, roles = 0, compared = 0;
  for (std::size_t q = 0; q < par.layout().size(); ++q) {
    if (!par.layout().owned(q)) continue;
    const auto it = at.find(keyed(par, q));
    if (it == at.end()) {
      ++missing;
      continue;
    }
    ++compared;
    roles += serial.overset().iblank(it->second) != par.overset().iblank(q);
    for (std::size_t c = 0; c < 3; ++c)
      d[0] = std::max(d[0], std::abs(serial.velocity()[c][it->second] - par.velocity()[c][q]));
    d[1] = std::max(d[1], std::abs(serial.pressure()[it->second] - par.pressure()[q]));
  }
  EXPECT_EQ(missing, 0);
  EXPECT_EQ(roles, 0);
  EXPECT_GT(compared, 0);
  std::array<double, 2> global{0.0, 0.0};
  MPI_Allreduce(d.data(), global.data(), 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return global;
}

FlowSettings tight_towed(int max_outer) {
  FlowSettings s = test::towed_settings(max_outer);
  const FlowSettings t = test::tight_settings(s.nu, s.dt);
  s.outer_tolerance = t.outer_tolerance;
  s.momentum.rtol = t.momentum.rtol;
  s.momentum.atol = t.momentum.atol;
  s.pressure.rtol = t.pressure.rtol;
  s.pressure.atol = t.pressure.atol;
  return s;
}

Distribution ranks_of(std::vector<int> rank_of_block) {
  Distribution d;
  d.comm = MPI_COMM_WORLD;
  d.rank_of_block = std::move(rank_of_block);
  return d;
}

/// The towed runs on one process and over the ranks; `cut` (with the distribution's origins)
/// is the grid the ranks hold when blocks were cut for them, `moving` its moving blocks.
void expect_towed_runs_agree(const grid::Grid& g, const FlowSettings& s, const Distribution& dist,
                             const char* what, const grid::Grid* cut = nullptr,
                             std::vector<int> moving = {}) {
  FlowSolver serial(g, test::cylinder_conditions(), s);
  FlowSettings ps = s;
  if (cut != nullptr) ps.moving_blocks = std::move(moving);
  FlowSolver par(cut != nullptr ? *cut : g, test::cylinder_conditions(), ps, dist);
  serial.set_initial({}, {}, 0.0);
  par.set_initial({}, {}, 0.0);
  EXPECT_GT(par.overset().remote_unknowns().size(), 0u);  // donors across the ranks
  for (int k = 0; k < 6; ++k) {
    const auto rs = serial.step();
    const auto rp = par.step();
    EXPECT_EQ(rs.outer, rp.outer);
    EXPECT_NEAR(rs.momentum_residual, rp.momentum_residual, 1e-8);
  }
  EXPECT_EQ(serial.overset().receptors(), par.overset().receptors());
  EXPECT_EQ(serial.overset().holes(), par.overset().holes());
  EXPECT_EQ(serial.overset().orphans(), par.overset().orphans());
  EXPECT_GT(serial.uncovered_points(), 0);
  EXPECT_EQ(serial.uncovered_points(), par.uncovered_points());
  EXPECT_EQ(serial.lagged_assemblies(), par.lagged_assemblies());
  const auto d = overset_difference(serial, par);
  std::printf("%s: du %.3e dp %.3e\n", what, d[0], d[1]);
  EXPECT_LT(d[0], 1e-9);
  EXPECT_LT(d[1], 1e-9);
}

// The cylinder O-grid towed through the background (test_overset_flow.cpp), one block per
// rank: every fringe of either grid takes its donors from the other rank, through the
// interpolation rows of the implicit systems and the explicit interpolation; the lagged
// assembly runs on each rank. Then a body of two blocks on different ranks (the O-grid and a
// collar around it, moving as one group), so that receptors of one moving grid have donors in
// the other moving grid and in the background, on both ranks.
TEST(MpiFlow, TowedCylinderOnOversetGridsOverTheRanksMatchesOneProcess) {
  if (world_size() < 2) GTEST_SKIP() << "run under mpirun -np 2";
  const grid::Grid g = test::cylinder_in_background();
  const Distribution dist = over_world(g);
  ASSERT_NE(dist.rank_of_block[0], dist.rank_of_block[1]);
  expect_towed_runs_agree(g, tight_towed(6), dist, "towed cylinder, a grid per rank");
  grid::Grid body = g;
  body.blocks.push_back(
      test::thin_ogrid("collar", 1.2, 2.2, 61, 11, 1.0, grid::BoundaryKind::Overset, "overset"));
  FlowSettings s = tight_towed(6);
  s.overset.priority = {0, 2, 1};
  s.overset.group = {0, 1, 1};
  s.moving_blocks = {1, 2};
  expect_towed_runs_agree(body, s, ranks_of({0, 1, 0}),
                          "towed cylinder and collar, the body over both ranks");
}

// The background cut in two along x for the ranks (as the flow job cuts blocks that would
// leave the ranks unbalanced): the assembly works on the uncut grid, so the connectivity and
// the answer are those of one process on the uncut grid; the cut runs through the region the
// O-grid sweeps, so donor cells and receptors lie on both sides of it and on its plane.
TEST(MpiFlow, TowedCylinderWithTheBackgroundCutForTheRanksMatchesOneProcess) {
  if (world_size() < 2) GTEST_SKIP() << "run under mpirun -np 2";
  const grid::Grid g = test::cylinder_in_background();
  Distribution dist;
  dist.comm = MPI_COMM_WORLD;
  dist.uncut = std::make_shared<const grid::Grid>(g);
  const grid::Grid cut = grid::split_grid(g, {{2, 1, 1}, {1, 1, 1}}, &dist.origin);
  ASSERT_EQ(cut.blocks.size(), 3u);
  dist.rank_of_block = {0, 1, 1};
  expect_towed_runs_agree(g, tight_towed(6), dist, "towed cylinder, the background cut", &cut, {2});
  // The conservative correction: one normal velocity for each region an inner fringe encloses,
  // the background's region labelled across its pieces on both ranks.
  FlowSettings c = tight_towed(6);
  c.overset.conservative = true;
  expect_towed_runs_agree(g, c, dist, "the same, conservative", &cut, {2});
}

// Wall loads of a body covered by two overlapping wall grids held by different ranks: each
// rank ranks the walls of the whole grid, so the loads are those of one process
// (test_overset_flow.cpp, WallLoadsCountABodyCoveredByTwoGridsOnce).
TEST(MpiFlow, OverlappingWallsOnDifferentRanksCountOnce) {
  if (world_size() < 2) GTEST_SKIP() << "run under mpirun -np 2";
  const test::CoveredTwice c = test::cylinder_covered_twice();
  const grid::Grid& g = c.grid;
  FlowSolver serial(g, c.conditions, c.settings);
  FlowSolver par(g, c.conditions, c.settings, ranks_of({0, 1, 0}));
  const auto p = [](const Eigen::Vector3d& x, double) { return x.x() + 0.3 * x.y(); };
  serial.set_initial({}, p, 0.0);
  par.set_initial({}, p, 0.0);
  for (const std::vector<std::string>& patches :
       {std::vector<std::string>{}, {"second wall"}, {"wall"}}) {
    WallLoadsSpec spec;
    spec.patches = patches;
    const forces::Loads a = wall_loads(serial, g, spec);
    const forces::Loads b = wall_loads(par, g, spec);
    EXPECT_NEAR(a.area, b.area, 1e-13);
    EXPECT_GT(a.area, 0.0);
    EXPECT_NEAR((a.pressure_force - b.pressure_force).norm(), 0.0, 1e-13);
    EXPECT_NEAR((a.pressure_moment - b.pressure_moment).norm(), 0.0, 1e-13);
  }
}

}  // namespace
}  // namespace carena::flow
