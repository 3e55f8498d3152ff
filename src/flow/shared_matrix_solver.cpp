#include "flow/shared_matrix_solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "core/error.hpp"
#include "core/log.hpp"
#include "flow/shared_matrix_kernels.hpp"

namespace carena::flow {

bool SharedMatrixSolver::applies(const LinearSolverSettings& settings,
                                 const std::vector<std::string>& prefixes) {
  if (!settings.fused || settings.ksp != "bcgs" || settings.pc != "bjacobi") return false;
  return std::none_of(prefixes.begin(), prefixes.end(), petsc_options_given);
}

SharedMatrixSolver::SharedMatrixSolver(std::string name, LinearSolverSettings settings)
    : name_(std::move(name)), settings_(std::move(settings)), impl_(std::make_unique<Impl>()) {}

SharedMatrixSolver::~SharedMatrixSolver() = default;

void SharedMatrixSolver::reset() {
  impl_ = std::make_unique<Impl>();
}

std::array<LinearSolveResult, SharedMatrixSolver::lanes> SharedMatrixSolver::solve(
    const std::array<const std::vector<double>*, lanes>& b,
    const std::array<std::vector<double>*, lanes>& x, bool intermediate) {
  Impl& s = *impl_;
  if (s.last == nullptr) throw Error("linear solver '" + name_ + "': no matrix");
  const double rtol = intermediate && settings_.rtol_intermediate > 0.0
                          ? settings_.rtol_intermediate
                          : settings_.rtol;
  if (!s.factored) factor();
  // each unknown's stored point (the identity without a layout)
  std::vector<std::size_t> identity;
  if (!layout_) {
    identity.resize(s.n);
    std::iota(identity.begin(), identity.end(), std::size_t{0});
  }
  const std::vector<std::size_t>& points = layout_ ? layout_->owned_points() : identity;
  // The components with something to solve: a zero right-hand side from a zero guess (the third
  // component of a one-cell-thick grid) is solved as it stands, and the others are packed side
  // by side, so that every pass carries only them.
  std::array<int, L> idle{};
  for (std::size_t k = 0; k < L; ++k) {
    idle[k] = 1;
    for (std::size_t i = 0; i < s.n && idle[k] != 0; ++i)
      idle[k] = (*b[k])[points[i]] == 0.0 && (*x[k])[points[i]] == 0.0 ? 1 : 0;
  }
  if (layout_ && layout_->ranks() > 1) {
    MPI_Allreduce(MPI_IN_PLACE, idle.data(), static_cast<int>(L), MPI_INT, MPI_MIN,
                  layout_->comm());
  }
  std::array<std::size_t, L> lane_of{}, slot_of{};
  std::size_t active = 0;
  for (std::size_t k = 0; k < L; ++k) {
    if (idle[k] != 0) continue;
    slot_of[k] = active;
    lane_of[active++] = k;
  }
  for (std::size_t i = 0; i < s.n; ++i) {
    for (std::size_t j = 0; j < active; ++j) {
      s.b[active * i + j] = (*b[lane_of[j]])[points[i]];
      s.x[active * i + j] = (*x[lane_of[j]])[points[i]];
    }
  }
  s.x0 = s.x;
  std::array<Impl::State, L> state{};
  for (std::size_t k = 0; k < L; ++k) state[k].lane = idle[k] != 0 ? Lane::Converged : Lane::Active;
  // A kept preconditioner gets a few more iterations than the most a solve took with one built
  // for its own matrix (LinearSolver's rule); past them it is rebuilt and the lanes it failed
  // start again from their initial guess.
  const bool kept = s.kept;
  const int limit =
      kept ? std::min(settings_.max_iterations, 2 * s.fresh + 5) : settings_.max_iterations;
  s.run_active(active, state, lane_of, limit, rtol, settings_.atol, kept, name_);
  std::array<int, L> earlier{};  // iterations of a first try with kept factors, redone
  std::array<bool, L> redone{};
  const auto failed = [](const Impl::State& st) {
    return st.lane == Lane::Exhausted || st.lane == Lane::Diverged;
  };
  if (kept && std::any_of(state.begin(), state.end(), failed)) {
    if (++rebuilt_ == 1 || rebuilt_ % 100 == 0) {
      log().info(
          "linear solver '{}': a kept preconditioner did not converge in {} iterations; "
          "rebuilt for its matrix; {} such solve(s) so far",
          name_, limit, rebuilt_);
    }
    factor();
    for (std::size_t k = 0; k < L; ++k) {
      if (!failed(state[k])) continue;  // done: run() leaves it alone
      earlier[k] = state[k].its;
      redone[k] = true;
      state[k].lane = Lane::Active;
      const std::size_t j = slot_of[k];
      for (std::size_t i = 0; i < s.n; ++i) s.x[active * i + j] = s.x0[active * i + j];
    }
    s.run_active(active, state, lane_of, settings_.max_iterations, rtol, settings_.atol, false,
                 name_);
  }
  std::array<LinearSolveResult, L> out{};
  for (std::size_t k = 0; k < L; ++k) {
    const Impl::State& st = state[k];
    std::vector<double>& xk = *x[k];
    if (idle[k] != 0) {  // x = 0 solves A x = 0 (the residual 0, PETSc's answer too)
      out[k].converged = true;
      out[k].residual = out[k].initial_residual = 0.0;
      if (layout_) layout_->exchange(xk);
      continue;
    }
    const std::size_t j = slot_of[k];
    if (st.lane == Lane::Broken) {
      // PETSc from the same initial guess (BiCGStab, GMRES where that breaks down too)
      if (breakdowns_++ == 0) {
        log().info(
            "linear solver '{}': the three-component BiCGStab broke down; PETSc's KSP solves "
            "such components again (not logged again)",
            name_);
      }
      if (!s.fallback) {
        s.fallback = std::make_unique<LinearSolver>(name_ + "_fallback", settings_);
        if (layout_) s.fallback->set_layout(*layout_);
      }
      s.fallback->set_matrix(*s.last);
      for (std::size_t i = 0; i < s.n; ++i) xk[points[i]] = s.x0[active * i + j];
      // its own counts join this solver's (a stop at the limit, a breakdown into GMRES)
      const long stops = s.fallback->unconverged(), gmres = s.fallback->breakdowns();
      out[k] = s.fallback->solve(*b[k], xk, intermediate);
      unconverged_ += s.fallback->unconverged() - stops;
      breakdowns_ += s.fallback->breakdowns() - gmres;
      // (the iterations before the breakdown count too, where LinearSolver's own fallback from
      // BiCGStab to GMRES counts GMRES's alone)
      out[k].iterations += earlier[k] + st.its;
      out[k].initial_residual = st.start;
      continue;
    }
    for (std::size_t i = 0; i < s.n; ++i) xk[points[i]] = s.x[active * i + j];
    if (layout_) layout_->exchange(xk);
    out[k].iterations = earlier[k] + st.its;
    out[k].residual = st.norm;
    out[k].initial_residual = st.start;
    out[k].converged = st.lane == Lane::Converged;
    if (!kept || redone[k]) s.fresh = std::max(s.fresh, st.its);
    if (st.lane == Lane::Exhausted && (++unconverged_ == 1 || unconverged_ % 100 == 0)) {
      log().warn(
          "linear solver '{}': stopped at its {} iterations short of its tolerance (rtol {:.1e}, "
          "residual norm {:.3e}); {} such solve(s) so far (max_iterations of its solver section)",
          name_, st.its, rtol, st.norm, unconverged_);
    }
  }
  return out;
}

}  // namespace carena::flow
