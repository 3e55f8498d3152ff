// FlowSolver's momentum stage: the three components' equations assembled and solved (together
// where they share a matrix: SharedMatrixSolver), the momentum residual, and the stress term of
// a variable viscosity.
#include <fmt/format.h>

#include <Eigen/Core>
#include <cmath>

#include "core/error.hpp"
#include "flow/flow_solver.hpp"

namespace carena::flow {

void FlowSolver::add_transposed_stress() {
  // d(nu)/dx_k du_k/dx_c: the divergence of nu (grad u)^T less nu d(div u)/dx_c, which is zero
  // for a divergence-free field; in this form a uniform viscosity adds exactly nothing.
  // Nodal derivatives by central differences, d/dx_c = (1/J) b^l_c D_l.
  const Layout& lay = geo_.layout();
  const std::size_t n = lay.size();
  for (std::size_t c = 0; c < 3; ++c) stress_source_[c] = total_source_[c];
  for (std::size_t q = 0; q < n; ++q) {
    if (!lay.owned(q) || !bcs_.solved(q)) continue;
    const Ijk p = lay.ijk(q);
    Eigen::Matrix3d du = Eigen::Matrix3d::Zero();   // du(k, l) = D_l u_k
    Eigen::Vector3d dnu = Eigen::Vector3d::Zero();  // D_l nu
    for (int l = 0; l < 3; ++l) {
      if (lay.flat(p.block, l)) continue;
      const auto up = static_cast<std::size_t>(lay.neighbour(p, l, 1));
      const auto dn = static_cast<std::size_t>(lay.neighbour(p, l, -1));
      dnu[l] = 0.5 * (nu_[up] - nu_[dn]);
      for (int k = 0; k < 3; ++k) {
        const auto& uk = u_[static_cast<std::size_t>(k)];
        du(k, l) = 0.5 * (uk[up] - uk[dn]);
      }
    }
    const Eigen::Matrix3d binv = geo_.cartesian_derivatives(q);
    const Eigen::Vector3d grad_nu = binv.transpose() * dnu;  // d(nu)/dx_k
    const Eigen::Matrix3d grad_u = du * binv;                // du_k/dx_c
    const Eigen::Vector3d extra = grad_u.transpose() * grad_nu;
    for (std::size_t c = 0; c < 3; ++c) stress_source_[c][q] += extra[static_cast<int>(c)];
  }
}

LinearSolveCounts FlowSolver::linear_solve_counts() const {
  LinearSolveCounts counts;
  const auto add = [&](const LinearSolver& s) {
    counts.unconverged += s.unconverged();
    counts.breakdowns += s.breakdowns();
    counts.rebuilt += s.rebuilt();
  };
  for (const auto& s : momentum_solvers_) {
    if (s) add(*s);
  }
  if (shared_momentum_) {
    counts.unconverged += shared_momentum_->unconverged();
    counts.breakdowns += shared_momentum_->breakdowns();
    counts.rebuilt += shared_momentum_->rebuilt();
  }
  if (projection_) add(projection_->solver());
  return counts;
}

void FlowSolver::solve_momentum() {
  // (kept between calls: three n-sized right-hand sides allocated and freed each outer iteration
  // would fault their pages in anew)
  auto& rhs = momentum_rhs_;
  std::vector<double> ax;
  // `residual`: this rank's sum of squares; `measured`: the solvers' own, over every rank
  double residual = 0.0, measured = 0.0, scale = 0.0, reference = 0.0;
  report_.momentum_iterations = 0;
  if (variable_viscosity_) add_transposed_stress();
  // A step's later outer iterations change the matrix little where the viscosity is fixed
  // (only the convecting fluxes move): with lag_preconditioner they keep the first one's
  // factorization, and the solve is held to rtol with the new matrix. An eddy viscosity
  // changes the diffusion between outer iterations; on the SST foil's C-grid (cells of
  // aspect ratio 10^4) the kept factors stalled BiCGStab.
  const bool keep =
      settings_.momentum.lag_preconditioner && report_.outer > 0 && !variable_viscosity_;
  // the three components in one solve where they share the matrix (shared_momentum_)
  const bool together = shared_momentum_ != nullptr;
  for (int c = 0; c < 3; ++c) {
    const auto uc = static_cast<std::size_t>(c);
    ComponentState s{&u_old_[uc], &u_old2_[uc], &p_,
                     variable_viscosity_ ? &stress_source_[uc] : &total_source_[uc]};
    const bool same_matrix = c > 0 && !has_symmetry_;
    momentum_.assemble(inputs_, c, s, same_matrix ? nullptr : &rows_, rhs[uc]);
    for (const double b : rhs[uc]) scale += b * b;
    if (report_.outer == 0 && step_ > 0 && settings_.extrapolate) {
      // the reference: the residual of the last step's velocity
      rows_.multiply(overset_.columns_of(u_old_[uc], extended_), ax);
      for (std::size_t q = 0; q < ax.size(); ++q)
        reference += (ax[q] - rhs[uc][q]) * (ax[q] - rhs[uc][q]);
    }
    if (together) {
      if (c == 0) shared_momentum_->set_matrix(rows_, keep);
      continue;
    }
    LinearSolver& solver = same_matrix ? *momentum_solvers_[0] : *momentum_solvers_[uc];
    if (!same_matrix) solver.set_matrix(rows_, keep);
    // The residual of the velocity before the solve: the Krylov method's own initial residual
    // where it measures the true one (BiCGStab and GMRES as set up), else one product here.
    const bool by_solver = solver.measures_initial_residual();
    if (!by_solver) {
      // over several ranks the overset rows' remote donors follow the stored points
      rows_.multiply(overset_.columns_of(u_[uc], extended_), ax);
      for (std::size_t q = 0; q < ax.size(); ++q)
        residual += (ax[q] - rhs[uc][q]) * (ax[q] - rhs[uc][q]);
    }
    const auto r = solver.solve(rhs[uc], u_[uc]);
    if (by_solver) measured += r.initial_residual * r.initial_residual;
    report_.momentum_iterations += r.iterations;
  }
  if (together) {
    const auto results =
        shared_momentum_->solve({&rhs[0], &rhs[1], &rhs[2]}, {&u_[0], &u_[1], &u_[2]});
    for (const auto& r : results) {
      measured += r.initial_residual * r.initial_residual;
      report_.momentum_iterations += r.iterations;
    }
  }
  residual = std::sqrt(geo_.layout().sum(residual) + measured);
  scale = std::sqrt(geo_.layout().sum(scale));
  if (!std::isfinite(residual)) {
    check_fields("before the momentum solve");
    throw NumericalError(fmt::format(
        "flow diverged at step {} (t = {}), outer iteration {}, block(s) '{}': the momentum "
        "residual is not finite",
        step_ + 1, inputs_.time, report_.outer + 1, block_name_));
  }
  reference = std::sqrt(geo_.layout().sum(reference));
  if (report_.outer == 0) first_residual_ = std::max(residual, reference);
  // Relative to the first outer iteration; a residual below what the momentum solver's own
  // tolerance leaves of the right-hand side (a converged steady state) counts as converged.
  const double floor = std::max(1e-12, settings_.momentum.rtol) * scale;
  report_.momentum_residual = residual <= floor ? 0.0 : residual / std::max(first_residual_, floor);
}

}  // namespace carena::flow
