// Assembly of the implicit momentum equation for one velocity component at every stored point
// (node-based finite differences in generalized curvilinear coordinates, docs/numerics.md):
//   (g0 u + g1 u^n + g2 u^(n-1))/dt + (U^j/J) du/dxi^j - (1/J) d/dxi^j(nu g^{jl} du/dxi^l)
//     = -(1/J) b^j_c dp/dxi^j + S_c
// BDF coefficients (g0, g1, g2); U^j = b^j_k (u_k - xdot_k) from the latest outer iterate
// (Picard); convection by second-order upwind or fourth-order upwind-biased differences in
// each index direction, central next to a boundary; viscous terms second-order central,
// including the non-orthogonal cross terms. Boundary points get their condition's row.
#pragma once

#include <array>
#include <vector>

#include "flow/boundary.hpp"
#include "flow/geometry.hpp"
#include "flow/sparse_rows.hpp"
#include "flow/transport_stencil.hpp"

namespace carena::flow {

struct MomentumInputs {
  double dt = 1.0;
  std::array<double, 3> bdf{1.0, -1.0, 0.0};
  double time = 0.0;                        ///< t^(n+1)
  const std::vector<double>* nu = nullptr;  ///< kinematic viscosity per point
  const std::array<std::vector<double>, 3>* contravariant = nullptr;  ///< U^j / J per point
  ConvectionScheme scheme = ConvectionScheme::SecondOrderUpwind;
  /// Normal velocity added to extrapolated zero-gradient-pressure boundary points so that the
  /// outflow balances the inflow (Projection::balance_outflow) [m/s].
  double outflow_shift = 0.0;
  /// Grid velocity per point on a moving grid (null: static); walls move with it.
  const std::array<std::vector<double>, 3>* grid_velocity = nullptr;
};

struct ComponentState {
  const std::vector<double>* previous = nullptr;   ///< u_c^n
  const std::vector<double>* previous2 = nullptr;  ///< u_c^(n-1)
  const std::vector<double>* pressure = nullptr;
  const std::vector<double>* source = nullptr;  ///< S_c per point (may be null)
};

class MomentumAssembler {
 public:
  MomentumAssembler(const Geometry& geometry, const BoundaryMap& boundaries);
  /// Fills `matrix` (unless null) and `rhs` for component c (0, 1, 2). The matrix differs
  /// between components only in the rows of symmetry points.
  void assemble(const MomentumInputs& in, int c, const ComponentState& s, SparseRows* matrix,
                std::vector<double>& rhs) const;

 private:
  void interior_row(const MomentumInputs& in, int c, const ComponentState& s, std::size_t n,
                    RowSink& a, double& rhs) const;
  void boundary_row(const MomentumInputs& in, int c, const ComponentState& s, std::size_t n,
                    RowSink& a, double& rhs) const;
  const Geometry& geo_;
  const BoundaryMap& bcs_;
};

}  // namespace carena::flow
