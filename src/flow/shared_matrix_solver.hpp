// The three velocity components of one momentum matrix solved together: BiCGStab preconditioned
// from the right with ILU(0), the three recurrences run in lockstep on vectors that interleave
// the components, so that each matrix product and each triangular solve reads the matrix and
// its factors once for all three. Each component keeps its own scalars, its own convergence
// test and its own iteration count: the answer is that of three separate solves with PETSc's
// BiCGStab and block Jacobi/ILU(0) (ILU(0) of each rank's block), to their tolerance (the
// rounding differs).
//
// PETSc runs its Krylov methods one right-hand side at a time (KSPMatSolve loops over the
// columns for every method but HPDDM's, which Debian's PETSc lacks), so three solves read the
// matrix and the factors three times (docs/numerics.md, Cost: the momentum stage at 0.63 to
// 0.74 of its time with PETSc's three solves on the 3D cavity). PETSc stays what the system falls
// back to: a component whose recurrence breaks down is solved again by a LinearSolver from the same
// initial guess (BiCGStab, then GMRES).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "flow/layout.hpp"
#include "flow/linear_solver.hpp"
#include "flow/sparse_rows.hpp"

namespace carena::flow {

class SharedMatrixSolver {
 public:
  static constexpr int lanes = 3;  ///< right-hand sides solved together

  /// `name`: the systems' name in messages; `settings`: the tolerances, iteration limit and
  /// lagged preconditioner of the momentum solver section (its ksp and pc must be those this
  /// solver stands in for: applies()).
  SharedMatrixSolver(std::string name, LinearSolverSettings settings);
  ~SharedMatrixSolver();
  SharedMatrixSolver(const SharedMatrixSolver&) = delete;
  SharedMatrixSolver& operator=(const SharedMatrixSolver&) = delete;

  /// Whether this solver may stand in for the PETSc KSPs that `settings` set up: settings.fused,
  /// BiCGStab with block Jacobi (ILU(0) on each rank's block), and no PETSc options for any of
  /// `prefixes` (such options address PETSc's solvers, e.g. "momentum_x_").
  static bool applies(const LinearSolverSettings& settings,
                      const std::vector<std::string>& prefixes);

  /// Rows and columns of the matrices are the layout's stored points (LinearSolver's
  /// set_layout): the rows of this rank's unknowns, columns of other ranks' points through the
  /// layout's halo (no columns past the stored points: no remote overset donors). Call before
  /// the first set_matrix(). Without a layout every row is an unknown.
  void set_layout(const Layout& layout) { layout_ = &layout; }
  /// As LinearSolver::set_matrix. `a` must outlive the next solve() (a component that breaks
  /// down is solved again with it).
  void set_matrix(const SparseRows& a, bool keep_preconditioner = false);
  /// Forgets the matrix, so that the next set_matrix() may bring a new pattern.
  void reset();
  /// Solves A x_c = b_c for the three components; each x_c holds its initial guess on entry (all
  /// over the stored points; x's copies are exchanged on return). Throws LinearSolveError on
  /// divergence (a residual that is not finite, or 1e5 times both |b| and the initial one) or a
  /// zero pivot. Each result's initial_residual is ||b_c - A x_c|| of the initial guess.
  std::array<LinearSolveResult, lanes> solve(const std::array<const std::vector<double>*, lanes>& b,
                                             const std::array<std::vector<double>*, lanes>& x,
                                             bool intermediate = false);
  /// As LinearSolver's: components that broke down here and that PETSc solved again (and those
  /// that broke down there too, which its GMRES solved).
  long breakdowns() const { return breakdowns_; }
  long unconverged() const { return unconverged_; }
  long rebuilt() const { return rebuilt_; }

 private:
  struct Impl;
  void factor();
  std::string name_;
  LinearSolverSettings settings_;
  const Layout* layout_ = nullptr;
  std::unique_ptr<Impl> impl_;
  long breakdowns_ = 0;
  long rebuilt_ = 0;
  long unconverged_ = 0;
};

}  // namespace carena::flow
