#include "flow/momentum.hpp"

#include <algorithm>
#include <cmath>

namespace carena::flow {

namespace {
std::size_t uz(long v) {
  return static_cast<std::size_t>(v);
}
}  // namespace

MomentumAssembler::MomentumAssembler(const Geometry& geometry, const BoundaryMap& boundaries)
    : geo_(geometry), bcs_(boundaries) {}

void MomentumAssembler::assemble(const MomentumInputs& in, int c, const ComponentState& s,
                                 SparseRows* matrix, std::vector<double>& rhs) const {
  const std::size_t n = geo_.layout().size();
  RowSink a{matrix};
  if (matrix) matrix->reset(n, bcs_.overset() != nullptr ? bcs_.overset()->columns() : n);
  rhs.assign(n, 0.0);
  const Layout& lay = geo_.layout();
  for (std::size_t q = 0; q < n; ++q) {
    if (!lay.owned(q)) continue;  // a copy: its owner's row
    a.begin_row(q);
    if (bcs_.replaced(q)) {  // an overset interpolation (rhs 0) or a hole (u = 0)
      bcs_.overset()->add_row(q, a);
    } else if (bcs_.is_boundary(q)) {
      boundary_row(in, c, s, q, a, rhs[q]);
    } else {
      interior_row(in, c, s, q, a, rhs[q]);
    }
  }
  if (matrix) matrix->finish();
}

void MomentumAssembler::interior_row(const MomentumInputs& in, int c, const ComponentState& s,
                                     std::size_t n, RowSink& a, double& rhs) const {
  const Layout& lay = geo_.layout();
  const auto p = lay.ijk(n);
  const double jinv = 1.0 / geo_.jacobian()[n];
  a.add(static_cast<long>(n), in.bdf[0] / in.dt);
  rhs = -(in.bdf[1] * (*s.previous)[n] + in.bdf[2] * (*s.previous2)[n]) / in.dt;
  if (s.source) rhs += (*s.source)[n];
  const auto& pr = *s.pressure;
  for (int j = 0; j < 3; ++j) {
    if (lay.flat(p.block, j)) continue;  // every difference across it is zero
    // pressure gradient, central
    const auto up = uz(lay.neighbour(p, j, 1)), dn = uz(lay.neighbour(p, j, -1));
    rhs -= jinv * geo_.b(j, c)[n] * 0.5 * (pr[up] - pr[dn]);
  }
  if (a.rows) add_convection_diffusion(geo_, in.scheme, *in.contravariant, *in.nu, n, a);
}

void MomentumAssembler::boundary_row(const MomentumInputs& in, int c, const ComponentState& s,
                                     std::size_t n, RowSink& a, double& rhs) const {
  const Layout& lay = geo_.layout();
  const auto& bp = bcs_.points()[uz(bcs_.point_of(n))];
  const auto& bc = bcs_.conditions()[static_cast<std::size_t>(bp.condition)];
  const auto p = lay.ijk(n);
  const long n1 = lay.neighbour(p, bp.direction, bp.inward);
  const long n2 = lay.neighbour(p, bp.direction, 2 * bp.inward);
  const Eigen::Vector3d x = geo_.point(n);
  const Eigen::Vector3d value = bc.velocity ? bc.velocity(x, in.time) : Eigen::Vector3d::Zero();
  const auto dirichlet = [&](double v) {
    a.add(static_cast<long>(n), 1.0);
    rhs = v;
  };
  // d u / d n = 0 at second order (first order with two points), scaled by `w`
  const auto zero_gradient = [&](double w) {
    if (n2 >= 0) {
      a.add(static_cast<long>(n), 1.5 * w);
      a.add(n1, -2.0 * w);
      a.add(n2, 0.5 * w);
    } else {
      a.add(static_cast<long>(n), w);
      a.add(n1, -w);
    }
  };
  // An extrapolated point with a zero-gradient pressure carries the outflow's mass-balance shift
  // (Projection::balance_outflow): u_b = extrapolation + shift n, so `diag * shift n_c` joins the
  // right-hand side of a row whose u_b coefficient is diag.
  const double shift =
      bp.balances_outflow() ? in.outflow_shift * (geo_.rotation() * bp.normal)[c] : 0.0;
  const double zg = n2 >= 0 ? 1.5 : 1.0;  // u_b coefficient of zero_gradient(1)
  switch (bc.kind) {
    case grid::BoundaryKind::Outflow:
      if (bc.convective) {
        const double h = (geo_.point(uz(n1)) - x).norm();
        a.add(static_cast<long>(n), in.bdf[0] / in.dt);
        zero_gradient(bc.convective_speed / h);
        rhs = -(in.bdf[1] * (*s.previous)[n] + in.bdf[2] * (*s.previous2)[n]) / in.dt +
              (in.bdf[0] / in.dt + zg * bc.convective_speed / h) * shift;
      } else if (n2 >= 0) {
        a.add(static_cast<long>(n), 1.0);
        a.add(n1, -2.0);
        a.add(n2, 1.0);
        rhs = shift;
      } else {
        zero_gradient(1.0);
        rhs = shift;
      }
      return;
    case grid::BoundaryKind::Symmetry:
      if (std::abs(bp.normal[c]) > 0.5) {
        dirichlet(0.0);
      } else {
        zero_gradient(1.0);
      }
      return;
    case grid::BoundaryKind::FarField: {
      // velocity_response() mirrors these rows
      const bool inflow = !bp.extrapolated;
      a.add(static_cast<long>(n), inflow ? 1.0 : 0.0);
      zero_gradient(inflow ? 0.0 : 1.0);
      rhs = inflow ? value[c] : zg * shift;
      return;
    }
    case grid::BoundaryKind::Wall:
      // a wall moves with the grid; its `velocity` is relative to it
      dirichlet(value[c] + (in.grid_velocity ? (*in.grid_velocity)[uz(c)][n] : 0.0));
      return;
    default: dirichlet(value[c]); return;
  }
}

}  // namespace carena::flow
