#include "flow/scalar_transport.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "flow/overset_rows.hpp"

namespace carena::flow {

namespace {
std::size_t uz(long v) {
  return static_cast<std::size_t>(v);
}
}  // namespace

ScalarTransport::ScalarTransport(std::string name, const Geometry& geometry,
                                 const BoundaryMap& boundaries,
                                 const std::vector<ScalarBoundary>& conditions,
                                 LinearSolverSettings settings)
    : geo_(geometry),
      bcs_(boundaries),
      name_(std::move(name)),
      conditions_(conditions),
      solver_(name_, std::move(settings)) {
  solver_.set_layout(geo_.layout());
  const std::size_t n = geo_.layout().size();
  phi_.assign(n, 0.0);
  phi_old_.assign(n, 0.0);
  phi_old2_.assign(n, 0.0);
  point_.resize(bcs_.points().size());
  for (std::size_t b = 0; b < bcs_.points().size(); ++b) {
    const BoundaryPoint& bp = bcs_.points()[b];
    const BoundaryCondition& bc = bcs_.conditions()[static_cast<std::size_t>(bp.condition)];
    int found = -1;
    for (std::size_t c = 0; c < conditions_.size(); ++c) {
      if (conditions_[c].patch == bc.patch) found = static_cast<int>(c);
    }
    if (found >= 0) {
      auto kind = conditions_[static_cast<std::size_t>(found)].kind;
      if (kind == ScalarBoundary::Kind::Inflow) {
        kind = bp.extrapolated ? ScalarBoundary::Kind::ZeroGradient : ScalarBoundary::Kind::Value;
      }
      point_[b] = {kind, found};
    } else if (bp.extrapolated || bc.kind == grid::BoundaryKind::Symmetry) {
      point_[b] = {ScalarBoundary::Kind::ZeroGradient, -1};
    } else {
      throw Error("scalar '" + name_ + "': the flow boundary patch '" + bc.patch + "' (" +
                  grid::to_string(bc.kind) +
                  ") has no condition for it; give a value or a zero gradient");
    }
  }
}

void ScalarTransport::set(const ScalarFunction& f, double t) {
  for (std::size_t q = 0; q < phi_.size(); ++q) phi_[q] = f ? f(geo_.point(q), t) : 0.0;
  phi_old_ = phi_;
  phi_old2_ = phi_;
}

void ScalarTransport::advance() {
  phi_old2_ = phi_old_;
  phi_old_ = phi_;
}

LinearSolveResult ScalarTransport::solve(const ScalarStep& in) {
  const Layout& lay = geo_.layout();
  const std::size_t n = lay.size();
  std::vector<double> rhs(n, 0.0);
  const OversetRows* overset = bcs_.overset();
  rows_.reset(n, overset != nullptr ? overset->columns() : n);
  solver_.set_extra_columns(overset != nullptr ? &overset->remote_unknowns() : nullptr);
  RowSink a{&rows_};
  for (std::size_t q = 0; q < n; ++q) {
    if (!lay.owned(q)) continue;  // a copy: its owner's row
    a.begin_row(q);
    if (bcs_.replaced(q)) {  // an overset interpolation (rhs 0) or a hole (phi = its value)
      bcs_.overset()->add_row(q, a);
      if (bcs_.overset()->frozen(q)) rhs[q] = hole_value_;
      continue;
    }
    const long b = bcs_.point_of(q);
    if (b >= 0) {
      const Point& pt = point_[uz(b)];
      const BoundaryPoint& bp = bcs_.points()[uz(b)];
      if (pt.kind == ScalarBoundary::Kind::Value) {
        const ScalarBoundary& c = conditions_[static_cast<std::size_t>(pt.condition)];
        a.add(static_cast<long>(q), 1.0);
        rhs[q] = c.field ? (*c.field)[q] : c.value ? c.value(geo_.point(q), in.time) : 0.0;
      } else {
        const auto p = lay.ijk(q);
        const long n1 = lay.neighbour(p, bp.direction, bp.inward);
        const long n2 = lay.neighbour(p, bp.direction, 2 * bp.inward);
        // positive: the second-order extrapolation (4 phi1 - phi2) / 3 only where the
        // iterate keeps it non-negative, phi0 = phi1 elsewhere (the n2 entry stays in the
        // pattern with a zero weight)
        if (n2 >= 0 && in.positive && 4.0 * phi_[uz(n1)] < phi_[uz(n2)]) {
          a.add(static_cast<long>(q), 1.0);
          a.add(n1, -1.0);
          a.add(n2, 0.0);
        } else if (n2 >= 0) {
          a.add(static_cast<long>(q), 1.5);
          a.add(n1, -2.0);
          a.add(n2, 0.5);
        } else {
          a.add(static_cast<long>(q), 1.0);
          a.add(n1, -1.0);
        }
      }
      continue;
    }
    double d = in.destruction ? (*in.destruction)[q] : 0.0;
    double history = -(in.bdf[1] * phi_old_[q] + in.bdf[2] * phi_old2_[q]) / in.dt;
    if (in.positive && history < 0.0) {
      // BDF2's history term turns negative where phi fell by more than 4 over the last step:
      // it enters as a rate on the diagonal, -history / phi at the iterate, which at
      // convergence (iterate = solution) is the same equation. An iterate at or near zero
      // caps the rate at 1e3 / dt (where the plain equation's solution would be negative).
      d -= history / std::max(phi_[q], -1e-3 * history * in.dt);
      history = 0.0;
    }
    a.add(static_cast<long>(q), in.bdf[0] / in.dt + d);
    rhs[q] = history;
    if (in.production) rhs[q] += (*in.production)[q];
    add_convection_diffusion(geo_, in.scheme, *in.contravariant, *in.diffusivity, q, a);
  }
  rows_.finish();
  std::vector<double> ax;
  std::vector<double> extended;  // other ranks' donors after the stored points
  rows_.multiply(overset != nullptr ? overset->columns_of(phi_, extended) : phi_, ax);
  double r2 = 0.0, b2 = 0.0;
  for (std::size_t q = 0; q < n; ++q) {
    if (!lay.owned(q)) continue;
    r2 += (ax[q] - rhs[q]) * (ax[q] - rhs[q]);
    b2 += rhs[q] * rhs[q];
  }
  start_residual_ = std::sqrt(lay.sum(r2));
  rhs_norm_ = std::sqrt(lay.sum(b2));
  solver_.set_matrix(rows_);
  const LinearSolveResult r = solver_.solve(rhs, phi_);
  lay.exchange(phi_);
  return r;
}

}  // namespace carena::flow
