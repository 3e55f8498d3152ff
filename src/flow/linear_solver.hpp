// A PETSc KSP linear solver for one recurring system (momentum component, pressure Poisson):
// the matrix is given as SparseRows; its pattern is fixed at the first call, later calls only
// refill the values. Settings (Krylov method, preconditioner, tolerances) come from the case file.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "flow/layout.hpp"
#include "flow/sparse_rows.hpp"

namespace carena::flow {

struct LinearSolverSettings {
  std::string ksp = "gmres";   ///< PETSc KSPType: gmres, bcgs, cg, ...
  std::string pc = "bjacobi";  ///< PETSc PCType: bjacobi, ilu, hypre, jacobi, ...
  std::string hypre = "boomeramg";
  double rtol = 1e-8;
  double atol = 1e-14;
  int max_iterations = 500;
  /// Relative tolerance of the solves that a later one supersedes (the pressure correction of
  /// an outer iteration that is not the last of its step); 0: rtol for every solve.
  double rtol_intermediate = 0.0;
  /// The momentum equations: the outer iterations after a step's first keep its preconditioner
  /// (LinearSolver::set_matrix's keep_preconditioner) instead of factoring each new matrix.
  bool lag_preconditioner = false;
  /// The momentum equations: where the three components share one matrix and ksp, pc are
  /// bcgs, bjacobi (over several ranks: without overset rows), one SharedMatrixSolver solves them
  /// together (each reads the matrix and its ILU(0) factors once for all three) in place of three
  /// PETSc KSP solves.
  bool fused = false;
  /// BoomerAMG coarsening and interpolation (pc = hypre, hypre = boomeramg); empty: PETSc's
  /// defaults. PETSc options given on the command line or in PETSC_OPTIONS take precedence
  /// (relax_type_all over both smoother directions).
  std::string amg_coarsening{};
  std::string amg_interpolation{};
  /// BoomerAMG's largest number of interpolation entries per row (P_max; 0: no limit; -1,
  /// "auto": resolved by with_amg_choices).
  int amg_max_interpolation = 0;
  /// Levels of aggressive coarsening from the finest (agg_nl; 0: none; -1, "auto": left to
  /// the system's owner, resolved by with_amg_choices) and the paths of strong connection that
  /// make a point's link to a coarse point strong there (agg_num_paths).
  int amg_aggressive_levels = 0;
  int amg_aggressive_paths = 1;
  /// "symmetric": the hybrid Gauss-Seidel sweeps forward and back on the way down and again
  /// on the way up (PETSc's default); "one-way": forward down, backward up (the V-cycle stays
  /// symmetric at half the smoothing work); "auto": as amg_aggressive_levels = -1; empty:
  /// PETSc's default.
  std::string amg_smoother{};
  /// The order in which the smoother visits the points: "cf" (coarse points, then fine ones:
  /// PETSc's default), "lexicographic" (in storage order, one pass over the matrix a sweep
  /// where C/F ordering makes two over interleaved rows; hypre's relax_order 0), "auto": as
  /// amg_aggressive_levels; empty: PETSc's default.
  std::string amg_relaxation_order{};
};

/// `settings` with its "auto" BoomerAMG choices made: the system's matrix has rows that are
/// neither symmetric nor diagonally dominant (`irregular_rows`: overset interpolation rows) or
/// not, on a grid that is two-dimensional (one plane thick) or not. Without such rows,
/// interpolation truncated to 4 entries a row, the one-way smoother and, on 3D grids, one level
/// of aggressive coarsening (on the 2D cylinder it takes 9 iterations where 6 do without, and
/// the coarse levels of a 5-point stencil stay sparse anyway) and lexicographic relaxation
/// (0.87 of the V-cycle's time at C/F order on the 1M-point cavity; on the 2D cylinder the run
/// takes 1.07 times as long as at C/F order); with them, PETSc's BoomerAMG defaults (on the overset
/// flat plate the one-way smoother stalls the pressure solves at 200 iterations where the symmetric
/// one takes 75, and aggressive coarsening breaks GMRES down; docs/numerics.md, cost).
LinearSolverSettings with_amg_choices(LinearSolverSettings settings, bool irregular_rows,
                                      bool two_dimensional = false);

/// Whether the PETSc options database holds an option for the solver of options prefix
/// `prefix` (e.g. "momentum_x_": any option that starts "-momentum_x_").
bool petsc_options_given(const std::string& prefix);

/// A solve that failed (not one that ran out of iterations, which returns unconverged).
class LinearSolveError : public NumericalError {
 public:
  LinearSolveError(const std::string& what, bool preconditioner_failed)
      : NumericalError(what), preconditioner_failed_(preconditioner_failed) {}
  /// The preconditioner's set-up failed (a zero pivot in a factorization: a singular row).
  bool preconditioner_failed() const { return preconditioner_failed_; }

 private:
  bool preconditioner_failed_;
};

struct LinearSolveResult {
  int iterations = 0;
  double residual = 0.0;  ///< PETSc's final residual norm, of the kind the method tests
  /// ||b - A x0||_2 over every rank's unknowns, x0 the initial guess, where the Krylov method
  /// measured it (LinearSolver::measures_initial_residual()); -1 otherwise.
  double initial_residual = -1.0;
  bool converged = false;
};

class LinearSolver {
 public:
  LinearSolver(std::string name, LinearSolverSettings settings);
  ~LinearSolver();
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;

  /// Rows and columns of the SparseRows are the layout's stored points; the system's unknowns
  /// are its owned points (a copy's column adds to its owner's). Without a layout (the default)
  /// every row is an unknown. Call before the first set_matrix().
  void set_layout(const Layout& layout) { layout_ = &layout; }
  /// The global unknowns of the matrix columns past the layout's stored points (column
  /// layout.size() + k is unknown (*unknowns)[k]): other ranks' points that overset
  /// interpolation rows reference (OversetRows::remote_unknowns()). Read when a matrix pattern
  /// is set up; the vector must outlive the solver's use of it.
  void set_extra_columns(const std::vector<long>* unknowns) { extra_ = unknowns; }
  /// Sets the matrix (its pattern fixed at the first call, until reset()). `keep_preconditioner`:
  /// the next solves keep the preconditioner built for an earlier matrix (a lagged ILU within a
  /// step's outer iterations, whose matrices differ little) instead of rebuilding it for this
  /// one; the Krylov method still solves with this matrix, to the same tolerance.
  void set_matrix(const SparseRows& a, bool keep_preconditioner = false);
  /// Forgets the matrix and the Krylov solver, so that the next set_matrix() may bring a new
  /// pattern (overset grids whose connectivity changed).
  void reset();
  /// Solves A x = b; x holds the initial guess on entry (both over the stored points with a
  /// layout; x's copies are exchanged on return). Throws NumericalError on divergence.
  /// `intermediate`: to settings.rtol_intermediate (when set) instead of settings.rtol.
  LinearSolveResult solve(const std::vector<double>& b, std::vector<double>& x,
                          bool intermediate = false);
  const std::string& name() const { return name_; }
  /// Whether solve() reports the true initial residual (LinearSolveResult::initial_residual):
  /// the Krylov method tests the unpreconditioned norm (GMRES and BiCGStab as set up here, unless
  /// the options change it) through PETSc's default test, which this solver wraps. Known from
  /// the first set_matrix() on; a caller that needs the residual computes it itself otherwise.
  bool measures_initial_residual() const;
  /// Solves that BiCGStab broke down in and GMRES took over (from the same initial guess).
  long breakdowns() const { return breakdowns_; }
  /// Solves that stopped at max_iterations short of their tolerance (each returns its iterate,
  /// unconverged; the first and every hundredth are logged as warnings).
  long unconverged() const { return unconverged_; }
  /// Solves whose kept preconditioner (set_matrix's keep_preconditioner) did not converge within
  /// twice the most iterations a solve took with one built for its own matrix, plus 5, and that
  /// were solved again with one built for theirs (the first and every hundredth are logged).
  long rebuilt() const { return rebuilt_; }

 private:
  struct Impl;
  std::string name_;
  LinearSolverSettings settings_;
  const Layout* layout_ = nullptr;
  const std::vector<long>* extra_ = nullptr;
  std::unique_ptr<Impl> impl_;
  long breakdowns_ = 0;
  long rebuilt_ = 0;
  long unconverged_ = 0;
};

}  // namespace carena::flow
