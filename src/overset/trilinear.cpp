#include "overset/trilinear.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace carena::overset {

std::array<double, 8> trilinear_weights(const Eigen::Vector3d& uvw) {
  const double u = uvw.x(), v = uvw.y(), w = uvw.z();
  const std::array<double, 2> a{1.0 - u, u}, b{1.0 - v, v}, c{1.0 - w, w};
  std::array<double, 8> n{};
  for (std::size_t m = 0; m < 8; ++m) n[m] = a[m & 1] * b[(m >> 1) & 1] * c[(m >> 2) & 1];
  return n;
}

Eigen::Vector3d trilinear_map(const CellPoints& x, const Eigen::Vector3d& uvw) {
  const auto n = trilinear_weights(uvw);
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t m = 0; m < 8; ++m) p += n[m] * x[m];
  return p;
}

Eigen::Matrix3d trilinear_jacobian(const CellPoints& x, const Eigen::Vector3d& uvw) {
  const double u = uvw.x(), v = uvw.y(), w = uvw.z();
  const std::array<double, 2> a{1.0 - u, u}, b{1.0 - v, v}, c{1.0 - w, w};
  const std::array<double, 2> da{-1.0, 1.0};
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  for (std::size_t m = 0; m < 8; ++m) {
    const std::size_t ia = m & 1, ib = (m >> 1) & 1, ic = (m >> 2) & 1;
    j.col(0) += da[ia] * b[ib] * c[ic] * x[m];
    j.col(1) += a[ia] * da[ib] * c[ic] * x[m];
    j.col(2) += a[ia] * b[ib] * da[ic] * x[m];
  }
  return j;
}

Inversion invert_trilinear(const CellPoints& x, const Eigen::Vector3d& p,
                           const Eigen::Vector3d& start, double tol, int max_iterations,
                           double limit) {
  Inversion r;
  r.uvw = start;
  Eigen::Vector3d res = p - trilinear_map(x, r.uvw);
  double res_norm = res.norm();
  // The parametric coordinates cannot be resolved below the coordinates' own round-off,
  // eps |x| / h: a small cell far from the origin (a ship's near-wall cell at 100 m) stops
  // there, not at `tol`.
  double magnitude = p.cwiseAbs().maxCoeff();
  for (const auto& q : x) magnitude = std::max(magnitude, q.cwiseAbs().maxCoeff());
  for (r.iterations = 1; r.iterations <= max_iterations; ++r.iterations) {
    const Eigen::Matrix3d jac = trilinear_jacobian(x, r.uvw);
    const Eigen::PartialPivLU<Eigen::Matrix3d> lu(jac);
    if (!(std::abs(lu.determinant()) > 0.0)) return r;  // singular (collapsed) cell
    if (r.iterations == 1) {
      const double h = jac.colwise().norm().minCoeff();
      if (h > 0.0)
        tol = std::max(tol, 64.0 * std::numeric_limits<double>::epsilon() * magnitude / h);
    }
    Eigen::Vector3d step = lu.solve(res);
    if (!step.allFinite()) return r;
    if (step.cwiseAbs().maxCoeff() < tol) {  // converged: take the last correction in full
      r.uvw += step;
      r.converged = (r.uvw.array() > -limit).all() && (r.uvw.array() < 1.0 + limit).all();
      return r;
    }
    // Backtracking: halve the step while the residual grows (skewed cells, far points).
    double t = 1.0;
    Eigen::Vector3d trial;
    double trial_norm = 0.0;
    // Near the root, full steps: the residual may no longer decrease at round-off level.
    const bool near = step.cwiseAbs().maxCoeff() < 1e-4;
    for (int h = 0; h < 12; ++h) {
      trial = (r.uvw + t * step).cwiseMax(-limit).cwiseMin(1.0 + limit);
      trial_norm = (p - trilinear_map(x, trial)).norm();
      if (near || trial_norm <= res_norm) break;
      t *= 0.5;
    }
    const double change = (trial - r.uvw).cwiseAbs().maxCoeff();
    r.uvw = trial;
    res = p - trilinear_map(x, r.uvw);
    res_norm = trial_norm;
    if (change < tol) return r;  // a damped or clamped step that stalls did not reach p
  }
  return r;
}

bool inside_unit_cube(const Eigen::Vector3d& uvw, double eps) {
  return (uvw.array() >= -eps).all() && (uvw.array() <= 1.0 + eps).all();
}

double cell_volume(const CellPoints& x) {
  return std::abs(trilinear_jacobian(x, Eigen::Vector3d(0.5, 0.5, 0.5)).determinant());
}

}  // namespace carena::overset
