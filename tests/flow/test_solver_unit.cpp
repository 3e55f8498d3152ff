// Unit tests of the flow solver on problems with exact discrete solutions.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "flow/box_grid.hpp"
#include "flow/flow_solver.hpp"
#include "flow/linear_solver.hpp"
#include "flow/projection.hpp"
#include "flow/scalar_transport.hpp"
#include "flow/sparse_rows.hpp"
#include "grid/split.hpp"
#include "mms_solution.hpp"
#include "multiblock_grids.hpp"
#include "projection_check.hpp"

namespace carena::flow {
namespace {

/// A channel between walls at y = 0 and 1 (patch "wall"), periodic in x and z, named "channel".
grid::Block channel(const std::array<int, 3>& points) {
  BoxSpec spec;
  spec.points = points;
  auto block = make_box(spec);
  block.set_name("channel");
  block.patches().clear();
  block.set_face(grid::Face::IMin, grid::BoundaryKind::Periodic, "px");
  block.set_face(grid::Face::IMax, grid::BoundaryKind::Periodic, "px");
  block.set_face(grid::Face::JMin, grid::BoundaryKind::Wall, "wall");
  block.set_face(grid::Face::JMax, grid::BoundaryKind::Wall, "wall");
  block.set_face(grid::Face::KMin, grid::BoundaryKind::Periodic, "pz");
  block.set_face(grid::Face::KMax, grid::BoundaryKind::Periodic, "pz");
  return block;
}

BoundaryCondition channel_walls() {
  BoundaryCondition wall;
  wall.patch = "wall";
  return wall;
}

FlowSettings channel_settings() {
  FlowSettings s;
  s.nu = 0.5;
  s.dt = 0.5;
  return s;
}

// Plane Poiseuille flow driven by a uniform momentum source G between walls at y = 0 and 1,
// periodic in x and z: u = G y (1 - y) / (2 nu). Second-order differences are exact for the
// parabola on a uniform grid, so the steady state matches to solver tolerance.
// A solve that reaches max_iterations short of its tolerance returns its iterate marked
// unconverged and is counted (and logged); with room to converge it is not.
TEST(LinearSolverLimits, AStopAtTheIterationLimitIsCountedAndMarkedUnconverged) {
  const std::size_t n = 60;
  SparseRows a(n);
  for (std::size_t r = 0; r < n; ++r) {
    a.begin_row(r);
    if (r == 0 || r + 1 == n) {
      a.add(static_cast<long>(r), 1.0);
      continue;
    }
    a.add(static_cast<long>(r) - 1, -1.0);
    a.add(static_cast<long>(r), 2.0);
    a.add(static_cast<long>(r) + 1, -1.0);
  }
  a.finish();
  std::vector<double> b(n, 1.0);
  for (const int limit : {2, 500}) {
    LinearSolverSettings s;
    s.ksp = "gmres";
    s.pc = "jacobi";
    s.rtol = 1e-12;
    s.max_iterations = limit;
    LinearSolver solver("limits", s);
    solver.set_matrix(a);
    std::vector<double> x(n, 0.0);
    const LinearSolveResult r = solver.solve(b, x);
    EXPECT_EQ(r.converged, limit == 500) << limit;
    EXPECT_EQ(solver.unconverged(), limit == 500 ? 0 : 1) << limit;
    if (limit == 2) {
      EXPECT_EQ(r.iterations, 2);
    }
  }
}

// The initial residual a solve reports (FlowSolver takes the momentum residual from it instead
// of a product of its own) is ||b - A x0||_2 of the initial guess, for BiCGStab and GMRES as
// set up (right-preconditioned, testing the unpreconditioned norm), also where it is exactly
// zero (GMRES returns at once, untested); a non-finite one ends in the solve's divergence, as
// before; a Krylov method that tests another norm (CG,
// preconditioned from the left) reports none.
TEST(LinearSolverLimits, TheInitialResidualIsTheTrueOneOfTheGuess) {
  const std::size_t n = 40;
  SparseRows a(n);
  for (std::size_t r = 0; r < n; ++r) {
    a.begin_row(r);
    if (r > 0) a.add(static_cast<long>(r) - 1, -1.0);
    a.add(static_cast<long>(r), 3.0 + 0.1 * static_cast<double>(r));
    if (r + 1 < n) a.add(static_cast<long>(r) + 1, -1.5);  // not symmetric
  }
  a.finish();
  std::vector<double> b(n), guess(n);
  for (std::size_t r = 0; r < n; ++r) {
    b[r] = std::sin(0.3 * static_cast<double>(r));
    guess[r] = 0.2 * std::cos(0.7 * static_cast<double>(r));
  }
  const auto true_residual = [&](const std::vector<double>& x) {
    std::vector<double> ax;
    a.multiply(x, ax);
    double s = 0.0;
    for (std::size_t r = 0; r < n; ++r) s += (ax[r] - b[r]) * (ax[r] - b[r]);
    return std::sqrt(s);
  };
  const double expected = true_residual(guess);
  ASSERT_GT(expected, 0.1);
  for (const char* method : {"bcgs", "gmres"}) {
    LinearSolverSettings s;
    s.ksp = method;
    s.pc = "jacobi";
    s.rtol = 1e-10;
    LinearSolver solver("initial", s);
    solver.set_matrix(a);
    EXPECT_TRUE(solver.measures_initial_residual()) << method;
    std::vector<double> x = guess;
    const LinearSolveResult r = solver.solve(b, x);
    EXPECT_TRUE(r.converged) << method;
    EXPECT_GT(r.iterations, 1) << method;
    EXPECT_NEAR(r.initial_residual, expected, 1e-13 * expected) << method;
    // a non-finite residual skips the test too (after a solve of several iterations, whose
    // count BiCGStab leaves standing then): the solve's divergence is what is thrown
    std::vector<double> bad = b, y = guess;
    bad[n / 2] = std::nan("");
    EXPECT_THROW(solver.solve(bad, y), LinearSolveError) << method;
    // a zero residual, exactly: GMRES returns on entry without calling the test
    std::vector<double> zero(n, 0.0), x0(n, 0.0);
    const LinearSolveResult none = solver.solve(zero, x0);
    EXPECT_EQ(none.iterations, 0) << method;
    EXPECT_EQ(none.initial_residual, 0.0) << method;
  }
  LinearSolverSettings s;
  s.ksp = "cg";
  s.pc = "jacobi";
  s.max_iterations = 5;
  LinearSolver solver("initial", s);
  solver.set_matrix(a);
  EXPECT_FALSE(solver.measures_initial_residual());
  std::vector<double> x = guess;
  EXPECT_EQ(solver.solve(b, x).initial_residual, -1.0);
}

// A kept preconditioner (LinearSolver::set_matrix's keep_preconditioner, the momentum
// equations' lag_preconditioner) is the one of the earlier matrix, and the solve still meets its
// tolerance with the new matrix. ILU(0) of a tridiagonal matrix is its exact LU, so BiCGStab
// with the preconditioner of its own matrix converges in one iteration; with the kept
// preconditioner of another (a diagonal 1.5 times as large) it takes more.
TEST(LinearSolverLimits, AKeptPreconditionerIsTheEarlierOneAndTheSolveStillConverges) {
  const std::size_t n = 50;
  const auto tridiagonal = [n](double diagonal, double lower = -1.0, double upper = -0.7) {
    SparseRows a(n);
    for (std::size_t r = 0; r < n; ++r) {
      a.begin_row(r);
      if (r > 0) a.add(static_cast<long>(r) - 1, lower);
      a.add(static_cast<long>(r), diagonal + 0.05 * static_cast<double>(r));
      if (r + 1 < n) a.add(static_cast<long>(r) + 1, upper);  // not symmetric
    }
    a.finish();
    return a;
  };
  const SparseRows a1 = tridiagonal(2.5), a2 = tridiagonal(3.75);
  std::vector<double> b(n);
  for (std::size_t r = 0; r < n; ++r) b[r] = std::sin(0.4 * static_cast<double>(r)) + 0.3;
  const auto residual = [&](const SparseRows& a, const std::vector<double>& x) {
    std::vector<double> ax;
    a.multiply(x, ax);
    double r2 = 0.0, b2 = 0.0;
    for (std::size_t q = 0; q < n; ++q) {
      r2 += (ax[q] - b[q]) * (ax[q] - b[q]);
      b2 += b[q] * b[q];
    }
    return std::sqrt(r2 / b2);
  };
  // ILU directly, and inside block Jacobi (the momentum solver's default): one block here
  const auto settings = [](const char* pc) {
    LinearSolverSettings s;
    s.ksp = "bcgs";
    s.pc = pc;
    s.rtol = 1e-10;
    return s;
  };
  for (const char* pc : {"ilu", "bjacobi"}) {
    for (const bool keep : {false, true}) {
      SCOPED_TRACE(pc);
      LinearSolver solver("kept", settings(pc));
      solver.set_matrix(a1, keep);  // the first matrix builds one either way
      std::vector<double> x(n, 0.0);
      EXPECT_EQ(solver.solve(b, x).iterations, 1) << keep;
      solver.set_matrix(a2, keep);
      std::fill(x.begin(), x.end(), 0.0);
      const LinearSolveResult r = solver.solve(b, x);
      EXPECT_TRUE(r.converged) << keep;
      EXPECT_LT(residual(a2, x), 1e-9) << keep;
      if (keep) {
        EXPECT_GT(r.iterations, 1);
      } else {
        EXPECT_EQ(r.iterations, 1);
      }
      // and back: a matrix set without keeping builds its own again
      solver.set_matrix(a1, false);
      std::fill(x.begin(), x.end(), 0.0);
      EXPECT_EQ(solver.solve(b, x).iterations, 1) << keep;
      EXPECT_EQ(solver.rebuilt(), 0) << keep;
    }
  }
  // A kept preconditioner that no longer serves (another matrix altogether) gets 2 x 1 + 5
  // iterations, the most a solve took with its own factors being 1 (a solve of a zero
  // right-hand side after it, 0 iterations, does not lower that); then it is built for the
  // matrix, and the solve converges in one more, its iterations counting both tries.
  const SparseRows a3 = tridiagonal(1.2, 0.9, -1.1);
  for (const char* pc : {"ilu", "bjacobi"}) {
    SCOPED_TRACE(pc);
    LinearSolver solver("rebuilt", settings(pc));
    solver.set_matrix(a1);
    std::vector<double> x(n, 0.0), zero(n, 0.0), none(n, 0.0);
    ASSERT_EQ(solver.solve(b, x).iterations, 1);
    ASSERT_EQ(solver.solve(zero, none).iterations, 0);
    solver.set_matrix(a3, true);
    std::fill(x.begin(), x.end(), 0.0);
    const LinearSolveResult r = solver.solve(b, x);
    EXPECT_TRUE(r.converged);
    EXPECT_LT(residual(a3, x), 1e-9);
    EXPECT_EQ(solver.rebuilt(), 1);
    EXPECT_EQ(r.iterations, 7 + 1);
    // the rebuilt one is the matrix's own: kept again for the same matrix, one iteration
    solver.set_matrix(a3, true);
    std::fill(x.begin(), x.end(), 0.0);
    EXPECT_EQ(solver.solve(b, x).iterations, 1);
    EXPECT_EQ(solver.rebuilt(), 1);
    // after reset() the next matrix builds its own, kept or not
    solver.reset();
    solver.set_matrix(a1, true);
    std::fill(x.begin(), x.end(), 0.0);
    EXPECT_EQ(solver.solve(b, x).iterations, 1);
  }
}

/// The 7-point Laplacian on n^3 points with identity rows on the boundary.
SparseRows cube_laplacian(int n) {
  const auto at = [n](int i, int j, int k) {
    return static_cast<long>(i) + static_cast<long>(n) * (j + static_cast<long>(n) * k);
  };
  SparseRows a(static_cast<std::size_t>(n) * static_cast<std::size_t>(n) *
               static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        a.begin_row(static_cast<std::size_t>(at(i, j, k)));
        if (i == 0 || j == 0 || k == 0 || i == n - 1 || j == n - 1 || k == n - 1) {
          a.add(at(i, j, k), 1.0);
          continue;
        }
        a.add(at(i, j, k), 6.0);
        for (const long m : {at(i - 1, j, k), at(i + 1, j, k), at(i, j - 1, k), at(i, j + 1, k),
                             at(i, j, k - 1), at(i, j, k + 1)}) {
          a.add(m, -1.0);
        }
      }
    }
  }
  a.finish();
  return a;
}

/// The final residual norm of a solve of a x = 1 from 0 (a fingerprint of the preconditioner:
/// the same settings give it to the last bit, any other V-cycle another value).
double amg_residual(const SparseRows& a, const LinearSolverSettings& s) {
  LinearSolver solver("pressure", s);
  solver.set_matrix(a);
  std::vector<double> b(a.rows(), 1.0), x(a.rows(), 0.0);
  const LinearSolveResult r = solver.solve(b, x);
  EXPECT_TRUE(r.converged);
  return r.residual;
}

/// amg_residual with PETSc options set by hand for it (as a user's PETSC_OPTIONS would be).
double amg_residual_with_options(const SparseRows& a, const LinearSolverSettings& s,
                                 const std::vector<std::pair<std::string, std::string>>& options) {
  for (const auto& [key, value] : options) {
    PetscOptionsSetValue(nullptr, ("-pressure_pc_hypre_boomeramg_" + key).c_str(), value.c_str());
  }
  const double r = amg_residual(a, s);
  for (const auto& [key, value] : options) {
    PetscOptionsClearValue(nullptr, ("-pressure_pc_hypre_boomeramg_" + key).c_str());
  }
  return r;
}

// The BoomerAMG choices of a solver's settings reach hypre as the PETSc options they name (the
// solve of a 3D Laplacian ends on the residual those options give by hand, to the bit, and on
// another one without them), options a user gives win over them, and they stay that solver's
// own (a solver with the defaults set up after it ends on the defaults' residual again). "auto"
// resolves by the rows the system has.
TEST(LinearSolverAmg, TheChoicesReachBoomerAmgAndStayTheSolversOwn) {
  const SparseRows a = cube_laplacian(24);
  LinearSolverSettings plain;
  plain.ksp = "gmres";
  plain.pc = "hypre";
  plain.rtol = 1e-8;
  LinearSolverSettings tuned = plain;
  tuned.amg_coarsening = "HMIS";
  tuned.amg_interpolation = "ext+i";
  tuned.amg_max_interpolation = 4;
  tuned.amg_aggressive_levels = 1;
  tuned.amg_aggressive_paths = 2;
  tuned.amg_smoother = "one-way";
  tuned.amg_relaxation_order = "lexicographic";
  const double defaults = amg_residual(a, plain);
  const double chosen = amg_residual(a, tuned);
  EXPECT_NE(chosen, defaults);
  EXPECT_EQ(amg_residual(a, plain), defaults);
  const std::vector<std::pair<std::string, std::string>> by_hand = {
      {"coarsen_type", "HMIS"},
      {"interp_type", "ext+i"},
      {"P_max", "4"},
      {"agg_nl", "1"},
      {"agg_num_paths", "2"},
      {"relax_type_down", "SOR/Jacobi"},
      {"relax_type_up", "backward-SOR/Jacobi"},
      {"no_CF", "true"}};
  EXPECT_EQ(amg_residual_with_options(a, plain, by_hand), chosen);
  // each option of the set counts (leaving any one out changes the solve), so each one reaches
  // hypre under its name: the smoother's down and up sweeps and the aggressive paths included
  for (std::size_t k = 0; k < by_hand.size(); ++k) {
    auto fewer = by_hand;
    fewer.erase(fewer.begin() + static_cast<long>(k));
    EXPECT_NE(amg_residual_with_options(a, plain, fewer), chosen) << by_hand[k].first;
  }
  // a user's option wins over the settings' (relax_type_all over both smoother directions)
  const double user = amg_residual_with_options(a, plain, {{"P_max", "2"}});
  EXPECT_NE(user, defaults);
  auto by_hand_with_user = by_hand;
  for (auto& [key, value] : by_hand_with_user) {
    if (key == "P_max") value = "2";
  }
  EXPECT_EQ(amg_residual_with_options(a, tuned, {{"P_max", "2"}}),
            amg_residual_with_options(a, plain, by_hand_with_user));
  LinearSolverSettings one_way = plain;
  one_way.amg_smoother = "one-way";
  EXPECT_EQ(amg_residual_with_options(a, one_way, {{"relax_type_all", "symmetric-SOR/Jacobi"}}),
            defaults);
  LinearSolverSettings symmetric = plain;
  symmetric.amg_smoother = "symmetric";  // PETSc's default, named
  EXPECT_EQ(amg_residual(a, symmetric), defaults);
  LinearSolverSettings lexicographic = plain;
  lexicographic.amg_relaxation_order = "lexicographic";
  EXPECT_EQ(amg_residual_with_options(a, lexicographic, {{"no_CF", "false"}}), defaults);
  LinearSolverSettings cf = plain;
  cf.amg_relaxation_order = "cf";  // PETSc's default, named
  EXPECT_EQ(amg_residual(a, cf), defaults);

  LinearSolverSettings automatic = tuned;
  automatic.amg_max_interpolation = -1;
  automatic.amg_aggressive_levels = -1;
  automatic.amg_smoother = "auto";
  automatic.amg_relaxation_order = "auto";
  const LinearSolverSettings regular = with_amg_choices(automatic, false);
  EXPECT_EQ(regular.amg_max_interpolation, 4);
  EXPECT_EQ(regular.amg_aggressive_levels, 1);
  EXPECT_EQ(regular.amg_smoother, "one-way");
  EXPECT_EQ(regular.amg_relaxation_order, "lexicographic");
  const LinearSolverSettings flat = with_amg_choices(automatic, false, true);
  EXPECT_EQ(flat.amg_max_interpolation, 4);
  EXPECT_EQ(flat.amg_aggressive_levels, 0);
  EXPECT_EQ(flat.amg_smoother, "one-way");
  EXPECT_EQ(flat.amg_relaxation_order, "cf");
  const LinearSolverSettings overset = with_amg_choices(automatic, true);
  EXPECT_EQ(overset.amg_max_interpolation, 0);
  EXPECT_EQ(overset.amg_aggressive_levels, 0);
  EXPECT_EQ(overset.amg_smoother, "symmetric");
  EXPECT_EQ(overset.amg_relaxation_order, "cf");
  const LinearSolverSettings kept = with_amg_choices(tuned, true);  // chosen ones stay
  EXPECT_EQ(kept.amg_max_interpolation, 4);
  EXPECT_EQ(kept.amg_aggressive_levels, 1);
  EXPECT_EQ(kept.amg_smoother, "one-way");
  EXPECT_EQ(kept.amg_relaxation_order, "lexicographic");

  // unresolved or unknown choices are errors that name them
  struct Bad {
    int max_interpolation, levels;
    const char* smoother;
    const char* order;
    const char* named;
  };
  for (const Bad& b :
       {Bad{-1, 1, "one-way", "cf", "amg_max_interpolation"},
        Bad{4, -1, "one-way", "cf", "amg_aggressive_levels"},
        Bad{4, 1, "auto", "cf", "amg_smoother"}, Bad{4, 1, "forward", "cf", "amg_smoother"},
        Bad{4, 1, "one-way", "auto", "amg_relaxation_order"},
        Bad{4, 1, "one-way", "red-black", "amg_relaxation_order"}}) {
    LinearSolverSettings bad = tuned;
    bad.amg_max_interpolation = b.max_interpolation;
    bad.amg_aggressive_levels = b.levels;
    bad.amg_smoother = b.smoother;
    bad.amg_relaxation_order = b.order;
    try {
      LinearSolver solver("pressure", bad);
      ADD_FAILURE() << b.named << ": no error";
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(b.named), std::string::npos) << what;
    }
  }
}

TEST(FlowSolver, PoiseuilleFromMomentumSourceIsExact) {
  const grid::Block block = channel({6, 17, 2});
  const BoundaryCondition wall = channel_walls();
  FlowSettings s = channel_settings();
  s.max_outer = 5;
  FlowSolver solver(block, {wall}, s);
  solver.set_initial({}, {}, 0.0);
  const double g = 2.0;
  for (auto& v : solver.source()[0]) v = g;
  for (int i = 0; i < 60; ++i) solver.step();
  double err = 0.0;
  for (std::size_t q = 0; q < solver.layout().size(); ++q) {
    const double y = solver.geometry().point(q).y();
    err = std::max(err, std::abs(solver.velocity()[0][q] - g * y * (1.0 - y) / (2.0 * s.nu)));
    EXPECT_NEAR(solver.velocity()[1][q], 0.0, 1e-10);
  }
  EXPECT_LT(err, 1e-8);
}

// An eddy viscosity that is uniform adds exactly what a larger molecular viscosity adds (the
// Poiseuille channel, nu = 0.5 against nu = 0.3 plus nu_t = 0.2, to round-off): the per-point
// viscosity reaches the implicit viscous term. This cannot see the explicit part of the
// effective-viscosity stress, which is zero for a uniform nu_t; FlowMms.
// SpaceOrderWithVariableViscosity checks that. An eddy-viscosity field of the wrong size is an
// error naming both sizes.
TEST(FlowSolver, UniformEddyViscosityActsAsMolecularViscosity) {
  const grid::Block block = channel({6, 17, 2});
  const BoundaryCondition wall = channel_walls();
  FlowSettings s = channel_settings();
  s.max_outer = 5;
  FlowSolver molecular(block, {wall}, s);
  s.nu = 0.3;
  FlowSolver eddy(block, {wall}, s);
  eddy.set_eddy_viscosity(std::vector<double>(eddy.layout().size(), 0.2));
  for (FlowSolver* f : {&molecular, &eddy}) {
    f->set_initial({}, {}, 0.0);
    for (auto& v : f->source()[0]) v = 2.0;
    for (int i = 0; i < 10; ++i) f->step();
  }
  for (std::size_t q = 0; q < molecular.layout().size(); ++q) {
    EXPECT_NEAR(eddy.velocity()[0][q], molecular.velocity()[0][q], 1e-12);
    EXPECT_NEAR(eddy.viscosity()[q], 0.5, 1e-15);
  }
  try {
    eddy.set_eddy_viscosity(std::vector<double>(3, 0.0));
    FAIL() << "no error for an eddy viscosity of the wrong size";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("3 values for"), std::string::npos) << e.what();
  }
}

// The scalar transport equation keeps a constant exactly: a value condition equal to it on
// some faces, a zero gradient on the others, any velocity and diffusivity and no sources (the
// skewed cube, where the cross-diffusion terms are all present; the constant is 3 to 1e-12).
// A flow patch without a condition for the scalar is an error that names both.
TEST(ScalarTransport, ConstantIsKeptAndMissingConditionsAreNamed) {
  const test::Manufactured m;
  grid::Block block = test::skewed_cube(9);
  block.patches().clear();
  for (int f = 0; f < 6; ++f) {
    block.set_face(static_cast<grid::Face>(f), grid::BoundaryKind::Inflow, f < 2 ? "x" : "other");
  }
  const Layout lay(block);
  const Geometry geo(block, lay);
  BoundaryCondition x, other;
  x.patch = "x";
  x.kind = grid::BoundaryKind::Inflow;
  other.patch = "other";
  other.kind = grid::BoundaryKind::Inflow;
  const BoundaryMap bcs(block, geo, {x, other});
  ScalarBoundary fixed, free;
  fixed.patch = "x";
  fixed.value = [](const Eigen::Vector3d&, double) { return 3.0; };
  free.patch = "other";
  free.kind = ScalarBoundary::Kind::ZeroGradient;
  LinearSolverSettings ls;
  ls.rtol = 1e-14;
  ScalarTransport phi("phi", geo, bcs, {fixed, free}, ls);
  phi.set([](const Eigen::Vector3d&, double) { return 3.0; }, 0.0);
  const auto contra = test::contravariant(geo, m, 0.0);
  std::vector<double> gamma(lay.size());
  for (std::size_t q = 0; q < lay.size(); ++q) gamma[q] = 0.01 + 0.01 * geo.point(q).x();
  ScalarStep step;
  step.dt = 0.1;
  step.contravariant = &contra;
  step.diffusivity = &gamma;
  for (int k = 0; k < 3; ++k) {
    phi.advance();
    phi.solve(step);
  }
  for (double v : phi.value()) EXPECT_NEAR(v, 3.0, 1e-12);
  try {
    const ScalarTransport missing("k", geo, bcs, {fixed}, ls);
    FAIL() << "no error for a patch without a condition";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("scalar 'k'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'other'"), std::string::npos) << msg;
  }
}

// A stage's reported residual joins the convergence test of the outer iterations: one that
// stays above the tolerance holds every step to max_outer, one that reports 0 leaves the count
// the momentum residual alone gives.
// A run stopped at t_end = 1 and continued to 2 takes the same steps, to the last bit, as the
// run to 2: the rest before the stop is 2 dt less the round-off of adding up the steps (about
// 1e-16), which must not be split into two equal steps of 0.04999999999999993 where the longer
// run takes 0.05 (the 2-rank resumed cavity's residuals differed in their tenth digit).
TEST(FlowSolver, ARunStoppedAtItsEndAndContinuedTakesTheSameSteps) {
  const grid::Block block = channel({6, 9, 2});
  FlowSettings s = channel_settings();
  s.dt = 0.05;
  s.max_outer = 2;
  const auto times = [&](const std::vector<double>& ends) {
    FlowSolver f(block, {channel_walls()}, s);
    f.set_initial({}, {}, 0.0);
    std::vector<double> t;
    for (double end : ends) {
      while (f.time() < end * (1.0 - 1e-12)) t.push_back(f.step(end - f.time()).time);
    }
    return t;
  };
  const std::vector<double> whole = times({2.0}), stopped = times({1.0, 2.0});
  ASSERT_EQ(whole.size(), 40U);
  ASSERT_EQ(stopped.size(), whole.size());
  for (std::size_t k = 0; k < whole.size(); ++k)
    EXPECT_EQ(stopped[k], whole[k]) << "step " << k + 1;
  EXPECT_NEAR(whole.back(), 2.0, 1e-12);  // the sum of the steps: the end to round-off
}

TEST(FlowSolver, ReportedResidualsHoldTheOuterIterations) {
  const grid::Block block = channel({6, 17, 2});
  FlowSettings s = channel_settings();
  s.max_outer = 7;
  std::array<int, 3> outer{};
  for (int variant = 0; variant < 3; ++variant) {
    FlowSolver f(block, {channel_walls()}, s);
    f.set_initial({}, {}, 0.0);
    for (auto& v : f.source()[0]) v = 2.0;
    if (variant > 0) {
      const double reported = variant == 1 ? 0.0 : 1.0;
      f.stages().add("other", [&f, reported] { f.report_residual(reported); });
    }
    for (int i = 0; i < 3; ++i) outer[static_cast<std::size_t>(variant)] = f.step().outer;
  }
  EXPECT_LT(outer[0], s.max_outer);
  EXPECT_EQ(outer[1], outer[0]);
  EXPECT_EQ(outer[2], s.max_outer);
}

// linear_solve_counts() sums the momentum solvers' and the pressure solver's counts (summary.json
// reports them): none at the channel's settings; a momentum or a pressure solver held to one
// iteration at rtol 1e-14 stops short in both outer iterations of every step, and each shows
// in the sum. The momentum solves of a step's second outer iteration keep the first one's
// factors (lag_preconditioner), fall short in that one iteration and are rebuilt: once a step
// where the three components share one matrix (solved together, SharedMatrixSolver: one
// rebuild for the three), once a step for each where a symmetry plane gives every component
// its own (a source in all three makes every solve a real one).
TEST(FlowSolver, LinearSolveCountsHoldTheMomentumAndThePressureSolves) {
  const auto counts = [](int momentum_limit, int pressure_limit, bool symmetry) {
    grid::Block block = channel({6, 17, 2});
    std::vector<BoundaryCondition> conditions{channel_walls()};
    if (symmetry) {
      block.set_face(grid::Face::JMax, grid::BoundaryKind::Symmetry, "mid");
      BoundaryCondition mid;
      mid.patch = "mid";
      mid.kind = grid::BoundaryKind::Symmetry;
      conditions.push_back(mid);
    }
    FlowSettings s = channel_settings();
    s.max_outer = 2;
    if (momentum_limit > 0) {
      s.momentum.rtol = 1e-14;
      s.momentum.max_iterations = momentum_limit;
    }
    if (pressure_limit > 0) {
      s.pressure.rtol = 1e-14;
      s.pressure.rtol_intermediate = 0.0;
      s.pressure.max_iterations = pressure_limit;
    }
    FlowSolver f(block, conditions, s);
    f.set_initial({}, {}, 0.0);
    for (std::size_t c = 0; c < 3; ++c) {
      for (auto& v : f.source()[c]) v = symmetry || c == 0 ? 2.0 : 0.0;
    }
    for (int i = 0; i < 3; ++i) (void)f.step();
    return f.linear_solve_counts();
  };
  const LinearSolveCounts plain = counts(0, 0, false);
  EXPECT_EQ(plain.unconverged, 0);
  EXPECT_EQ(plain.rebuilt, 0);
  EXPECT_EQ(plain.breakdowns, 0);
  const LinearSolveCounts momentum = counts(1, 0, false);
  EXPECT_GE(momentum.unconverged, 6);  // the x component's, in both outer iterations
  EXPECT_EQ(momentum.rebuilt, 3);
  EXPECT_EQ(momentum.breakdowns, 0);
  const LinearSolveCounts own = counts(1, 0, true);
  EXPECT_GE(own.unconverged, 18);  // every component's, in both outer iterations
  EXPECT_EQ(own.rebuilt, 9);
  EXPECT_EQ(own.breakdowns, 0);
  // (the channel's x-driven flow leaves the pressure at round-off; the y source needs one)
  const LinearSolveCounts pressure = counts(0, 1, true);
  EXPECT_GE(pressure.unconverged, 6);  // both pressure solves of every step
  EXPECT_EQ(pressure.breakdowns, 0);
}

// Diverging runs stop with the step, block and point: a NaN planted in the initial field is
// found where it is, and a speed above flow.velocity_limit names the fastest point.
TEST(FlowSolver, DivergenceNamesStepBlockAndPoint) {
  const grid::Block block = channel({8, 9, 2});
  const BoundaryCondition wall = channel_walls();
  FlowSettings s = channel_settings();
  s.max_outer = 3;
  const Eigen::Vector3d bad = block.point(3, 4, 0);
  {
    FlowSolver solver(block, {wall}, s);
    solver.set_initial(
        [&](const Eigen::Vector3d& x, double) {
          return (x - bad).norm() < 1e-12 ? Eigen::Vector3d(std::nan(""), 0.0, 0.0)
                                          : Eigen::Vector3d::Zero();
        },
        {}, 0.0);
    try {
      solver.step();
      FAIL() << "no error for a NaN in the initial field";
    } catch (const NumericalError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("step 1"), std::string::npos) << m;
      EXPECT_NE(m.find("block 'channel'"), std::string::npos) << m;
      EXPECT_NE(m.find("(i, j, k) = (3, 4, 0)"), std::string::npos) << m;
      EXPECT_NE(m.find("velocity component x is nan"), std::string::npos) << m;
    }
  }
  {
    // Poiseuille forcing toward u_max = g / (8 nu) = 1 m/s with a 0.2 m/s limit: the run stops
    // at the channel's centre line (j = 4 of 0..8), the fastest point.
    s.velocity_limit = 0.2;
    FlowSolver solver(block, {wall}, s);
    solver.set_initial({}, {}, 0.0);
    for (auto& v : solver.source()[0]) v = 4.0;
    try {
      for (int n = 0; n < 50; ++n) solver.step();
      FAIL() << "no error above the velocity limit";
    } catch (const NumericalError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("exceeds flow.velocity_limit"), std::string::npos) << m;
      EXPECT_NE(m.find(", 4, 0)"), std::string::npos) << m;
    }
  }
}

// The Neumann pressure condition on the skewed, stretched cube, where no grid line meets the
// boundary at a right angle: with the exact pressure inside, the boundary values that
// apply_pressure_boundaries() gives for the exact n . grad p differ from the exact pressure by
// the one-sided difference's truncation error, O(h^3) (third order; the largest error is where
// the tangential differences turn one-sided at the edges). Before the tangential terms were
// there (the condition was dp/dxi = 0 along the grid line) the error was O(h), first order.
TEST(FlowSolver, NeumannPressureIsThirdOrderAtObliqueBoundaries) {
  const test::Manufactured m;
  const double t = 0.3;
  std::vector<double> err;
  const std::vector<int> sizes{9, 17, 33};
  for (int n : sizes) {
    const grid::Block block = test::skewed_cube(n);
    const Layout lay(block);
    const Geometry geo(block, lay);
    BoundaryCondition bc;
    bc.patch = "mms";
    bc.kind = grid::BoundaryKind::Inflow;
    bc.pressure_gradient = [&m](const Eigen::Vector3d& x, const Eigen::Vector3d& normal,
                                double time) { return normal.dot(m.pressure_gradient(x, time)); };
    const BoundaryMap bcs(block, geo, {bc});
    Projection proj(geo, bcs, LinearSolverSettings{});
    std::vector<double> p(lay.size());
    for (std::size_t q = 0; q < lay.size(); ++q) {
      p[q] = bcs.is_boundary(q) ? 0.0 : m.pressure(geo.point(q), t);
    }
    // The tangential differences come from the lines inside, except at edges and corners, whose
    // inner lines lie on the neighbouring faces: there repeated passes settle them.
    for (int pass = 0; pass < 20; ++pass) proj.apply_pressure_boundaries(p, t);
    double e = 0.0;
    for (const auto& bp : bcs.points()) {
      e = std::max(e, std::abs(p[bp.node] - m.pressure(geo.point(bp.node), t)));
    }
    err.push_back(e);
  }
  for (std::size_t g = 1; g < err.size(); ++g) {
    const double order = std::log2(err[g - 1] / err[g]);
    std::printf("n %d -> %d: boundary pressure error %.3e -> %.3e, order %.2f\n", sizes[g - 1],
                sizes[g], err[g - 1], err[g], order);
    EXPECT_GE(order, 2.8);
  }
}

// A closed domain whose boundaries all impose the velocity (no pressure level fixed): the
// continuity equations are compatible only if the imposed boundary fluxes balance, and a
// manufactured velocity on the skewed cube balances only to its discretization error. The
// projection spreads that imbalance over the volume (each cell's share weighted by J), so no
// cell is left with it: after one projection each continuity residual is its share, to the
// linear solver's tolerance. Held at the pinned point instead, one cell took all of it and the
// velocity error grew under refinement (the Neumann-faces study of test_mms.cpp measured
// velocity Linf orders -0.3 and -0.2 on 13 -> 17 -> 21).
// The p' system with the boundary points' rows taken out (Projection::eliminate_boundary_rows:
// a Neumann point follows its inward neighbour, through the edges and corners, a Dirichlet
// point's p' is 0, and the columns that referenced them, the skewed grid's cross-derivative
// terms among them, move to the points they follow; their p' is set back after the solve) gives
// the correction of the full system. On the skewed cube, one block and two (the second turned:
// copies where they meet), with an imposed-pressure face and without one (the pinned level).
// Measured 2026-12-24: differences below 4e-12 of the change the correction makes; with the
// boundary values not set back after the solve, 1 to 4.
TEST(Projection, TheBoundaryRowsTakenOutGiveTheCorrectionOfTheFullSystem) {
  const test::Manufactured m;
  for (const bool two_blocks : {false, true}) {
    for (const bool dirichlet : {true, false}) {
      const grid::Block cube = test::skewed_cube_with_outlet(9);
      const grid::Grid g = two_blocks ? test::turn_block(grid::split_block(cube, {2, 1, 1}), 1)
                                      : grid::single_block_grid(cube);
      const Layout lay(g);
      const Geometry geo(g, lay);
      const BoundaryMap bcs(g, geo, test::projection_conditions(m, dirichlet));
      const auto d = test::eliminated_against_full_system(geo, bcs);
      std::printf("%s, %s: differences %.2e (velocity), %.2e (p) of the correction\n",
                  two_blocks ? "2 blocks" : "1 block",
                  dirichlet ? "an imposed-pressure face" : "Neumann faces only", d[0], d[1]);
      EXPECT_LT(d[0], 1e-9) << two_blocks << dirichlet;
      EXPECT_LT(d[1], 1e-9) << two_blocks << dirichlet;
    }
  }
}

TEST(FlowSolver, ClosedDomainImbalanceIsSpreadOverTheVolume) {
  const test::Manufactured m;
  const double t = 0.3, a = 0.01;
  const grid::Block block = test::skewed_cube(11);
  const Layout lay(block);
  const Geometry geo(block, lay);
  BoundaryCondition bc;
  bc.patch = "mms";
  bc.kind = grid::BoundaryKind::Inflow;
  const BoundaryMap bcs(block, geo, {bc});
  LinearSolverSettings ls;
  ls.rtol = 1e-13;
  Projection proj(geo, bcs, ls);
  std::array<std::vector<double>, 3> u;
  for (auto& c : u) c.resize(lay.size());
  std::vector<double> p(lay.size(), 0.0);
  for (std::size_t q = 0; q < lay.size(); ++q) {
    const Eigen::Vector3d v = m.velocity(geo.point(q), t);
    for (std::size_t c = 0; c < 3; ++c) u[c][q] = v[static_cast<int>(c)];
  }
  const auto before = proj.divergence(u, p, a);
  double net = 0.0, volume = 0.0, largest = 0.0;
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (bcs.is_boundary(q)) continue;
    net += before[q];
    volume += geo.jacobian()[q];
    largest = std::max(largest, std::abs(before[q]));
  }
  ASSERT_GT(std::abs(net), 1e-5 * largest);  // a real imbalance (measured 1e-4 of the largest)
  for (int it = 0; it < 10; ++it) proj.project(u, p, a, t, 1.5 / a);
  const auto after = proj.divergence(u, p, a);
  double dev = 0.0;
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (bcs.is_boundary(q)) continue;
    dev = std::max(dev, std::abs(after[q] - net / volume * geo.jacobian()[q]));
  }
  std::printf(
      "net imbalance %.3e (largest residual before %.3e), largest departure from the "
      "shares after %.3e\n",
      net, largest, dev);
  EXPECT_LT(dev, 1e-3 * std::abs(net));
}

}  // namespace
}  // namespace carena::flow
