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
#include <tuple>

#include "../flow/mms_solution.hpp"
#include "../flow/multiblock_grids.hpp"
#include "flow/box_grid.hpp"
#include "flow/flow_solver.hpp"
#include "flow/petsc_session.hpp"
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
  return {MPI_COMM_WORLD, d.rank_of_block};
}

// The lid-driven cavity (walls, a pinned pressure level, a periodic thin direction) on 4 blocks
// over the ranks (issue 3: "the same case on 4 blocks over 2 ranks").
TEST(MpiFlow, CavityOnFourBlocksOverTheRanksMatchesOneProcess) {
  if (world_size() < 2) GTEST_SKIP() << "run under mpirun -np 2";
  const grid::Block box = test::cavity_box(25);
  grid::Grid one;
  one.blocks.push_back(box);
  const grid::Grid four = grid::split_block(box, {2, 2, 1});
  FlowSolver serial(one, test::cavity_conditions(), test::tight_settings(0.01, 0.05));
  FlowSolver par(four, test::cavity_conditions(), test::tight_settings(0.01, 0.05),
                 over_world(four));
  EXPECT_LT(par.layout().unknowns(), serial.layout().unknowns());
  serial.set_initial({}, {}, 0.0);
  par.set_initial({}, {}, 0.0);
  for (int k = 0; k < 5; ++k) {
    const auto rs = serial.step();
    const auto rp = par.step();
    EXPECT_EQ(rs.outer, rp.outer);
    EXPECT_NEAR(rs.momentum_residual, rp.momentum_residual, 1e-8);
  }
  const auto d = difference(serial, par);
  std::printf("cavity, 4 blocks over the ranks: du %.3e dp %.3e\n", d[0], d[1]);
  EXPECT_LT(d[0], 1e-9);
  EXPECT_LT(d[1], 1e-9);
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

// The manufactured solution on the skewed cube in two blocks, the second turned in index space,
// one block per rank: an interface of two orientations between ranks.
TEST(MpiFlow, SkewedTwoBlockGridOverTheRanksMatchesOneProcess) {
  if (world_size() < 2) GTEST_SKIP() << "run under mpirun -np 2";
  const test::Manufactured m;
  BoundaryCondition bc;
  bc.patch = "mms";
  bc.kind = grid::BoundaryKind::Inflow;
  bc.velocity = [m](const Eigen::Vector3d& x, double t) { return m.velocity(x, t); };
  bc.pressure = [m](const Eigen::Vector3d& x, double t) { return m.pressure(x, t); };
  bc.pressure_condition = PressureCondition::Dirichlet;
  const grid::Block cube = test::skewed_cube(11);
  grid::Grid one;
  one.blocks.push_back(cube);
  const grid::Grid two = test::turn_block(grid::split_block(cube, {2, 1, 1}), 1);
  const auto start = [&](FlowSolver& s) {
    s.set_initial([m](const Eigen::Vector3d& x, double t) { return m.velocity(x, t); },
                  [m](const Eigen::Vector3d& x, double t) { return m.pressure(x, t); }, 0.0);
    s.set_source_function([m](const Eigen::Vector3d& x, double t) { return m.source(x, t); });
  };
  FlowSolver serial(one, {bc}, test::tight_settings(m.nu, 0.02));
  FlowSolver par(two, {bc}, test::tight_settings(m.nu, 0.02), over_world(two));
  start(serial);
  start(par);
  for (int k = 0; k < 3; ++k) {
    serial.step();
    par.step();
  }
  const auto d = difference(serial, par);
  std::printf("skewed cube, 2 blocks over the ranks: du %.3e dp %.3e\n", d[0], d[1]);
  EXPECT_LT(d[0], 1e-10);
  EXPECT_LT(d[1], 1e-10);
}

}  // namespace
}  // namespace carena::flow
