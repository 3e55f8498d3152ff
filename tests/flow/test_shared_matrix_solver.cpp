// The three-component BiCGStab/ILU(0) solver (SharedMatrixSolver) against PETSc's BiCGStab with
// block Jacobi/ILU(0), the solver it stands in for.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "flow/box_grid.hpp"
#include "flow/flow_solver.hpp"
#include "flow/linear_solver.hpp"
#include "flow/shared_matrix_solver.hpp"
#include "flow/sparse_rows.hpp"
#include "grid/block.hpp"

namespace carena::flow {
namespace {

constexpr int L = SharedMatrixSolver::lanes;

/// Convection (first-order upwind, velocity (1, 0.6, -0.4)) and diffusion (nu 0.05) with a
/// time derivative (1/dt = 4) on n^3 points of spacing 1/(n-1), identity rows on the
/// boundary: a non-symmetric matrix whose ILU(0) is not its LU.
SparseRows convection_diffusion(int n) {
  const auto at = [n](int i, int j, int k) {
    return static_cast<long>(i) + static_cast<long>(n) * (j + static_cast<long>(n) * k);
  };
  const double h = 1.0 / (n - 1), nu = 0.05;
  const std::array<double, 3> u{1.0, 0.6, -0.4};
  SparseRows a(static_cast<std::size_t>(n * n * n));
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        a.begin_row(static_cast<std::size_t>(at(i, j, k)));
        if (i == 0 || j == 0 || k == 0 || i == n - 1 || j == n - 1 || k == n - 1) {
          a.add(at(i, j, k), 1.0);
          continue;
        }
        a.add(at(i, j, k), 4.0);
        const std::array<std::array<long, 2>, 3> side{{{at(i - 1, j, k), at(i + 1, j, k)},
                                                       {at(i, j - 1, k), at(i, j + 1, k)},
                                                       {at(i, j, k - 1), at(i, j, k + 1)}}};
        for (std::size_t d = 0; d < 3; ++d) {
          const long from = u[d] > 0.0 ? side[d][0] : side[d][1];
          a.add(at(i, j, k), std::abs(u[d]) / h + 2.0 * nu / (h * h));
          a.add(from, -std::abs(u[d]) / h);
          a.add(side[d][0], -nu / (h * h));
          a.add(side[d][1], -nu / (h * h));
        }
      }
    }
  }
  a.finish();
  return a;
}

LinearSolverSettings bicgstab(double rtol) {
  LinearSolverSettings s;
  s.ksp = "bcgs";
  s.pc = "bjacobi";
  s.rtol = rtol;
  s.fused = true;
  return s;
}

/// ||b - A x|| / ||b||
double relative_residual(const SparseRows& a, const std::vector<double>& b,
                         const std::vector<double>& x) {
  std::vector<double> ax;
  a.multiply(x, ax);
  double r2 = 0.0, b2 = 0.0;
  for (std::size_t q = 0; q < b.size(); ++q) {
    r2 += (ax[q] - b[q]) * (ax[q] - b[q]);
    b2 += b[q] * b[q];
  }
  return std::sqrt(r2 / b2);
}

/// Three right-hand sides and initial guesses that differ in shape and size.
struct Problem {
  std::array<std::vector<double>, L> b, x0;
  explicit Problem(std::size_t n) {
    for (std::size_t c = 0; c < L; ++c) {
      for (std::size_t q = 0; q < n; ++q) {
        const double s = static_cast<double>(q);
        b[c].push_back(std::sin(0.013 * s * static_cast<double>(c + 1)) * std::pow(10.0, c) + 0.2);
        x0[c].push_back(0.1 * std::cos(0.007 * s) * static_cast<double>(c));
      }
    }
  }
};

/// The three components of Problem on `a` solved together and each by PETSc, compared as
/// SolvesEachComponentAsPetscsBiCGStabWithIluDoes says.
void expect_solved_as_petsc(const SparseRows& a) {
  const Problem pr(a.rows());
  SharedMatrixSolver shared("shared", bicgstab(1e-10));
  shared.set_matrix(a);
  std::array<std::vector<double>, L> x = pr.x0;
  const auto results = shared.solve({&pr.b[0], &pr.b[1], &pr.b[2]}, {&x[0], &x[1], &x[2]});
  for (std::size_t c = 0; c < L; ++c) {
    SCOPED_TRACE(c);
    LinearSolver petsc("petsc", bicgstab(1e-10));
    petsc.set_matrix(a);
    std::vector<double> y = pr.x0[c];
    const LinearSolveResult r = petsc.solve(pr.b[c], y);
    ASSERT_TRUE(r.converged);
    EXPECT_TRUE(results[c].converged);
    EXPECT_GT(r.iterations, 3);  // not a trivial solve
    EXPECT_EQ(results[c].iterations, r.iterations);
    EXPECT_LE(relative_residual(a, pr.b[c], x[c]), 1e-10);
    double diff = 0.0, size = 0.0;
    for (std::size_t q = 0; q < y.size(); ++q) {
      diff = std::max(diff, std::abs(x[c][q] - y[q]));
      size = std::max(size, std::abs(y[q]));
    }
    EXPECT_LT(diff, 1e-8 * size);
    EXPECT_NEAR(results[c].initial_residual, r.initial_residual, 1e-12 * r.initial_residual);
    EXPECT_NEAR(
        results[c].initial_residual,
        relative_residual(a, pr.b[c], pr.x0[c]) *
            std::sqrt(std::inner_product(pr.b[c].begin(), pr.b[c].end(), pr.b[c].begin(), 0.0)),
        1e-12 * r.initial_residual);
  }
  EXPECT_EQ(shared.breakdowns(), 0);
}

// Each component converges as PETSc's BiCGStab with block Jacobi/ILU(0) on one process does:
// the same iteration count and the same iterates but for rounding (the same recurrence and
// factors, the sums in another order), hence answers that agree far below what the tolerance
// alone would bound (rtol 1e-10 bounds the error by cond(A) 1e-10; required: 1e-8 of the
// solution's size, met by orders of magnitude), the true residual within the tolerance, and
// the initial residual the guess's true one.
TEST(SharedMatrixSolver, SolvesEachComponentAsPetscsBiCGStabWithIluDoes) {
  ASSERT_NO_FATAL_FAILURE(expect_solved_as_petsc(convection_diffusion(14)));
}

// Rows of irregular shapes (the solver reads each row's columns as offsets it shares with rows
// of the same shape: on a structured block nearly all rows share a few): the convection-diffusion
// rows of a 12^3 block, and on every third interior row two further couplings at scattered
// columns, as overset interpolation rows have, below and above the diagonal, so that hundreds
// of rows each have a shape of their own and the L and U sweeps both meet them. Compared with
// PETSc as in the test above.
TEST(SharedMatrixSolver, RowsOfManyShapesAreSolvedAsPetscSolvesThem) {
  const SparseRows base = convection_diffusion(12);
  const auto n = static_cast<long>(base.rows());
  SparseRows a(base.rows());
  long irregular = 0;
  for (long r = 0; r < n; ++r) {
    a.begin_row(static_cast<std::size_t>(r));
    const auto ur = static_cast<std::size_t>(r);
    for (int e = base.ptr()[ur]; e < base.ptr()[ur + 1]; ++e) {
      const auto ue = static_cast<std::size_t>(e);
      a.add(base.cols()[ue], base.values()[ue]);
    }
    if (base.ptr()[ur + 1] - base.ptr()[ur] > 1 && r % 3 == 0) {
      a.add((r * 7919 + 11) % n, -0.3);
      a.add((r * 104729 + 5) % n, 0.2);
      a.add(r, 1.0);  // (kept diagonally dominant)
      ++irregular;
    }
  }
  a.finish();
  ASSERT_GE(irregular, 300);
  ASSERT_NO_FATAL_FAILURE(expect_solved_as_petsc(a));
}

// The components stop each at its own tolerance: a zero right-hand side from a zero guess and a
// guess that already solves its system take no iteration while the third converges as it does
// beside two others.
TEST(SharedMatrixSolver, EachComponentStopsAtItsOwnTolerance) {
  const SparseRows a = convection_diffusion(10);
  const Problem pr(a.rows());
  SharedMatrixSolver shared("shared", bicgstab(1e-9));
  shared.set_matrix(a);
  std::array<std::vector<double>, L> x = pr.x0;
  const auto alone = shared.solve({&pr.b[1], &pr.b[1], &pr.b[1]}, {&x[0], &x[1], &x[2]});
  ASSERT_TRUE(alone[1].converged);
  const std::vector<double> solved = x[1];
  std::vector<double> zero(a.rows(), 0.0);
  std::array<std::vector<double>, L> y{zero, solved, pr.x0[1]};
  const auto r = shared.solve({&zero, &pr.b[1], &pr.b[1]}, {&y[0], &y[1], &y[2]});
  EXPECT_EQ(r[0].iterations, 0);
  EXPECT_EQ(r[1].iterations, 0);
  EXPECT_EQ(r[2].iterations, alone[1].iterations);
  EXPECT_TRUE(std::all_of(y[0].begin(), y[0].end(), [](double v) { return v == 0.0; }));
  EXPECT_EQ(y[1], solved);
  EXPECT_LE(relative_residual(a, pr.b[1], y[2]), 1e-9);
  // The zero component is left out of the passes (the other two packed side by side); each
  // component's arithmetic is its own, so the third gives the bits of the same system solved
  // with all three lanes in the passes.
  EXPECT_EQ(y[2], solved);
}

// A zero right-hand side from a nonzero guess converges relative to its initial residual (PETSc's
// special case of its default test; relative to |b| = 0 it would chase atol to the limit), in
// the iterations PETSc's BiCGStab takes.
TEST(SharedMatrixSolver, AZeroRightHandSideIsSolvedRelativeToTheInitialResidual) {
  const SparseRows a = convection_diffusion(10);
  const Problem pr(a.rows());
  const std::vector<double> zero(a.rows(), 0.0);
  SharedMatrixSolver shared("shared", bicgstab(1e-8));
  shared.set_matrix(a);
  std::array<std::vector<double>, L> x{pr.x0[1], pr.x0[2], pr.x0[1]};
  const auto r = shared.solve({&zero, &zero, &pr.b[0]}, {&x[0], &x[1], &x[2]});
  LinearSolver petsc("petsc", bicgstab(1e-8));
  petsc.set_matrix(a);
  for (std::size_t c = 0; c < 2; ++c) {
    std::vector<double> y = c == 0 ? pr.x0[1] : pr.x0[2];
    const LinearSolveResult p = petsc.solve(zero, y);
    ASSERT_TRUE(p.converged);
    EXPECT_TRUE(r[c].converged);
    EXPECT_GT(r[c].iterations, 2);
    EXPECT_LT(r[c].iterations, 50);
    EXPECT_EQ(r[c].iterations, p.iterations);
    EXPECT_LE(r[c].residual, 1e-8 * r[c].initial_residual);
  }
  EXPECT_EQ(shared.unconverged(), 0);
}

// ILU(0) of a tridiagonal matrix is its exact LU: one iteration with the factors of its own
// matrix. Kept factors (set_matrix's keep_preconditioner) behave as LinearSolver's: those of the
// earlier matrix (more iterations, the new matrix's tolerance met); factors that no longer
// serve get 2 x 1 + 5 iterations and are then rebuilt, the lane solved again from its guess.
TEST(SharedMatrixSolver, KeptFactorsAreTheEarlierOnesAndAreRebuiltWhenTheyNoLongerServe) {
  const std::size_t n = 50;
  const auto tridiagonal = [n](double diagonal, double lower = -1.0, double upper = -0.7) {
    SparseRows a(n);
    for (std::size_t r = 0; r < n; ++r) {
      a.begin_row(r);
      if (r > 0) a.add(static_cast<long>(r) - 1, lower);
      a.add(static_cast<long>(r), diagonal + 0.05 * static_cast<double>(r));
      if (r + 1 < n) a.add(static_cast<long>(r) + 1, upper);
    }
    a.finish();
    return a;
  };
  const SparseRows a1 = tridiagonal(2.5), a2 = tridiagonal(3.75), a3 = tridiagonal(1.2, 0.9, -1.1);
  const Problem pr(n);
  SharedMatrixSolver shared("kept", bicgstab(1e-10));
  const auto solve = [&] {
    std::array<std::vector<double>, L> x;
    for (auto& v : x) v.assign(n, 0.0);
    auto r = shared.solve({&pr.b[0], &pr.b[1], &pr.b[2]}, {&x[0], &x[1], &x[2]});
    return std::pair{r, x};
  };
  shared.set_matrix(a1, true);  // the first matrix factors either way
  for (const auto& r : solve().first) EXPECT_EQ(r.iterations, 1);
  shared.set_matrix(a2, true);
  {
    const auto [r, x] = solve();
    for (std::size_t c = 0; c < L; ++c) {
      EXPECT_GT(r[c].iterations, 1);
      EXPECT_TRUE(r[c].converged);
      EXPECT_LE(relative_residual(a2, pr.b[c], x[c]), 1e-10);
    }
  }
  EXPECT_EQ(shared.rebuilt(), 0);
  shared.set_matrix(a3, true);
  {
    const auto [r, x] = solve();
    EXPECT_EQ(shared.rebuilt(), 1);
    for (std::size_t c = 0; c < L; ++c) {
      EXPECT_EQ(r[c].iterations, 7 + 1);
      EXPECT_LE(relative_residual(a3, pr.b[c], x[c]), 1e-10);
    }
  }
  shared.set_matrix(a3, true);  // the rebuilt factors are a3's own
  for (const auto& r : solve().first) EXPECT_EQ(r.iterations, 1);
  shared.set_matrix(a2, false);  // not kept: a2's own
  for (const auto& r : solve().first) EXPECT_EQ(r.iterations, 1);
  shared.reset();
  shared.set_matrix(a1, true);
  for (const auto& r : solve().first) EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(shared.rebuilt(), 1);
}

// A stop at max_iterations returns the iterate unconverged and counts each component; a zero
// pivot (two rows that interpolate from each other, as looped overset receptors do) is a
// failed preconditioner.
TEST(SharedMatrixSolver, LimitsAndZeroPivotsAreReported) {
  const SparseRows a = convection_diffusion(10);
  const Problem pr(a.rows());
  LinearSolverSettings s = bicgstab(1e-14);
  s.max_iterations = 2;
  SharedMatrixSolver limited("limited", s);
  limited.set_matrix(a);
  std::array<std::vector<double>, L> x = pr.x0;
  const auto r = limited.solve({&pr.b[0], &pr.b[1], &pr.b[2]}, {&x[0], &x[1], &x[2]});
  for (std::size_t c = 0; c < L; ++c) {
    EXPECT_FALSE(r[c].converged);
    EXPECT_EQ(r[c].iterations, 2);
    EXPECT_LT(relative_residual(a, pr.b[c], x[c]), relative_residual(a, pr.b[c], pr.x0[c]));
  }
  EXPECT_EQ(limited.unconverged(), 3);

  SparseRows loop(3);
  loop.begin_row(0);
  loop.add(0, 2.0);
  loop.begin_row(1);
  loop.add(1, 1.0);
  loop.add(2, -1.0);
  loop.begin_row(2);
  loop.add(1, -1.0);
  loop.add(2, 1.0);
  loop.finish();
  SharedMatrixSolver singular("singular", bicgstab(1e-8));
  singular.set_matrix(loop);
  std::array<std::vector<double>, L> b, y;
  for (std::size_t c = 0; c < L; ++c) {
    b[c] = {1.0, 0.0, 0.0};
    y[c] = {0.0, 0.0, 0.0};
  }
  try {
    singular.solve({&b[0], &b[1], &b[2]}, {&y[0], &y[1], &y[2]});
    FAIL() << "a zero pivot was not reported";
  } catch (const LinearSolveError& e) {
    EXPECT_TRUE(e.preconditioner_failed());
    EXPECT_NE(std::string(e.what()).find("zero pivot"), std::string::npos) << e.what();
  }
}

// The solver stands in for PETSc's only where it is the same method and no PETSc option
// addresses the solvers it replaces.
TEST(SharedMatrixSolver, AppliesOnlyWhereItIsTheSameMethod) {
  const std::vector<std::string> prefixes{"momentum_x_", "momentum_y_", "momentum_z_"};
  const LinearSolverSettings fused = FlowSettings{}.momentum;
  EXPECT_TRUE(SharedMatrixSolver::applies(fused, prefixes));
  LinearSolverSettings s = fused;
  s.fused = false;
  EXPECT_FALSE(SharedMatrixSolver::applies(s, prefixes));
  s = fused;
  s.ksp = "gmres";
  EXPECT_FALSE(SharedMatrixSolver::applies(s, prefixes));
  s = fused;
  s.pc = "jacobi";
  EXPECT_FALSE(SharedMatrixSolver::applies(s, prefixes));
  ASSERT_EQ(PetscOptionsSetValue(nullptr, "-momentum_y_pc_factor_shift_type", "nonzero"), 0);
  EXPECT_FALSE(SharedMatrixSolver::applies(fused, prefixes));
  EXPECT_TRUE(SharedMatrixSolver::applies(fused, {"momentum_x_"}));
  ASSERT_EQ(PetscOptionsClearValue(nullptr, "-momentum_y_pc_factor_shift_type"), 0);
  EXPECT_TRUE(SharedMatrixSolver::applies(fused, prefixes));
}

// The flow solver with the three components solved together (the default) and with PETSc's
// three KSP solves: a lid-driven cubic cavity from rest at Re 100, four steps, with the lagged
// factors of the outer iterations. The outer and linear iteration counts are the same each
// step, and the fields agree within what the momentum tolerance (rtol 1e-8) carried through
// the steps allows: 1e-7 of the lid speed (measured: 1e-16, the same recurrence).
TEST(SharedMatrixSolver, TheFlowSolverGivesPetscsAnswer) {
  BoxSpec box;
  box.points = {11, 11, 11};
  box.thin = false;
  const grid::Block cube = make_box(box);
  std::vector<BoundaryCondition> walls;
  for (const char* face : {"imin", "imax", "jmin", "kmin", "kmax", "jmax"}) {
    BoundaryCondition w;
    w.patch = face;
    if (std::string(face) == "jmax") {
      w.velocity = [](const Eigen::Vector3d&, double) { return Eigen::Vector3d(1.0, 0.0, 0.0); };
    }
    walls.push_back(w);
  }
  FlowSettings s;
  s.nu = 0.01;
  s.dt = 0.05;
  s.max_outer = 10;
  ASSERT_TRUE(s.momentum.fused && s.momentum.lag_preconditioner);
  FlowSettings petsc = s;
  petsc.momentum.fused = false;
  FlowSolver together(cube, walls, s), apart(cube, walls, petsc);
  ASSERT_TRUE(together.momentum_components_together());  // (no -momentum_x_ PETSc options)
  ASSERT_FALSE(apart.momentum_components_together());
  together.set_initial({}, {}, 0.0);
  apart.set_initial({}, {}, 0.0);
  for (int k = 0; k < 4; ++k) {
    const StepReport a = together.step(), b = apart.step();
    EXPECT_EQ(a.outer, b.outer);
    EXPECT_GT(a.outer, 1);  // the later outer iterations keep the factors
    EXPECT_EQ(a.momentum_iterations, b.momentum_iterations);
    EXPECT_EQ(a.pressure_iterations, b.pressure_iterations);
    EXPECT_NEAR(a.momentum_residual, b.momentum_residual, 1e-6 * b.momentum_residual);
  }
  double du = 0.0, dp = 0.0, pmax = 0.0;
  for (std::size_t q = 0; q < together.pressure().size(); ++q) {
    for (std::size_t c = 0; c < 3; ++c)
      du = std::max(du, std::abs(together.velocity()[c][q] - apart.velocity()[c][q]));
    dp = std::max(dp, std::abs(together.pressure()[q] - apart.pressure()[q]));
    pmax = std::max(pmax, std::abs(apart.pressure()[q]));
  }
  std::printf("velocity difference %.2e, pressure difference %.2e of its largest value\n", du,
              dp / pmax);
  EXPECT_LT(du, 1e-7);
  EXPECT_LT(dp, 1e-7 * pmax);
  EXPECT_EQ(together.linear_solve_counts().breakdowns, 0);
}

}  // namespace
}  // namespace carena::flow
