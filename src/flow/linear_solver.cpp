#include "flow/linear_solver.hpp"

#include <petscksp.h>

#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/log.hpp"
#include "flow/petsc_session.hpp"

namespace carena::flow {

namespace {

/// PETSc's default test, with its divergence test taken relative to the starting residual
/// instead of |b|: a transport equation whose terms are far larger than its right-hand side
/// (omega near a wall, where destruction balances diffusion at 1e14 while |b| is 1e9) starts
/// from a good iterate whose residual is nonetheless above 1e4 |b|, and PETSc would call that
/// diverged before the first iteration. The relative tolerance stays relative to |b|.
struct Convergence {
  void* fallback = nullptr;  ///< KSPConvergedDefault's context (with the options it was given)
  PetscErrorCode (*destroy_fallback)(void*) = nullptr;
  PetscReal start = 0.0;  ///< residual norm at iteration 0
};

PetscErrorCode converged(KSP ksp, PetscInt n, PetscReal rnorm, KSPConvergedReason* reason,
                         void* ctx) {
  auto* c = static_cast<Convergence*>(ctx);
  if (n == 0) c->start = rnorm;
  PetscErrorCode ierr = KSPConvergedDefault(ksp, n, rnorm, reason, c->fallback);
  if (ierr) return ierr;
  if (*reason == KSP_DIVERGED_DTOL) {
    PetscReal dtol = 0.0;
    ierr = KSPGetTolerances(ksp, nullptr, nullptr, &dtol, nullptr);
    if (ierr) return ierr;
    if (rnorm < dtol * c->start) *reason = KSP_CONVERGED_ITERATING;
  }
  return 0;
}

PetscErrorCode destroy_convergence(void* ctx) {
  auto* c = static_cast<Convergence*>(ctx);
  const PetscErrorCode ierr = c->destroy_fallback ? c->destroy_fallback(c->fallback) : 0;
  delete c;
  return ierr;
}

}  // namespace

LinearSolverSettings with_amg_choices(LinearSolverSettings settings, bool irregular_rows,
                                      bool two_dimensional) {
  if (settings.amg_max_interpolation < 0) settings.amg_max_interpolation = irregular_rows ? 0 : 4;
  if (settings.amg_aggressive_levels < 0) {
    settings.amg_aggressive_levels = irregular_rows || two_dimensional ? 0 : 1;
  }
  if (settings.amg_smoother == "auto")
    settings.amg_smoother = irregular_rows ? "symmetric" : "one-way";
  if (settings.amg_relaxation_order == "auto")
    settings.amg_relaxation_order = irregular_rows || two_dimensional ? "cf" : "lexicographic";
  return settings;
}

bool petsc_options_given(const std::string& prefix) {
  PetscSession::ensure();
  char* all = nullptr;
  petsc_check(PetscOptionsGetAll(nullptr, &all), "PetscOptionsGetAll");
  const std::string options = all ? all : "";
  PetscFree(all);
  // the options as "-name value -name ...": an option's name follows a space or starts them
  const std::string name = "-" + prefix;
  for (std::size_t at = options.find(name); at != std::string::npos;
       at = options.find(name, at + 1)) {
    if (at == 0 || options[at - 1] == ' ') return true;
  }
  return false;
}

struct LinearSolver::Impl {
  Mat a = nullptr;
  Vec b = nullptr, x = nullptr;
  KSP ksp = nullptr;
  std::vector<int> ptr, cols;
  PetscInt n = 0;
  double rtol = 0.0;                   ///< the tolerance the KSP holds now
  Convergence* convergence = nullptr;  ///< the wrapped default test (the KSP owns it), if any
  bool unpreconditioned = false;       ///< the KSP tests the unpreconditioned residual norm
  bool kept = false;                   ///< the preconditioner is one built for an earlier matrix
  /// The most iterations a solve took with the preconditioner built for its matrix, since then
  int fresh_iterations = 0;
  int max_iterations = 0;  ///< the iteration limit as set up (PETSc options included)
  int limit = 0;           ///< the iteration limit the KSP holds now
};

LinearSolver::LinearSolver(std::string name, LinearSolverSettings settings)
    : name_(std::move(name)), settings_(std::move(settings)), impl_(std::make_unique<Impl>()) {
  const std::string& smoother = settings_.amg_smoother;
  if (!smoother.empty() && smoother != "symmetric" && smoother != "one-way") {
    throw Error("linear solver '" + name_ + "': amg_smoother '" + smoother +
                "' is neither symmetric nor one-way (\"auto\" is made by with_amg_choices)");
  }
  const std::string& order = settings_.amg_relaxation_order;
  if (!order.empty() && order != "cf" && order != "lexicographic") {
    throw Error("linear solver '" + name_ + "': amg_relaxation_order '" + order +
                "' is neither cf nor lexicographic (\"auto\" is made by with_amg_choices)");
  }
  if (settings_.amg_aggressive_levels < 0) {
    throw Error("linear solver '" + name_ +
                "': amg_aggressive_levels -1 (\"auto\") is made by with_amg_choices");
  }
  if (settings_.amg_max_interpolation < 0) {
    throw Error("linear solver '" + name_ +
                "': amg_max_interpolation -1 (\"auto\") is made by with_amg_choices");
  }
  PetscSession::ensure();
}

LinearSolver::~LinearSolver() {
  reset();
}

bool LinearSolver::measures_initial_residual() const {
  return impl_->convergence != nullptr && impl_->unpreconditioned;
}

void LinearSolver::reset() {
  if (impl_->ksp) KSPDestroy(&impl_->ksp);
  if (impl_->a) MatDestroy(&impl_->a);
  if (impl_->b) VecDestroy(&impl_->b);
  if (impl_->x) VecDestroy(&impl_->x);
  impl_->ptr.clear();
  impl_->cols.clear();
  impl_->rtol = 0.0;
  impl_->convergence = nullptr;
  impl_->unpreconditioned = false;
  impl_->kept = false;
  impl_->fresh_iterations = 0;
  impl_->max_iterations = 0;
  impl_->limit = 0;
}

void LinearSolver::set_matrix(const SparseRows& m, bool keep_preconditioner) {
  auto& s = *impl_;
  const bool first = s.a == nullptr;
  if (!first && (m.ptr() != s.ptr || m.cols() != s.cols)) {
    throw Error("linear solver '" + name_ + "': the matrix pattern changed");
  }
  if (first) {
    // Row and column of a stored point in the system (its owner's global unknown with a
    // layout). The entries go to PETSc as coordinates (COO): entries that meet in one place,
    // a copy's column and its owner's, are summed.
    const auto unknown = [&](std::size_t q) -> PetscInt {
      if (!layout_) return static_cast<PetscInt>(q);
      if (q < layout_->size()) return static_cast<PetscInt>(layout_->unknown(q));
      const std::size_t k = q - layout_->size();
      if (extra_ == nullptr || k >= extra_->size()) {
        throw Error("linear solver '" + name_ + "': column " + std::to_string(q) +
                    " lies past the stored points and stands for no other rank's point");
      }
      return static_cast<PetscInt>((*extra_)[k]);
    };
    if (layout_ && layout_->size() != m.rows()) {
      throw Error("linear solver '" + name_ + "': the matrix has " + std::to_string(m.rows()) +
                  " rows, the layout stores " + std::to_string(layout_->size()) + " points");
    }
    const MPI_Comm comm = layout_ ? layout_->comm() : PETSC_COMM_SELF;
    s.n = static_cast<PetscInt>(layout_ ? layout_->unknowns() : m.rows());
    const auto global = static_cast<PetscInt>(layout_ ? layout_->global_unknowns() : m.rows());
    std::vector<PetscInt> ci, cj;
    ci.reserve(m.cols().size());
    cj.reserve(m.cols().size());
    for (std::size_t r = 0; r < m.rows(); ++r) {
      const int begin = m.ptr()[r], end = m.ptr()[r + 1];
      if (begin == end) continue;
      if (layout_ && !layout_->owned(r)) {
        throw Error("linear solver '" + name_ + "': a row for a point that is not owned");
      }
      for (int k = begin; k < end; ++k) {
        ci.push_back(unknown(r));
        cj.push_back(unknown(static_cast<std::size_t>(m.cols()[static_cast<std::size_t>(k)])));
      }
    }
    petsc_check(MatCreate(comm, &s.a), "MatCreate");
    petsc_check(MatSetSizes(s.a, s.n, s.n, global, global), "MatSetSizes");
    petsc_check(MatSetType(s.a, MATAIJ), "MatSetType");
    petsc_check(
        MatSetPreallocationCOO(s.a, static_cast<PetscCount>(ci.size()), ci.data(), cj.data()),
        "MatSetPreallocationCOO");
    petsc_check(MatCreateVecs(s.a, &s.x, &s.b), "MatCreateVecs");
    petsc_check(KSPCreate(comm, &s.ksp), "KSPCreate");
    petsc_check(KSPSetType(s.ksp, settings_.ksp.c_str()), "KSPSetType");
    PC pc = nullptr;
    petsc_check(KSPGetPC(s.ksp, &pc), "KSPGetPC");
    petsc_check(PCSetType(pc, settings_.pc.c_str()), "PCSetType");
    if (settings_.pc == "hypre") {
      petsc_check(PCHYPRESetType(pc, settings_.hypre.c_str()), "PCHYPRESetType");
    }
    petsc_check(KSPSetTolerances(s.ksp, settings_.rtol, settings_.atol, PETSC_DEFAULT,
                                 settings_.max_iterations),
                "KSPSetTolerances");
    petsc_check(KSPSetInitialGuessNonzero(s.ksp, PETSC_TRUE), "KSPSetInitialGuessNonzero");
    // Converge on the true residual: GMRES and BiCGStab preconditioned from the right test the
    // unpreconditioned norm. With left preconditioning (PETSc's default) the test is on the
    // preconditioned residual, which BoomerAMG on a pinned Neumann pressure matrix can make
    // small while the true residual is not (measured: one iteration, 1e-4 errors next to the
    // pinned point).
    if (settings_.ksp == "gmres" || settings_.ksp == "fgmres" || settings_.ksp == "bcgs") {
      petsc_check(KSPSetPCSide(s.ksp, PC_RIGHT), "KSPSetPCSide");
      petsc_check(KSPSetNormType(s.ksp, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
    }
    petsc_check(KSPSetOptionsPrefix(s.ksp, (name_ + "_").c_str()), "KSPSetOptionsPrefix");
    // The case file's BoomerAMG choices enter through the options database (PETSc has no
    // setter for them), for this solver only: set unless the user gave them, read, removed.
    std::vector<std::string> set_here;
    if (settings_.pc == "hypre" && settings_.hypre == "boomeramg") {
      const auto& a = settings_;
      std::string down, up;
      if (a.amg_smoother == "symmetric") {
        down = up = "symmetric-SOR/Jacobi";
      } else if (a.amg_smoother == "one-way") {
        down = "SOR/Jacobi";
        up = "backward-SOR/Jacobi";
      }
      // hypre's relax_order 0 through PETSc's flag (false keeps PETSc's C/F order)
      std::string no_cf;
      if (a.amg_relaxation_order == "lexicographic") no_cf = "true";
      if (a.amg_relaxation_order == "cf") no_cf = "false";
      const std::pair<const char*, std::string> amg[] = {
          {"pc_hypre_boomeramg_coarsen_type", a.amg_coarsening},
          {"pc_hypre_boomeramg_interp_type", a.amg_interpolation},
          {"pc_hypre_boomeramg_P_max", std::to_string(a.amg_max_interpolation)},
          {"pc_hypre_boomeramg_agg_nl", std::to_string(a.amg_aggressive_levels)},
          {"pc_hypre_boomeramg_agg_num_paths", std::to_string(a.amg_aggressive_paths)},
          {"pc_hypre_boomeramg_relax_type_down", down},
          {"pc_hypre_boomeramg_relax_type_up", up},
          {"pc_hypre_boomeramg_no_CF", no_cf}};
      const auto given = [&](const std::string& option) {
        PetscBool has = PETSC_FALSE;
        petsc_check(PetscOptionsHasName(nullptr, nullptr, option.c_str(), &has),
                    "PetscOptionsHasName");
        return has == PETSC_TRUE;
      };
      const std::string prefix = "-" + name_ + "_";
      // a user's relax_type_all is given for both directions (PETSc reads down and up after it)
      const bool all_given = given(prefix + "pc_hypre_boomeramg_relax_type_all");
      for (const auto& [key, value] : amg) {
        if (value.empty()) continue;
        const std::string option = prefix + key;
        if (given(option)) continue;
        if (all_given && option.find("relax_type_") != std::string::npos) continue;
        petsc_check(PetscOptionsSetValue(nullptr, option.c_str(), value.c_str()),
                    "PetscOptionsSetValue");
        set_here.push_back(option);
      }
    }
    // The options set here are this solver's only: cleared however the set-up ends.
    struct Clear {
      const std::vector<std::string>& options;
      ~Clear() {
        for (const auto& option : options) PetscOptionsClearValue(nullptr, option.c_str());
      }
    } clear{set_here};
    petsc_check(KSPSetFromOptions(s.ksp), "KSPSetFromOptions");
    // Wrap the test the options left (PETSc's default, with any -..._ksp_converged_* options
    // it took); a test the options replaced stays as it is.
    PetscErrorCode (*test)(KSP, PetscInt, PetscReal, KSPConvergedReason*, void*) = nullptr;
    void* test_ctx = nullptr;
    PetscErrorCode (*test_destroy)(void*) = nullptr;
    petsc_check(KSPGetAndClearConvergenceTest(s.ksp, &test, &test_ctx, &test_destroy),
                "KSPGetAndClearConvergenceTest");
    if (test == KSPConvergedDefault) {
      auto wrapped = std::make_unique<Convergence>();
      wrapped->fallback = test_ctx;
      wrapped->destroy_fallback = test_destroy;
      petsc_check(KSPSetConvergenceTest(s.ksp, converged, wrapped.get(), destroy_convergence),
                  "KSPSetConvergenceTest");
      s.convergence = wrapped.release();  // the KSP owns it now (destroy_convergence)
    } else {
      petsc_check(KSPSetConvergenceTest(s.ksp, test, test_ctx, test_destroy),
                  "KSPSetConvergenceTest");
    }
    KSPNormType norm_type = KSP_NORM_DEFAULT;
    petsc_check(KSPGetNormType(s.ksp, &norm_type), "KSPGetNormType");
    s.unpreconditioned = norm_type == KSP_NORM_UNPRECONDITIONED;
    PetscReal held = 0.0;
    PetscInt held_its = 0;
    petsc_check(KSPGetTolerances(s.ksp, &held, nullptr, nullptr, &held_its), "KSPGetTolerances");
    s.rtol = static_cast<double>(held);
    s.max_iterations = s.limit = static_cast<int>(held_its);
    s.ptr = m.ptr();
    s.cols = m.cols();
  }
  petsc_check(MatSetValuesCOO(s.a, m.values().data(), INSERT_VALUES), "MatSetValuesCOO");
  // (the first matrix always builds one: PETSc sets up a preconditioner that was never set up)
  const bool keep = keep_preconditioner && !first;
  petsc_check(KSPSetReusePreconditioner(s.ksp, keep ? PETSC_TRUE : PETSC_FALSE),
              "KSPSetReusePreconditioner");
  petsc_check(KSPSetOperators(s.ksp, s.a, s.a), "KSPSetOperators");
  // still kept if it was already: the preconditioner stays the one built for an earlier matrix
  s.kept = keep;
  if (!keep) s.fresh_iterations = 0;  // the next solve builds one for this matrix
}

LinearSolveResult LinearSolver::solve(const std::vector<double>& b, std::vector<double>& x,
                                      bool intermediate) {
  auto& s = *impl_;
  if (!s.a) throw Error("linear solver '" + name_ + "': no matrix");
  const double rtol = intermediate && settings_.rtol_intermediate > 0.0
                          ? settings_.rtol_intermediate
                          : settings_.rtol;
  // The relative tolerance and the iteration limit; the absolute and divergence tolerances
  // stay those the KSP holds (its settings and PETSc options).
  const auto hold = [&](double relative, int iterations) {
    if (relative == s.rtol && iterations == s.limit) return;
    PetscReal atol = 0.0, dtol = 0.0;
    petsc_check(KSPGetTolerances(s.ksp, nullptr, &atol, &dtol, nullptr), "KSPGetTolerances");
    petsc_check(KSPSetTolerances(s.ksp, relative, atol, dtol, iterations), "KSPSetTolerances");
    s.rtol = relative;
    s.limit = iterations;
  };
  // A kept preconditioner gets a few more iterations than the most a solve took with one built
  // for its own matrix; past them it is rebuilt for this matrix and the solve starts again.
  hold(rtol, s.kept ? std::min(s.max_iterations, 2 * s.fresh_iterations + 5) : s.max_iterations);
  // The owned point of each unknown (the identity without a layout).
  const auto point = [&](PetscInt i) {
    return layout_ ? layout_->owned_points()[static_cast<std::size_t>(i)]
                   : static_cast<std::size_t>(i);
  };
  PetscScalar* pb = nullptr;
  petsc_check(VecGetArray(s.b, &pb), "VecGetArray");
  for (PetscInt i = 0; i < s.n; ++i) pb[i] = b[point(i)];
  petsc_check(VecRestoreArray(s.b, &pb), "VecRestoreArray");
  PetscScalar* px = nullptr;
  petsc_check(VecGetArray(s.x, &px), "VecGetArray");
  for (PetscInt i = 0; i < s.n; ++i) px[i] = x[point(i)];
  petsc_check(VecRestoreArray(s.x, &px), "VecRestoreArray");
  if (s.convergence) s.convergence->start = -1.0;
  petsc_check(KSPSolve(s.ksp, s.b, s.x), "KSPSolve");
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  KSPGetConvergedReason(s.ksp, &reason);
  int earlier = 0;  // iterations of a first try with a kept preconditioner that did not serve
  if (s.kept && reason < 0) {
    // The preconditioner of an earlier matrix (set_matrix's keep_preconditioner) did not reach
    // the tolerance in its iterations: built for this matrix, and the solve again from the
    // same initial guess, with the solver's own iteration limit.
    PetscInt its = 0;
    KSPGetIterationNumber(s.ksp, &its);
    earlier = static_cast<int>(its);
    if (++rebuilt_ == 1 || rebuilt_ % 100 == 0) {
      log().info(
          "linear solver '{}': a kept preconditioner did not converge in {} iterations; "
          "rebuilt for its matrix; {} such solve(s) so far",
          name_, its, rebuilt_);
    }
    petsc_check(VecGetArray(s.x, &px), "VecGetArray");
    for (PetscInt i = 0; i < s.n; ++i) px[i] = x[point(i)];
    petsc_check(VecRestoreArray(s.x, &px), "VecRestoreArray");
    petsc_check(KSPSetReusePreconditioner(s.ksp, PETSC_FALSE), "KSPSetReusePreconditioner");
    petsc_check(KSPSetOperators(s.ksp, s.a, s.a), "KSPSetOperators");
    s.kept = false;
    s.fresh_iterations = 0;
    hold(rtol, s.max_iterations);
    if (s.convergence) s.convergence->start = -1.0;
    petsc_check(KSPSolve(s.ksp, s.b, s.x), "KSPSolve");
    KSPGetConvergedReason(s.ksp, &reason);
  }
  KSPType type = nullptr;
  petsc_check(KSPGetType(s.ksp, &type), "KSPGetType");
  const std::string method = type ? type : "";
  if ((reason == KSP_DIVERGED_BREAKDOWN || reason == KSP_DIVERGED_BREAKDOWN_BICG) &&
      method == KSPBCGS) {
    // BiCGStab breaks down where the shadow residual turns orthogonal to the new direction
    // (seen on the first step of a wall set moving impulsively in a fluid at rest); GMRES,
    // from the same initial guess, does not. The method is restored afterwards.
    if (breakdowns_++ == 0) {
      log().info(
          "linear solver '{}': BiCGStab broke down; GMRES takes over such solves (not "
          "logged again)",
          name_);
    }
    PCSide side = PC_RIGHT;
    KSPNormType norm_type = KSP_NORM_UNPRECONDITIONED;
    petsc_check(KSPGetPCSide(s.ksp, &side), "KSPGetPCSide");
    petsc_check(KSPGetNormType(s.ksp, &norm_type), "KSPGetNormType");
    petsc_check(VecGetArray(s.x, &px), "VecGetArray");
    for (PetscInt i = 0; i < s.n; ++i) px[i] = x[point(i)];
    petsc_check(VecRestoreArray(s.x, &px), "VecRestoreArray");
    petsc_check(KSPSetType(s.ksp, KSPGMRES), "KSPSetType");
    petsc_check(KSPSetPCSide(s.ksp, PC_RIGHT), "KSPSetPCSide");
    petsc_check(KSPSetNormType(s.ksp, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
    petsc_check(KSPSolve(s.ksp, s.b, s.x), "KSPSolve");
    KSPGetConvergedReason(s.ksp, &reason);
    petsc_check(KSPSetType(s.ksp, method.c_str()), "KSPSetType");
    petsc_check(KSPSetPCSide(s.ksp, side), "KSPSetPCSide");
    petsc_check(KSPSetNormType(s.ksp, norm_type), "KSPSetNormType");
  }
  LinearSolveResult r;
  PetscInt its = 0;
  KSPGetIterationNumber(s.ksp, &its);
  r.iterations = earlier + static_cast<int>(its);
  if (!s.kept) s.fresh_iterations = std::max(s.fresh_iterations, static_cast<int>(its));
  PetscReal norm = 0.0;
  KSPGetResidualNorm(s.ksp, &norm);
  r.residual = static_cast<double>(norm);
  r.converged = reason > 0;
  if (reason == KSP_DIVERGED_ITS && (++unconverged_ == 1 || unconverged_ % 100 == 0)) {
    log().warn(
        "linear solver '{}': stopped at its {} iterations short of its tolerance (rtol {:.1e}, "
        "residual norm {:.3e}); {} such solve(s) so far (max_iterations of its solver section)",
        name_, its, rtol, r.residual, unconverged_);
  }
  if (reason < 0 && reason != KSP_DIVERGED_ITS) {
    const char* why = "";
    KSPGetConvergedReasonString(s.ksp, &why);
    throw LinearSolveError("linear solver '" + name_ + "' diverged (PETSc reason " +
                               std::to_string(static_cast<int>(reason)) + ", " + why + ")",
                           reason == KSP_DIVERGED_PC_FAILED);
  }
  if (measures_initial_residual()) {
    // The test's norm at iteration 0 (a solve that BiCGStab broke down in started GMRES from
    // the same guess: the same norm). GMRES returns a zero residual on entry untested: then
    // the final norm, at iteration 0, is it. (A non-finite initial residual or a failed
    // preconditioner skips the test too, but ends in the divergence thrown above.)
    const PetscReal start = s.convergence->start;
    if (start >= 0.0) {
      r.initial_residual = static_cast<double>(start);
    } else if (its == 0) {
      r.initial_residual = r.residual;
    } else {
      throw Error("linear solver '" + name_ + "': the Krylov method did not test its initial " +
                  "residual");
    }
  }
  const PetscScalar* cx = nullptr;
  petsc_check(VecGetArrayRead(s.x, &cx), "VecGetArrayRead");
  for (PetscInt i = 0; i < s.n; ++i) x[point(i)] = cx[i];
  petsc_check(VecRestoreArrayRead(s.x, &cx), "VecRestoreArrayRead");
  if (layout_) layout_->exchange(x);
  return r;
}

}  // namespace carena::flow
