// The overset coupling of the flow solver (flow::OversetRows, unit): the interpolation rows of
// a one-cell-thick system, a uniform stream carried exactly across overlapping curvilinear
// grids, the fringe mass balance with and without the conservative correction, and the
// set-up errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>

#include "../overset/grids.hpp"
#include "core/error.hpp"
#include "flow/flow_solver.hpp"
#include "flow/wall_loads.hpp"
#include "grid/split.hpp"
#include "mms_solution.hpp"
#include "overset_cylinder_grids.hpp"
#include "overset_grids.hpp"

namespace carena::flow {
namespace {

using test::cylinder_conditions;
using test::cylinder_in_background;
using test::thin_ogrid;
using test::towed_settings;

TEST(OversetFlow, RowsOfAOneCellThickSystemInterpolateLinearFieldsExactly) {
  const grid::Grid g = cylinder_in_background();
  const Layout lay(g);
  OversetSettings s;
  s.priority = {0, 1};
  overset::Assembler assembler;
  const overset::Connectivity con = assembler.assemble(overset_views(g, s));
  ASSERT_EQ(con.stats.orphans, 0u) << con.summary();
  const OversetRows rows(g, lay, con);
  // the two k planes of a one-cell-thick grid are one stored plane, and the O-grid's last i
  // plane repeats its first: each stored receptor once
  std::size_t stored = 0;
  for (const auto& r : con.receptors)
    stored += r.ijk[2] == 0 && !(r.block == 1 && r.ijk[0] == g.blocks[1].ni() - 1);
  EXPECT_EQ(rows.receptors(), stored);
  EXPECT_GT(2 * stored, con.receptors.size() - 10);
  EXPECT_GT(rows.holes(), 0u);
  // a linear field, interpolated at the receptors, is reproduced; holes take the given value
  const auto f = [](const Eigen::Vector3d& x) { return 0.3 + 1.7 * x.x() - 0.9 * x.y(); };
  const Geometry geo(g, Layout(g));
  std::vector<double> phi(lay.size()), exact(lay.size());
  for (std::size_t q = 0; q < lay.size(); ++q) {
    exact[q] = f(geo.point(q));
    phi[q] = rows.replaced(q) ? 1e3 : exact[q];
  }
  rows.interpolate(phi, -7.0);
  std::size_t interpolated = 0;
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (rows.role(q) == OversetRole::Hole) {
      EXPECT_EQ(phi[q], -7.0);
    } else {
      EXPECT_NEAR(phi[q], exact[q], 1e-11) << "point " << q;
    }
    interpolated += rows.role(q) == OversetRole::Interpolated;
    EXPECT_EQ(rows.iblank(q), rows.role(q) == OversetRole::Active ? 1
                              : rows.role(q) == OversetRole::Hole ? 0
                                                                  : -1);
  }
  EXPECT_EQ(interpolated, rows.receptors());
  // the matrix row of a receptor: 1 on the diagonal, weights summing to one off it
  SparseRows m(lay.size());
  RowSink a{&m};
  for (std::size_t q = 0; q < lay.size(); ++q) {
    m.begin_row(q);
    if (rows.replaced(q)) {
      rows.add_row(q, a);
    } else {
      a.add(static_cast<long>(q), 1.0);
    }
  }
  m.finish();
  std::vector<double> r;
  m.multiply(exact, r);
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (rows.role(q) == OversetRole::Interpolated) {
      EXPECT_NEAR(r[q], 0.0, 1e-11);
    }
  }
}

/// The skewed cube of n^3 points with the rotated, warped box (n^3 points, side 0.5) centred at
/// `centre` inside it.
grid::Grid cube_with_box(int n, const Eigen::Vector3d& centre) {
  grid::Grid g;
  g.blocks.push_back(test::skewed_cube(n));
  g.blocks.push_back(test::rotated_box("box", n, 0.5, centre));
  return g;
}

/// u = U and p = 0 imposed on the cube's faces.
BoundaryCondition uniform_inflow(const Eigen::Vector3d& u) {
  BoundaryCondition bc;
  bc.patch = "mms";
  bc.kind = grid::BoundaryKind::Inflow;
  bc.velocity = [u](const Eigen::Vector3d&, double) { return u; };
  bc.pressure_condition = PressureCondition::Dirichlet;
  return bc;
}

/// Outer iterations and linear solves converged far below what the tests compare, the box
/// over the cube.
FlowSettings converged_settings() {
  FlowSettings s;
  s.nu = 0.01;
  s.dt = 0.05;
  s.max_outer = 20;
  s.outer_tolerance = 1e-8;
  s.momentum.rtol = 1e-13;
  s.pressure.rtol = 1e-13;
  s.overset.priority = {0, 1};
  return s;
}

TEST(OversetFlow, UniformStreamCrossesOverlappingCurvilinearGridsUnchanged) {
  // The discrete equations hold a uniform stream exactly on every grid (GCL), and the
  // trilinear rows reproduce it: any error would come from the coupling.
  const Eigen::Vector3d u(1.0, 0.4, -0.3);
  FlowSolver solver(cube_with_box(13, {0.58, 0.52, 0.56}), {uniform_inflow(u)},
                    converged_settings());
  solver.set_initial([u](const Eigen::Vector3d&, double) { return u; }, {}, 0.0);
  for (int k = 0; k < 3; ++k) solver.step();
  double du = 0.0, p = 0.0;
  for (std::size_t q = 0; q < solver.layout().size(); ++q) {
    if (solver.overset().role(q) == OversetRole::Hole) continue;
    for (std::size_t c = 0; c < 3; ++c)
      du = std::max(du, std::abs(solver.velocity()[c][q] - u[static_cast<int>(c)]));
    p = std::max(p, std::abs(solver.pressure()[q]));
  }
  EXPECT_LT(du, 1e-10);
  EXPECT_LT(p, 1e-10);
  EXPECT_GT(solver.overset().receptors(), 0u);
  EXPECT_EQ(solver.overset().orphans(), 0u);
}

TEST(OversetFlow, UniformStreamStaysUniformAroundABoxMovingThroughTheCube) {
  // The box translates through the cube (relative motion): the connectivity is assembled again
  // every step, the cube's points the box leaves become receptors and then active again, and
  // a uniform stream must stay exactly uniform through all of it.
  const Eigen::Vector3d u(1.0, 0.4, -0.3);
  const grid::Grid g = cube_with_box(17, {0.5, 0.5, 0.56});
  const BoundaryCondition bc = uniform_inflow(u);
  FlowSettings s = converged_settings();
  s.motion.velocity = {0.6, 0.2, 0.0};
  s.moving_blocks = {1};
  FlowSolver solver(g, std::vector{bc}, s);
  solver.set_initial([u](const Eigen::Vector3d&, double) { return u; }, {}, 0.0);
  const std::vector<int> before = [&] {
    std::vector<int> ib;
    for (std::size_t q = 0; q < solver.layout().size(); ++q)
      ib.push_back(solver.overset().iblank(q));
    return ib;
  }();
  for (int k = 0; k < 6; ++k) solver.step();
  double du = 0.0, p = 0.0;
  std::size_t changed = 0;
  for (std::size_t q = 0; q < solver.layout().size(); ++q) {
    changed += solver.overset().iblank(q) != before[q];
    if (solver.overset().role(q) == OversetRole::Hole) continue;
    for (std::size_t c = 0; c < 3; ++c)
      du = std::max(du, std::abs(solver.velocity()[c][q] - u[static_cast<int>(c)]));
    p = std::max(p, std::abs(solver.pressure()[q]));
  }
  // the box moved 0.19 m, three of the cube's cells: receptors became active and back
  EXPECT_GT(changed, 50u);
  EXPECT_EQ(solver.overset().orphans(), 0u);
  EXPECT_LT(du, 1e-10);
  EXPECT_LT(p, 1e-10);
  // the box moved, the cube did not
  EXPECT_NEAR(
      (solver.geometry().point(solver.layout().index(1, 0, 0, 0)) - g.blocks[1].point(0, 0, 0))
          .norm(),
      0.3 * std::sqrt(0.6 * 0.6 + 0.2 * 0.2), 1e-12);
  EXPECT_EQ(
      (solver.geometry().point(solver.layout().index(0, 3, 4, 5)) - g.blocks[0].point(3, 4, 5))
          .norm(),
      0.0);
}

TEST(OversetFlow, FourthOrderConvectionKeepsTheStreamUniformWithThreeFringeLayers) {
  // The fourth-order upwind-biased convection reaches three points upstream, so the receptors
  // must be three layers deep ([flow.overset] fringe_depth = 3; depth 2 is refused,
  // OversetFlow.SetUpErrors): a stencil reaching a hole would read the holes' value (0) and
  // break the stream. One cell thick: a background (41 x 41, h = 0.2) and a finer box (41 x 41,
  // h = 0.11, turned 0.4 rad, its lines warped) moving through it, so that the background
  // has holes inside the box that move with it. Checked: with the depth check lowered and
  // depth 2 here, 8 or 9 active points have a hole within three points at every step and the
  // velocity ends 0.025 off the stream.
  const Eigen::Vector3d u(1.0, 0.4, 0.0);
  grid::Grid g;
  const auto thin = [](grid::Block& b) {
    b.set_face(grid::Face::KMin, grid::BoundaryKind::Periodic, "thin");
    b.set_face(grid::Face::KMax, grid::BoundaryKind::Periodic, "thin");
  };
  g.blocks.push_back(overset::testing::box_block("background", -4, 4, 41, -4, 4, 41, 0, 0.1, 2));
  g.blocks.back().patches().clear();
  thin(g.blocks.back());
  for (auto f : {grid::Face::IMin, grid::Face::IMax, grid::Face::JMin, grid::Face::JMax})
    g.blocks.back().set_face(f, grid::BoundaryKind::Inflow, "mms");
  grid::Block box = overset::testing::box_block("box", -2.2, 2.2, 41, -2.2, 2.2, 41, 0, 0.1, 2);
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < 41; ++j) {
      for (int i = 0; i < 41; ++i) {
        const Eigen::Vector3d x = box.point(i, j, k);
        const double a = 0.4, wx = x.x() + 0.1 * std::sin(x.y()),
                     wy = x.y() + 0.1 * std::sin(x.x());
        box.set_point(i, j, k,
                      {0.3 + std::cos(a) * wx - std::sin(a) * wy,
                       -0.2 + std::sin(a) * wx + std::cos(a) * wy, x.z()});
      }
    }
  }
  box.patches().clear();
  thin(box);
  for (auto f : {grid::Face::IMin, grid::Face::IMax, grid::Face::JMin, grid::Face::JMax})
    box.set_face(f, grid::BoundaryKind::Overset, "overset");
  g.blocks.push_back(std::move(box));
  FlowSettings s = converged_settings();
  s.scheme = ConvectionScheme::FourthOrderUpwindBiased;
  s.overset.assembly.fringe_depth = 3;
  s.motion.velocity = {0.6, 0.2, 0.0};
  s.moving_blocks = {1};
  FlowSolver solver(g, {uniform_inflow(u)}, s);
  solver.set_initial([u](const Eigen::Vector3d&, double) { return u; }, {}, 0.0);
  // active points whose fourth-order stencil would reach a hole (none at depth 3)
  const auto reaching_a_hole = [&] {
    const Layout& lay = solver.layout();
    int count = 0;
    for (std::size_t q = 0; q < lay.size(); ++q) {
      if (solver.overset().role(q) != OversetRole::Active) continue;
      bool reaches = false;
      for (int d = 0; d < 2; ++d) {
        for (int reach = -3; reach <= 3; ++reach) {
          const long m = reach == 0 ? -1 : lay.neighbour(lay.ijk(q), d, reach);
          reaches = reaches || (m >= 0 && solver.overset().role(static_cast<std::size_t>(m)) ==
                                              OversetRole::Hole);
        }
      }
      count += reaches ? 1 : 0;
    }
    return count;
  };
  double du = 0.0;
  for (int k = 0; k < 6; ++k) {
    solver.step();
    EXPECT_GT(solver.overset().holes(), 50u);
    EXPECT_EQ(reaching_a_hole(), 0) << "step " << k;
    for (std::size_t q = 0; q < solver.layout().size(); ++q) {
      if (solver.overset().role(q) == OversetRole::Hole) continue;
      for (std::size_t c = 0; c < 3; ++c)
        du = std::max(du, std::abs(solver.velocity()[c][q] - u[static_cast<int>(c)]));
    }
  }
  EXPECT_EQ(solver.overset().orphans(), 0u);
  EXPECT_GT(solver.uncovered_points(), 0);
  EXPECT_LT(du, 1e-10);
}

/// cylinder_in_background with the O-grid reaching only to r1 (nj points, uniform); its
/// settings (Re 100); the solver started impulsively from a free stream of 1 m/s, which the far
/// field imposes.
grid::Grid thin_overlap(double r1, int nj) {
  grid::Grid g = cylinder_in_background();
  g.blocks[1] = thin_ogrid("cylinder", 0.5, r1, 49, nj, 1.0, grid::BoundaryKind::Wall, "wall");
  return g;
}

FlowSettings thin_overlap_settings() {
  FlowSettings s;
  s.nu = 0.01;
  s.dt = 0.1;
  s.max_outer = 4;
  s.overset.priority = {0, 1};
  return s;
}

std::unique_ptr<FlowSolver> impulsive_start(const grid::Grid& g, const FlowSettings& s) {
  const auto stream = [](const Eigen::Vector3d&, double) { return Eigen::Vector3d(1.0, 0.0, 0.0); };
  std::vector<BoundaryCondition> bcs = cylinder_conditions();
  bcs[1].velocity = stream;
  auto solver = std::make_unique<FlowSolver>(g, bcs, s);
  solver->set_initial(stream, {}, 0.0);
  return solver;
}

TEST(OversetFlow, OrphansTakeTheMeanOfTheirActiveNeighboursInTheFlow) {
  // A thin overlap: the O-grid reaches 0.4 beyond the wall (2 background cells of 0.2), so 16
  // of the background's points around the hole (8 stored: one cell thick) find no donor cell
  // free of holes. The solver replaces each orphan's equations by the mean of its block's
  // active neighbours; after every step of an impulsive start the fields must satisfy that
  // exactly and stay bounded. Checked: with the orphan rows left out of OversetRows, the
  // orphans keep their initial values and this fails. (Thinner overlaps, 0.2 or 0.3, make
  // loops of receptors interpolating from each other, and the momentum factorization then
  // meets a zero pivot: OversetFlow.LoopedReceptorsOfAThinOverlapStopWithADiagnostic.)
  const grid::Grid g = thin_overlap(0.9, 9);
  const FlowSettings s = thin_overlap_settings();
  const auto started = impulsive_start(g, s);
  FlowSolver& solver = *started;
  overset::Assembler assembler;
  const overset::Connectivity con = assembler.assemble(overset_views(g, s.overset));
  ASSERT_EQ(con.blocks[0].orphans, 16u) << con.orphan_report();
  ASSERT_EQ(con.blocks[1].orphans, 0u) << con.orphan_report();
  // each stored orphan once (the k planes of a one-cell-thick grid are one stored plane)
  std::size_t stored = 0;
  for (const auto& o : con.orphans) stored += o.ijk[2] == 0;
  EXPECT_EQ(solver.overset().orphans(), stored);
  const Layout& lay = solver.layout();
  // a block point as stored (the periodic k plane and the O-grid's seam wrap onto plane 0)
  const auto index = [&](int block, std::size_t point) {
    const grid::Block& b = g.blocks[static_cast<std::size_t>(block)];
    const auto ni = static_cast<std::size_t>(b.ni()), nj = static_cast<std::size_t>(b.nj());
    return lay.stored(block, {static_cast<int>(point % ni), static_cast<int>(point / ni % nj),
                              static_cast<int>(point / (ni * nj))});
  };
  for (int k = 0; k < 3; ++k) {
    solver.step();
    std::size_t checked = 0;
    for (const auto& o : con.orphans) {
      if (o.ijk[2] != 0) continue;  // the periodic k plane's repeat
      const std::size_t q = index(o.block, o.point);
      for (std::size_t c = 0; c < 3; ++c) {
        const auto& v = solver.velocity()[c];
        double mean = 0.0;
        for (const auto n : o.neighbours) mean += v[index(o.block, n)];
        mean /= static_cast<double>(o.neighbours.size());
        EXPECT_NEAR(v[q], mean, 1e-12) << "orphan of block " << o.block << " at i " << o.ijk[0]
                                       << " j " << o.ijk[1] << ", component " << c;
      }
      ++checked;
    }
    EXPECT_EQ(checked, stored);
    for (std::size_t q = 0; q < lay.size(); ++q) {
      ASSERT_TRUE(std::isfinite(solver.pressure()[q]));
      for (std::size_t c = 0; c < 3; ++c) ASSERT_LT(std::abs(solver.velocity()[c][q]), 3.0);
    }
  }
}

TEST(OversetFlow, LoopedReceptorsOfAThinOverlapStopWithADiagnostic) {
  // Thinner still (0.3 beyond the wall): the O-grid's outer fringe takes donor cells that hold
  // the background's hole fringe, whose receptors take the O-grid's points back, and where
  // two points coincide each is the other's donor with weight 1. The momentum rows are then
  // singular and ILU(0) meets a zero pivot in the first solve (a factor shift in PETSC_OPTIONS
  // would avoid it, and fail this test). Not repaired (turning every looped
  // receptor into an orphan was tried: the 0.4 overlap above then had 160 orphans and blew
  // up); the run stops with a diagnostic that names the cause and the remedy.
  const grid::Grid g = thin_overlap(0.8, 7);
  const FlowSettings s = thin_overlap_settings();
  const auto started = impulsive_start(g, s);
  FlowSolver& solver = *started;
  // the loop: two receptors, each the other's donor with weight 1 (coinciding points)
  const overset::Connectivity& con = solver.connectivity();
  std::map<std::pair<int, std::size_t>, const overset::Receptor*> receptor;
  for (const auto& r : con.receptors) receptor[{r.block, r.point}] = &r;
  const auto heaviest = [](const overset::Receptor& r) {
    const auto k = static_cast<std::size_t>(std::max_element(r.weights.begin(), r.weights.end()) -
                                            r.weights.begin());
    return std::pair{r.weights[k], std::pair{r.donor_block, r.donor_points[k]}};
  };
  std::size_t mutual = 0;
  for (const auto& r : con.receptors) {
    const auto [w, d] = heaviest(r);
    const auto it = receptor.find(d);
    if (w < 1.0 - 1e-9 || it == receptor.end()) continue;
    const auto [w2, back] = heaviest(*it->second);
    mutual += w2 > 1.0 - 1e-9 && back == std::pair{r.block, r.point} ? 1 : 0;
  }
  EXPECT_GT(mutual, 0u);
  try {
    solver.step();
    FAIL() << "the singular rows were solved";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    // PETSc's KSP names the reason; the three-component solver (SharedMatrixSolver) the pivot
    EXPECT_TRUE(what.find("DIVERGED_PC_FAILED") != std::string::npos ||
                what.find("the preconditioner failed: zero pivot") != std::string::npos)
        << what;
    EXPECT_NE(what.find("at step 1"), std::string::npos) << what;
    EXPECT_NE(what.find("the overlap is too thin"), std::string::npos) << what;
    EXPECT_NE(what.find("overset/receptors.csv"), std::string::npos) << what;
  }
}

TEST(OversetFlow, CylinderGridMovingThroughTheBackgroundUncoversPoints) {
  // The O-grid towed at 1 m/s through fluid at rest: the background's holes follow the body, and
  // the points it leaves behind become receptors (from the O-grid), then active, with values
  // from their donors; the start is impulsive.
  const grid::Grid g = cylinder_in_background();
  FlowSolver solver(g, cylinder_conditions(), towed_settings(10));
  solver.set_initial({}, {}, 0.0);
  const std::size_t holes = solver.overset().holes();
  for (int k = 0; k < 8; ++k) solver.step();
  EXPECT_GT(solver.uncovered_points(), 10);
  EXPECT_EQ(solver.overset().orphans(), 0u);
  EXPECT_NEAR(static_cast<double>(solver.overset().holes()), static_cast<double>(holes),
              0.2 * static_cast<double>(holes));
  // Nothing exceeds the body's speed by much anywhere (an uncovered point left at 0 or filled
  // badly would show as a spike), and the wall moves with the body.
  double top = 0.0;
  for (std::size_t q = 0; q < solver.layout().size(); ++q) {
    if (solver.overset().role(q) == OversetRole::Hole) continue;
    top = std::max(top, std::hypot(solver.velocity()[0][q], solver.velocity()[1][q]));
  }
  EXPECT_LT(top, 2.5);
  const std::size_t w = solver.layout().index(1, 5, 0, 0);
  EXPECT_NEAR(solver.velocity()[0][w], -1.0, 1e-9);
  EXPECT_NEAR(solver.geometry().point(w).x() - g.blocks[1].point(5, 0, 0).x(), -0.8, 1e-12);
}

void expect_lagged_equals_direct(const grid::Grid& g, const FlowSettings& s) {
  const auto run = [&](bool lagged) {
    FlowSettings t = s;
    t.overset.lagged = lagged;
    auto solver = std::make_unique<FlowSolver>(g, cylinder_conditions(), t);
    solver->set_initial({}, {}, 0.0);
    for (int k = 0; k < 5; ++k) solver->step();
    solver->step(0.05);  // what is left of the run: a shorter step
    return solver;
  };
  const auto lagged = run(true);
  const auto direct = run(false);
  EXPECT_EQ(lagged->lagged_assemblies(), 4);  // steps 2 to 5
  EXPECT_EQ(lagged->direct_assemblies(), 3);  // set_initial, step 1, the short last step
  EXPECT_EQ(direct->lagged_assemblies(), 0);
  EXPECT_EQ(direct->direct_assemblies(), 7);
  EXPECT_GT(lagged->uncovered_points(), 0);
  EXPECT_EQ(lagged->uncovered_points(), direct->uncovered_points());
  std::size_t differ = 0;
  for (std::size_t q = 0; q < lagged->layout().size(); ++q) {
    differ += lagged->pressure()[q] != direct->pressure()[q];
    for (std::size_t c = 0; c < 3; ++c)
      differ += lagged->velocity()[c][q] != direct->velocity()[c][q];
    differ += lagged->overset().iblank(q) != direct->overset().iblank(q);
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_DOUBLE_EQ(lagged->time(), 0.55);
}

TEST(OversetFlow, LaggedAssemblyGivesTheDirectResultBitForBit) {
  // The towed O-grid again, with the next step's connectivity assembled in its own thread
  // during each step (the default) and directly in the step: the positions are a function of
  // time, so every foreseen connectivity is the direct one and the fields agree bit for bit.
  // That needs the donor cell of a point on a shared cell face, the O-grid's seam included, to
  // be chosen by the point, not by the warm start (CellLocator::settle). A step of another dt
  // (here the last, shorter) is not foreseen and assembles directly.
  FlowSettings s = towed_settings(4);
  expect_lagged_equals_direct(cylinder_in_background(), s);
  // A body of two blocks moving as one group: the O-grid and an overlapping collar around it
  // (r 1.2 to 2.2, one cell thick too), each interpolating from the other, the collar from the
  // background. The group's internal connectivity is cached from the positions as built, in
  // the lagged assembler as in the direct one (a fresh lagged assembler caches it at t = 2 dt
  // and differs in the last bits).
  grid::Grid g = cylinder_in_background();
  g.blocks.push_back(
      thin_ogrid("collar", 1.2, 2.2, 61, 11, 1.0, grid::BoundaryKind::Overset, "overset"));
  s.overset.priority = {0, 2, 1};
  s.overset.group = {0, 1, 1};
  s.moving_blocks = {1, 2};
  expect_lagged_equals_direct(g, s);
}

TEST(OversetFlow, WallLoadsCountABodyCoveredByTwoGridsOnce) {
  // The cylinder (r = 0.5, span 0.1) covered twice, in the background: the O-grid of 49 points
  // around (listed first, priority 1) and a second one of 37 (priority 2: the better one,
  // listed last, so the ranking follows the priority, not the order), one group. Both walls'
  // cells point into the fluid only after their rows are reversed (clockwise i). With the
  // weights the better wall counts in full and the other only where its facets stick out of
  // the better one's: the area and, with p = x, the pressure force are those of the 36-sided
  // prism, exact for a linear p on flat facets, F_x = -(36 / 2) r^2 sin(2 pi / 36) span (minus
  // its volume) and area 36 (2 r sin(pi / 36)) span. What the covered wall adds to the area is
  // the facets' mismatch, below 0.2 % (the sagitta of the coarser facets); its points are holes
  // (p = 0), so it adds nothing to the force. Summed plainly the area would be twice as large.
  const test::CoveredTwice c = test::cylinder_covered_twice();
  const grid::Grid& g = c.grid;
  FlowSolver solver(g, c.conditions, c.settings);
  solver.set_initial(
      {}, [](const Eigen::Vector3d& x, double) { return x.x(); }, 0.0);
  constexpr double kPi = std::numbers::pi;
  const double r = 0.5, span = 0.1, n = 36.0;
  const double area = n * 2.0 * r * std::sin(kPi / n) * span;
  const double fx = -0.5 * n * r * r * std::sin(2.0 * kPi / n) * span;
  WallLoadsSpec spec;  // every wall
  const forces::Loads both = wall_loads(solver, g, spec);
  spec.patches = {"second wall"};
  const forces::Loads better = wall_loads(solver, g, spec);
  spec.patches = {"wall"};
  const forces::Loads covered = wall_loads(solver, g, spec);
  EXPECT_NEAR(better.area, area, 1e-12);
  EXPECT_NEAR(better.pressure_force.x(), fx, 1e-12);
  EXPECT_NEAR(both.pressure_force.x(), fx, 1e-12);
  EXPECT_NEAR(both.pressure_force.y(), 0.0, 1e-12);
  EXPECT_GT(covered.area, 0.0);  // the 48-gon's facets outside the 36-gon's
  EXPECT_LT(covered.area, 2e-3 * area);
  EXPECT_NEAR(both.area, better.area + covered.area, 1e-12);
}

TEST(OversetFlow, RefinementBoxReachingTheOutflowCarriesAUniformStream) {
  // A box whose downstream face is the domain's far field (as the background's): the points
  // where that face meets its overset faces are receptors, not boundary points (a review found
  // them read outside the block). The stream must pass unchanged.
  grid::Grid g;
  g.blocks.push_back(overset::testing::box_block("background", -4, 4, 41, -4, 4, 41, 0, 0.1, 2));
  g.blocks.push_back(overset::testing::box_block("box", 1, 4, 46, -1, 1, 31, 0, 0.1, 2));
  for (auto& b : g.blocks) {
    b.patches().clear();
    b.set_face(grid::Face::KMin, grid::BoundaryKind::Periodic, "thin");
    b.set_face(grid::Face::KMax, grid::BoundaryKind::Periodic, "thin");
  }
  for (auto f : {grid::Face::IMin, grid::Face::IMax, grid::Face::JMin, grid::Face::JMax})
    g.blocks[0].set_face(f, grid::BoundaryKind::FarField, "farfield");
  for (auto f : {grid::Face::IMin, grid::Face::JMin, grid::Face::JMax})
    g.blocks[1].set_face(f, grid::BoundaryKind::Overset, "overset");
  g.blocks[1].set_face(grid::Face::IMax, grid::BoundaryKind::FarField, "farfield");
  const Eigen::Vector3d u(1.0, 0.2, 0.0);
  BoundaryCondition far;
  far.patch = "farfield";
  far.kind = grid::BoundaryKind::FarField;
  far.velocity = [u](const Eigen::Vector3d&, double) { return u; };
  FlowSettings s;
  s.dt = 0.05;
  s.max_outer = 20;
  s.outer_tolerance = 1e-8;
  s.momentum.rtol = 1e-13;
  s.pressure.rtol = 1e-13;
  s.overset.priority = {0, 1};
  FlowSolver solver(g, {far}, s);
  solver.set_initial([u](const Eigen::Vector3d&, double) { return u; }, {}, 0.0);
  for (int k = 0; k < 3; ++k) solver.step();
  // the box's corner on the far field is a receptor
  const std::size_t corner = solver.layout().index(1, 45, 0, 0);
  EXPECT_EQ(solver.overset().role(corner), OversetRole::Interpolated);
  EXPECT_FALSE(solver.boundaries().is_boundary(corner));
  double du = 0.0;
  for (std::size_t q = 0; q < solver.layout().size(); ++q) {
    if (solver.overset().role(q) == OversetRole::Hole) continue;
    for (std::size_t c = 0; c < 3; ++c)
      du = std::max(du, std::abs(solver.velocity()[c][q] - u[static_cast<int>(c)]));
  }
  EXPECT_LT(du, 1e-10);
}

/// The manufactured solution started exactly on grid `g` (the cube first, then the boxes, of
/// the given overset priorities), u and p imposed on the cube's faces, converged tightly.
std::unique_ptr<FlowSolver> manufactured_solver(const grid::Grid& g, std::vector<int> priority,
                                                bool conservative) {
  const test::Manufactured mm;
  BoundaryCondition bc;
  bc.patch = "mms";
  bc.kind = grid::BoundaryKind::Inflow;
  bc.velocity = [mm](const Eigen::Vector3d& x, double t) { return mm.velocity(x, t); };
  bc.pressure = [mm](const Eigen::Vector3d& x, double t) { return mm.pressure(x, t); };
  bc.pressure_condition = PressureCondition::Dirichlet;
  FlowSettings s;
  s.nu = mm.nu;
  s.dt = 0.05;
  s.max_outer = 30;
  s.outer_tolerance = 1e-6;
  s.momentum.rtol = 1e-12;
  s.pressure.rtol = 1e-12;
  s.overset.priority = std::move(priority);
  s.overset.conservative = conservative;
  auto solver = std::make_unique<FlowSolver>(g, std::vector{bc}, s);
  solver->set_initial([mm](const Eigen::Vector3d& x, double t) { return mm.velocity(x, t); },
                      [mm](const Eigen::Vector3d& x, double t) { return mm.pressure(x, t); }, 0.0);
  solver->set_source_function([mm](const Eigen::Vector3d& x, double t) { return mm.source(x, t); });
  return solver;
}

TEST(OversetFlow, ConservativeCorrectionClosesTheInnerFringes) {
  // A non-uniform flow (the manufactured field at t = 0 as the start, a uniform inflow on the
  // faces): the interpolated fluxes through the cube's inner fringe do not balance by
  // themselves; with the correction the continuity equations see a balance to round-off.
  for (const bool conservative : {false, true}) {
    grid::Grid g;
    g.blocks.push_back(test::skewed_cube(13));
    g.blocks.push_back(test::rotated_box("box", 13, 0.5, {0.58, 0.52, 0.56}));
    const auto run = manufactured_solver(g, {0, 1}, conservative);
    FlowSolver& solver = *run;
    StepReport r;
    for (int k = 0; k < 2; ++k) r = solver.step();
    // the interpolation's own imbalance: second order, 1.3e-2 of the through-flow here
    EXPECT_GT(r.fringe_imbalance_uncorrected, 1e-3);
    if (conservative) {
      EXPECT_LT(r.fringe_imbalance, 1e-12);
    } else {
      EXPECT_EQ(r.fringe_imbalance, r.fringe_imbalance_uncorrected);
    }
    // before the last projection of a step converged to 1e-6: the fluxes the balance is
    // computed from satisfy continuity
    EXPECT_LT(r.continuity_residual, 1e-6);
    std::printf("conservative %d: fringe imbalance %.3e, uncorrected %.3e\n", conservative ? 1 : 0,
                r.fringe_imbalance, r.fringe_imbalance_uncorrected);
  }
}

TEST(OversetFlow, ConservativeCorrectionFindsOneRegionPerBody) {
  // Two boxes in the cube: the cube's inner fringe forms two closed surfaces, and each must
  // carry no net flux by itself (one correction for the cube's whole fringe balanced only their
  // sum, leaving each body's fringe with an imbalance: 4.4e-4 of the through-flow here,
  // measured once with that variant). The regions are what this checks; that the correction
  // closes each region it is given follows from its construction (and the reported imbalance
  // is computed the same way), so the imbalance check below only guards against regressions.
  grid::Grid g;
  g.blocks.push_back(test::skewed_cube(17));
  g.blocks.push_back(test::rotated_box("left", 11, 0.3, {0.28, 0.5, 0.5}));
  g.blocks.push_back(test::rotated_box("right", 11, 0.3, {0.74, 0.5, 0.5}));
  const auto run = manufactured_solver(g, {0, 1, 1}, true);
  FlowSolver& solver = *run;
  EXPECT_EQ(solver.fringe_regions(), 2);
  EXPECT_GT(solver.connectivity().blocks[0].fringe, 0u);
  StepReport r;
  for (int k = 0; k < 2; ++k) r = solver.step();
  EXPECT_GT(r.fringe_imbalance_uncorrected, 1e-4);
  EXPECT_LT(r.fringe_imbalance, 1e-12);
  std::printf("two boxes: %d regions, fringe imbalance %.3e, uncorrected %.3e\n",
              solver.fringe_regions(), r.fringe_imbalance, r.fringe_imbalance_uncorrected);
}

TEST(OversetFlow, BlocksJoinedByAnInterfaceDoNotDonateToEachOther) {
  // A stretched background cut into three sub-blocks along y, joined by point-matched
  // interfaces: they are one grid, and the points of their shared planes are the same points.
  // Searched against each other, the smaller cell across a cut would cover a shared-plane point
  // and make it a receptor of its own copy (measured: the momentum solve then diverged).
  grid::Grid g = cylinder_in_background();
  for (auto& y : g.blocks[0].coord(1)) y = 4.0 * std::sinh(1.5 * y / 4.0) / std::sinh(1.5);
  grid::Grid h = grid::split_block(g.blocks[0], {1, 3, 1});
  h.blocks.push_back(g.blocks[1]);
  FlowSettings s = towed_settings(6);
  s.overset.priority = {0, 0, 0, 1};
  s.moving_blocks = {3};
  FlowSolver solver(h, cylinder_conditions(), s);
  solver.set_initial({}, {}, 0.0);
  std::size_t across = 0;
  for (const auto& r : solver.connectivity().receptors)
    across += r.block != 3 && r.donor_block != 3;
  EXPECT_EQ(across, 0u);
  EXPECT_EQ(solver.overset().orphans(), 0u);
  for (int k = 0; k < 3; ++k) EXPECT_NO_THROW(solver.step());
}

TEST(OversetFlow, SetUpErrors) {
  grid::Grid g;
  g.blocks.push_back(test::skewed_cube(9));
  g.blocks.push_back(test::rotated_box("box", 9, 0.5, {0.58, 0.52, 0.56}));
  BoundaryCondition bc;
  bc.patch = "mms";
  bc.kind = grid::BoundaryKind::Inflow;
  FlowSettings s;
  s.overset.assembly.fringe_depth = 1;
  try {
    FlowSolver solver(g, std::vector{bc}, s);
    FAIL() << "a fringe depth of 1 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fringe depth 1"), std::string::npos) << e.what();
  }
  s.overset.assembly.fringe_depth = 2;
  s.scheme = ConvectionScheme::FourthOrderUpwindBiased;  // reaches 3 points upwind
  try {
    FlowSolver solver(g, std::vector{bc}, s);
    FAIL() << "upwind4 with a fringe depth of 2 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fringe_depth = 3"), std::string::npos) << e.what();
  }
  s.scheme = ConvectionScheme::SecondOrderUpwind;
  s.overset.priority = {0, 1, 2};
  EXPECT_THROW(FlowSolver(g, std::vector{bc}, s), Error);
  // a block moving relative to the others may carry only walls and overset boundaries
  s.overset.priority = {1, 0};
  s.motion.velocity = {1.0, 0.0, 0.0};
  s.moving_blocks = {0};
  try {
    FlowSolver solver(g, std::vector{bc}, s);
    FAIL() << "a moving block with an inflow was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("only walls and overset"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace carena::flow
