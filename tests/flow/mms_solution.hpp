// A manufactured, unsteady, three-dimensional, divergence-free solution of the incompressible
// Navier-Stokes equations (Roache 2002, J. Fluids Eng. 124, 4-10) and a skewed, stretched
// curvilinear grid of the unit cube to verify the solver's order of accuracy on.
//   u = U + f(t) (a sin X cos Y cos Z, b cos X sin Y cos Z, c cos X cos Y sin Z),
//   p = f(t) sin X cos Y sin Z / 2,  X = k_x x + 0.3, Y = k_y y + 0.2, Z = k_z z + 0.1,
//   f(t) = 1 + sin(2 t) / 2, divergence-free for a k_x + b k_y + c k_z = 0; U a uniform stream
//   (zero by default).
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "flow/boundary.hpp"
#include "flow/flow_solver.hpp"
#include "flow/geometry.hpp"
#include "grid/block.hpp"

namespace carena::flow::test {

struct Manufactured {
  Eigen::Vector3d k{2.0, 2.0, 2.0};  ///< wavenumbers k_x, k_y, k_z
  double nu = 0.01;
  Eigen::Vector3d amp{1.0, 1.0, -2.0};    ///< a, b, c: amp . k = 0
  Eigen::Vector3d stream{0.0, 0.0, 0.0};  ///< U

  Eigen::Vector3d velocity(const Eigen::Vector3d& x, double t) const;
  /// G(c, k) = d u_c / d x_k.
  Eigen::Matrix3d velocity_gradient(const Eigen::Vector3d& x, double t) const;
  double pressure(const Eigen::Vector3d& x, double t) const;
  Eigen::Vector3d pressure_gradient(const Eigen::Vector3d& x, double t) const;
  /// S = du/dt + (u.grad)u - nu lap u + grad p.
  Eigen::Vector3d source(const Eigen::Vector3d& x, double t) const;
};

/// A block of n^3 points named `name`, point (i, j, k) at map(xi, eta, zeta) with each of the
/// three running from 0 to 1 over the block's points; no patches.
grid::Block mapped_cube(const std::string& name, int n,
                        const std::function<Eigen::Vector3d(double, double, double)>& map);

/// n^3 points on the unit cube, stretched toward x = 0 and y = 0 and sheared/warped so that no
/// grid line is straight or orthogonal inside. Every face is a "mms" patch.
grid::Block skewed_cube(int n);

/// The convecting velocity U^j / J = b^j . u / J of m's velocity at time t at every stored
/// point (what flow::ScalarStep takes).
std::array<std::vector<double>, 3> contravariant(const Geometry& geometry, const Manufactured& m,
                                                 double t);

/// The manufactured velocity and pressure imposed on the "mms" patches (an inflow with an
/// imposed pressure).
template <class Solution>
BoundaryCondition imposed_condition(const Solution& m) {
  BoundaryCondition bc;
  bc.patch = "mms";
  bc.kind = grid::BoundaryKind::Inflow;
  bc.velocity = [m](const Eigen::Vector3d& x, double t) { return m.velocity(x, t); };
  bc.pressure = [m](const Eigen::Vector3d& x, double t) { return m.pressure(x, t); };
  bc.pressure_condition = PressureCondition::Dirichlet;
  return bc;
}

/// `solver` started from m's fields at t = 0, with m's source term.
template <class Solution>
void start_from(FlowSolver& solver, const Solution& m) {
  solver.set_initial([m](const Eigen::Vector3d& x, double t) { return m.velocity(x, t); },
                     [m](const Eigen::Vector3d& x, double t) { return m.pressure(x, t); }, 0.0);
  solver.set_source_function([m](const Eigen::Vector3d& x, double t) { return m.source(x, t); });
}

}  // namespace carena::flow::test
