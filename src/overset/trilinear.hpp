// Trilinear (8-node isoparametric) map of a hexahedral cell and its inversion by Newton's
// method: x(u, v, w) = sum_n N_n(u, v, w) x_n with N_n the tensor products of (1 - s, s), node
// n = a + 2 b + 4 c at the parametric corner (a, b, c). The donor weights of a receptor at x
// are w_n = N_n(u, v, w), so phi(x) = sum_n w_n phi_n reproduces linear fields exactly and is
// second-order accurate for smooth ones (Thompson, Warsi & Mastin 1985, "Numerical Grid
// Generation", ch. 8; the Newton inversion is the standard one of overset donor search, e.g.
// Meakin, "Composite overset structured grids", Handbook of Grid Generation 1999, ch. 11).
#pragma once

#include <Eigen/Dense>
#include <array>

namespace carena::overset {

using CellPoints = std::array<Eigen::Vector3d, 8>;

struct Inversion {
  Eigen::Vector3d uvw{0.5, 0.5, 0.5};
  bool converged = false;
  int iterations = 0;
};

std::array<double, 8> trilinear_weights(const Eigen::Vector3d& uvw);
Eigen::Vector3d trilinear_map(const CellPoints& x, const Eigen::Vector3d& uvw);
/// d x / d (u, v, w): column m is d x / d u_m.
Eigen::Matrix3d trilinear_jacobian(const CellPoints& x, const Eigen::Vector3d& uvw);

/// Solves x(u, v, w) = p by damped Newton iterations from `start` until the parametric
/// correction is below `tol` (max norm), or below the round-off of the coordinates,
/// 64 eps max|x| / h (h the cell's shortest edge), where that is larger. The parametric coordinates
/// are kept within
/// [-limit, 1 + limit] so that points far outside the cell return a bounded estimate (with
/// converged = false when they cannot be reached), which a stencil walk uses as a direction.
Inversion invert_trilinear(const CellPoints& x, const Eigen::Vector3d& p,
                           const Eigen::Vector3d& start = Eigen::Vector3d(0.5, 0.5, 0.5),
                           double tol = 1e-12, int max_iterations = 40, double limit = 8.0);

/// True when u, v, w all lie in [-eps, 1 + eps].
bool inside_unit_cube(const Eigen::Vector3d& uvw, double eps);

/// Volume of the cell measured by the Jacobian determinant at its centre (exact for
/// parallelepipeds; the comparison measure of the implicit hole cut).
double cell_volume(const CellPoints& x);

}  // namespace carena::overset
