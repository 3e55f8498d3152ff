#include "flow/projection.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "flow/petsc_session.hpp"

namespace carena::flow {

namespace {
std::size_t uz(long v) {
  return static_cast<std::size_t>(v);
}
/// Every block of the grid, on every rank, one stored plane thick in some periodic direction
/// (a 2D grid). Collective.
bool two_dimensional(const Layout& lay) {
  PetscSession::ensure();  // MPI (called before the pressure solver is made, which does too)
  int all = 1;
  for (int b = 0; b < lay.blocks(); ++b) {
    if (!lay.flat(b, 0) && !lay.flat(b, 1) && !lay.flat(b, 2)) all = 0;
  }
  MPI_Allreduce(MPI_IN_PLACE, &all, 1, MPI_INT, MPI_MIN, lay.comm());
  return all == 1;
}

}  // namespace

Projection::Projection(const Geometry& geometry, const BoundaryMap& boundaries,
                       LinearSolverSettings settings, bool conservative, bool full_system)
    : geo_(geometry),
      bcs_(boundaries),
      solver_("pressure", with_amg_choices(std::move(settings), boundaries.overset() != nullptr,
                                           two_dimensional(geometry.layout()))),
      conservative_(conservative),
      full_system_(full_system) {
  dp_.assign(geo_.layout().size(), 0.0);
  solver_.set_layout(geo_.layout());
  // Without a boundary that fixes the pressure, the correction's interior equations form a
  // pure Neumann problem (no boundary face carries p'), singular up to a constant: p' is held
  // at zero at the first interior point, whose continuity equation then follows from the
  // others and the (balanced) boundary fluxes. Holding a boundary point instead does not fix
  // the interior level, and the free constant then shows as a spurious gradient next to that
  // point (measured on a ring: outer iterations that never converge).
  // On several ranks: the first interior point of the lowest rank that has one.
  const Layout& lay = geo_.layout();
  if (!(lay.max(bcs_.pressure_fixed() ? 1.0 : 0.0) > 0.0)) {
    neumann_only_ = true;
    for (std::size_t q = 0; q < lay.size(); ++q) {
      if (!lay.owned(q) || !bcs_.solved(q)) continue;
      pinned_ = static_cast<long>(q);
      break;
    }
    const long none = std::numeric_limits<long>::max();
    if (lay.min(pinned_ >= 0 ? lay.rank() : none) != lay.rank()) pinned_ = -1;
    for (const auto& bp : bcs_.points()) {
      if (!bp.balances_outflow()) continue;
      const auto n1 = uz(lay.neighbour(lay.ijk(bp.node), bp.direction, bp.inward));
      if (bcs_.is_boundary(n1)) continue;  // an edge point: no interior face
      const Eigen::Vector3d b(geo_.b(bp.direction, 0)[bp.node], geo_.b(bp.direction, 1)[bp.node],
                              geo_.b(bp.direction, 2)[bp.node]);
      balance_area_ += b.norm();
    }
    balance_area_ = lay.sum(balance_area_);
  }
  for (int b = 0; b < lay.blocks(); ++b) {
    for (int d = 0; d < 3; ++d) {
      auto& ring = upper_ring_[uz(d)];
      ring.resize(std::max(ring.size(), lay.stride(b, d)));
      for (int l = 0; l < 3; ++l) {
        if (l != d && !geo_.orthogonal(b, d, l)) cross_terms_ = true;
      }
    }
  }
  find_closed_loops();
  label_fringe_regions();
  build_matrix();
}

double Projection::balance_outflow(std::array<std::vector<double>, 3>& u,
                                   const std::vector<double>& p, double a) const {
  if (!(balance_area_ > 0.0)) return 0.0;
  // The interior faces cancel in the sum: what is left is the net outward boundary flux.
  const auto div = divergence(u, p, a);
  double net = 0.0;
  for (double v : div) net += v;
  net = geo_.layout().sum(net);
  const double delta = -net / balance_area_;
  for (const auto& bp : bcs_.points()) {
    if (!bp.balances_outflow()) continue;
    const Eigen::Vector3d n = geo_.rotation() * bp.normal;  // the normal where the grid is now
    for (int c = 0; c < 3; ++c) u[static_cast<std::size_t>(c)][bp.node] += delta * n[c];
  }
  for (auto& c : u) geo_.layout().exchange(c);
  return delta;
}

double Projection::contravariant(const std::array<std::vector<double>, 3>& u, int d,
                                 std::size_t q) const {
  return geo_.b(d, 0)[q] * u[0][q] + geo_.b(d, 1)[q] * u[1][q] + geo_.b(d, 2)[q] * u[2][q];
}

double Projection::half_face_shift(const std::array<std::vector<double>, 3>& u,
                                   const std::array<std::vector<double>, 3>& flux_at, std::size_t m,
                                   int d, int s) const {
  // The face between q = m - s e_d and the boundary point m lies half a cell inward of m; the
  // normal flux there differs from m's by -s/2 dF_d/dxi_d, and continuity gives
  // dF_d/dxi_d = -sum_t dF_t/dxi_t (the divergence along the boundary's tangential directions).
  // Along a tangential direction t in which m's whole line is of one condition, closed on itself
  // or ending at edges of that condition (find_closed_loops: an O-grid's wall around the body;
  // a manufactured velocity on every face), that divergence is
  // integrated over the cell from m to q by the trapezoidal rule, (D_t(m) + D_t(q)) / 2: the
  // face's flux then carries the error +(h^2/8) d2F/dxi2 of every interior face (the mean of
  // two nodal fluxes), and the first continuity cell is second order. Along any other direction
  // the Taylor step from m alone, D_t(m): its error -(h^2/8) d2F/dxi2 leaves the first cell an
  // O(h) truncation, but its sum along the face telescopes to the boundary's own velocities at
  // the line's ends, where q's would leave an eighth of the tangential flux at each end where
  // the velocity jumps (a wall meeting an inflow: a net flux through the closed boundary;
  // docs/numerics.md). D_t(q) reads
  // the first row's velocities, which the p' matrix leaves out (the face counts as fixed there):
  // the outer iterations make it up. Written with u - u_m, so that a uniform velocity adds
  // nothing (the discrete GCL and Galilean invariance stay exact).
  const Layout& lay = geo_.layout();
  const auto ijk = lay.ijk(m);
  const auto relative = [&](int t, std::size_t n) {
    double f = flux_at[uz(t)][n];
    for (int c = 0; c < 3; ++c) f -= geo_.b(t, c)[n] * u[uz(c)][m];
    return f;
  };
  // twice the central difference of the relative tangential flux at p, or 0 at a face's end
  const auto difference = [&](const Ijk& p, int t) {
    const long up = lay.neighbour(p, t, 1), dn = lay.neighbour(p, t, -1);
    if (up < 0 || dn < 0) return 0.0;
    return relative(t, uz(up)) - relative(t, uz(dn));
  };
  double shift = 0.0;
  for (int t = 0; t < 3; ++t) {
    if (t == d || lay.flat(ijk.block, t)) continue;
    if ((closed_loop_[uz(bcs_.point_of(m))] & (1 << t)) != 0) {
      const Ijk q = lay.ijk(uz(lay.neighbour(ijk, d, -s)));
      shift += 0.125 * (difference(ijk, t) + difference(q, t));
    } else {
      shift += 0.25 * difference(ijk, t);
    }
  }
  return static_cast<double>(s) * shift;
}

void Projection::build_matrix() {
  // Rows of -L (positive diagonal); L is the face-flux Laplacian of the correction.
  const Layout& lay = geo_.layout();
  const std::size_t n = lay.size();
  const OversetRows* overset = bcs_.overset();
  matrix_.reset(n, overset != nullptr ? overset->columns() : n);
  solver_.set_extra_columns(overset != nullptr ? &overset->remote_unknowns() : nullptr);
  for (std::size_t q = 0; q < n; ++q) {
    if (!lay.owned(q)) continue;  // a copy: its owner's row
    matrix_.begin_row(q);
    const auto ijk = lay.ijk(q);
    if (bcs_.replaced(q)) {  // p' interpolated from the donors (0 at a hole)
      RowSink a{&matrix_};
      bcs_.overset()->add_row(q, a);
      continue;
    }
    if (bcs_.is_boundary(q)) {
      const auto& bp = bcs_.points()[uz(bcs_.point_of(q))];
      matrix_.add(static_cast<long>(q), 1.0);
      if (bp.pressure == PressureCondition::Neumann) {
        matrix_.add(lay.neighbour(ijk, bp.direction, bp.inward), -1.0);
      }
      continue;
    }
    if (static_cast<long>(q) == pinned_) {
      matrix_.add(static_cast<long>(q), 1.0);
      continue;
    }
    for (int d = 0; d < 3; ++d) {
      if (lay.flat(ijk.block, d)) continue;  // its two faces cancel
      for (int s = -1; s <= 1; s += 2) {
        const auto m = uz(lay.neighbour(ijk, d, s));
        const Face kind = face_kind(m);
        if (kind == Face::Fixed || kind == Face::Fringe) continue;
        // Interior, open and fixed-Dirichlet faces: the compact face gradient (the boundary
        // point's p' is 0). On a fixed-Dirichlet face the flux responds by
        // a (G'_d(m) / 2 - G'_f) (q's correction cancels q's half of the interpolation term): the
        // row drops the boundary point's one-sided nodal part, which the outer iterations make up.
        const double gf = 0.5 * (geo_.g(d, d)[q] + geo_.g(d, d)[m]);
        matrix_.add(static_cast<long>(m), -gf);
        matrix_.add(static_cast<long>(q), gf);
        const auto mijk = lay.ijk(m);
        for (int l = 0; l < 3; ++l) {
          if (l == d || lay.flat(ijk.block, l)) continue;
          const double w =
              -static_cast<double>(s) * 0.25 * 0.5 * (geo_.g(d, l)[q] + geo_.g(d, l)[m]);
          // Orthogonal grids (g^dl exactly zero, Geometry): left out, these entries would only
          // fill the AMG hierarchy with zeros.
          if (w == 0.0) continue;
          matrix_.add(lay.neighbour(ijk, l, 1), w);
          matrix_.add(lay.neighbour(ijk, l, -1), -w);
          // (m may be a boundary point with an imposed pressure on a pinched line, a C-grid's
          // trailing edge: its cross-derivative neighbours lie beyond the pinch, as its metrics')
          matrix_.add(lay.neighbour_through_pinch(mijk, l, 1), w);
          matrix_.add(lay.neighbour_through_pinch(mijk, l, -1), -w);
        }
      }
    }
  }
  matrix_.finish();
  if (!full_system_) eliminate_boundary_rows();
  solver_.set_matrix(matrix_);
}

Projection::Face Projection::face_kind(std::size_t m) const {
  if (bcs_.replaced(m))
    return conservative_ && bcs_.overset()->inner(m) ? Face::Fringe : Face::Interior;
  if (!bcs_.is_boundary(m)) return Face::Interior;
  const auto& bp = bcs_.point_at(m);
  if (bp.pressure == PressureCondition::Neumann) return Face::Fixed;
  return bp.extrapolated ? Face::Open : Face::FixedDirichlet;
}

Eigen::Vector3d Projection::nodal_gradient(const std::vector<double>& p, std::size_t r) const {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (bcs_.is_boundary(r) || bcs_.replaced(r)) return v;
  const Layout& lay = geo_.layout();
  const auto ijk = lay.ijk(r);
  for (int l = 0; l < 3; ++l) {
    if (lay.flat(ijk.block, l)) continue;
    const double dl = 0.5 * (p[uz(lay.neighbour(ijk, l, 1))] - p[uz(lay.neighbour(ijk, l, -1))]);
    for (int c = 0; c < 3; ++c) v[c] += geo_.b(l, c)[r] * dl;
  }
  return v / geo_.jacobian()[r];
}

double Projection::face_gradient(const std::vector<double>& p, const Differences& central,
                                 int block, std::size_t q, std::size_t m, int d, int s) const {
  const double gf = 0.5 * (geo_.g(d, d)[q] + geo_.g(d, d)[m]);
  double face = gf * static_cast<double>(s) * (p[m] - p[q]);
  for (int l = 0; l < 3; ++l) {
    if (l == d || geo_.orthogonal(block, d, l)) continue;  // (the term would add zeros)
    const double gl = 0.5 * (geo_.g(d, l)[q] + geo_.g(d, l)[m]);
    face += gl * 0.5 * (central[uz(l)][q] + central[uz(l)][m]);
  }
  return face;
}

void Projection::nodal_terms(const std::array<std::vector<double>, 3>& u,
                             const std::vector<double>& p) const {
  const Layout& lay = geo_.layout();
  const std::size_t n = lay.size();
  for (int d = 0; d < 3; ++d) {
    // (without cross metrics only the nodal gradients read the central differences: not kept)
    if (cross_terms_) central_[uz(d)].resize(n);
    flux_at_[uz(d)].resize(n);
    grad_at_[uz(d)].resize(n);
  }
  for (std::size_t q = 0; q < n; ++q) {
    const auto ijk = lay.ijk(q);
    std::array<double, 3> central{};
    for (int l = 0; l < 3; ++l) {
      double c = 0.0;  // zero in a flat direction and where a side is missing
      if (!lay.flat(ijk.block, l)) {
        const long up = lay.neighbour(ijk, l, 1), dn = lay.neighbour(ijk, l, -1);
        if (up >= 0 && dn >= 0) c = 0.5 * (p[uz(up)] - p[uz(dn)]);
      }
      central[uz(l)] = c;
      if (cross_terms_) central_[uz(l)][q] = c;
    }
    const bool gradient = !(bcs_.is_boundary(q) ||
                            (bcs_.replaced(q) && bcs_.overset()->role(q) == OversetRole::Hole));
    for (int d = 0; d < 3; ++d) {
      flux_at_[uz(d)][q] = contravariant(u, d, q);
      double g = 0.0;
      if (gradient) {
        for (int l = 0; l < 3; ++l) {
          if (l != d && geo_.orthogonal(ijk.block, d, l)) continue;  // (it would add zeros)
          g += geo_.g(d, l)[q] * central[uz(l)];
        }
      }
      grad_at_[uz(d)][q] = g;
    }
  }
}

double Projection::difference(const std::vector<double>& p, std::size_t m, int l) const {
  const Layout& lay = geo_.layout();
  const auto ijk = lay.ijk(m);
  if (lay.flat(ijk.block, l)) return 0.0;
  const long up = lay.neighbour(ijk, l, 1), dn = lay.neighbour(ijk, l, -1);
  if (up >= 0 && dn >= 0) return 0.5 * (p[uz(up)] - p[uz(dn)]);
  // the end of the block in l: second-order one-sided from the inside
  const int s = up < 0 ? -1 : 1;
  const long n1 = lay.neighbour(ijk, l, s), n2 = lay.neighbour(ijk, l, 2 * s);
  if (n1 < 0) return 0.0;
  return n2 >= 0 ? static_cast<double>(s) * 0.5 * (-3.0 * p[m] + 4.0 * p[uz(n1)] - p[uz(n2)])
                 : static_cast<double>(s) * (p[uz(n1)] - p[m]);
}

double Projection::boundary_gradient(const std::vector<double>& p, std::size_t m, int d) const {
  double v = 0.0;
  for (int l = 0; l < 3; ++l) v += geo_.g(d, l)[m] * difference(p, m, l);
  return v;
}

double Projection::extrapolated_gradient(const std::vector<double>& p, std::size_t m, int d) const {
  const Layout& lay = geo_.layout();
  const auto& bp = bcs_.points()[uz(bcs_.point_of(m))];
  const auto& bc = bcs_.conditions()[static_cast<std::size_t>(bp.condition)];
  const auto w = extrapolation_weights(bc, bp, geo_);
  const auto ijk = lay.ijk(m);
  Eigen::Vector3d v = w[0] * nodal_gradient(p, uz(lay.neighbour(ijk, d, bp.inward)));
  if (w[1] != 0.0) v += w[1] * nodal_gradient(p, uz(lay.neighbour(ijk, d, 2 * bp.inward)));
  return geo_.b(d, 0)[m] * v[0] + geo_.b(d, 1)[m] * v[1] + geo_.b(d, 2)[m] * v[2];
}

std::vector<double> Projection::divergence(const std::array<std::vector<double>, 3>& u,
                                           const std::vector<double>& p, double a,
                                           FringeBalance* balance, FringeRelaxation* relax) const {
  const Layout& lay = geo_.layout();
  const std::size_t n = lay.size();
  // Nodal fluxes U^d = b^d . u everywhere, central differences of p and the nodal gradients
  // G_d = g^{dl} D_l p at interior points, once.
  nodal_terms(u, p);
  const Differences& central = central_;
  const auto& flux_at = flux_at_;
  const auto& grad_at = grad_at_;
  std::vector<double> div(n, 0.0);
  // Per region an inner fringe encloses (label_fringe_regions; summed over the ranks): the net
  // outward flux through its faces, its through-flow (half the sum of the faces' absolute
  // fluxes) and their total face area sum |b_face|; and the faces themselves (point, region,
  // area) for the conservative correction.
  const auto nb = static_cast<std::size_t>(regions_);
  std::vector<double> net(nb, 0.0), through(nb, 0.0), area(nb, 0.0);
  struct FringeFace {
    std::size_t point;
    std::size_t region;
    double area;
  };
  std::vector<FringeFace> fringe_faces;
  std::size_t closed = 0;  // closed faces so far, in loop order (relax)
  double change = 0.0;     // sum of (F~ - F_previous)^2 over the faces held (relax)
  double size = 0.0;       // sum of F_previous^2 over them
  for (std::size_t q = 0; q < n; ++q) {
    if (!lay.owned(q) || !bcs_.solved(q)) continue;
    const auto ijk = lay.ijk(q);
    for (int d = 0; d < 3; ++d) {
      if (lay.flat(ijk.block, d)) continue;  // its two faces carry the same flux
      const auto& f = flux_at[uz(d)];
      const auto& g = grad_at[uz(d)];
      auto& upper = upper_ring_[uz(d)];
      const std::size_t ring = upper.size();
      for (int s = -1; s <= 1; s += 2) {
        const auto m = uz(lay.neighbour(ijk, d, s));
        if (s < 0 && m < q && q - m <= ring && lay.owned(m) && bcs_.solved(m)) {
          // The face below q was met at m, earlier in this loop (an owned point that precedes
          // q, one step of its block back: a copy across an interface is not owned, and a
          // direction that wraps round a periodic block steps to a later one), as m's face
          // above it: two solved points, so an interior face from either side, and the same
          // expression with the operands of its sums swapped and p[q] - p[m] negated, hence
          // the same value to the last bit. The points since m are fewer than the ring's
          // entries, so none has overwritten m's.
          div[q] -= upper[m % ring];
          continue;
        }
        const double mean = 0.5 * (f[q] + f[m]);
        double flux = 0.0;  // through the face between q and m, oriented +xi_d
        const Face kind = face_kind(m);
        switch (kind) {
          case Face::Fringe: {
            // The velocity at the face from the receptor side, extrapolated half a cell from m
            // and the next point beyond it (second order; both take their donors' values, so
            // the flux does not respond to p', as the matrix assumes); the correction below
            // makes each enclosed region's faces carry no net flux.
            const long m2 = lay.neighbour(lay.ijk(m), d, s);
            flux = 0.0;
            for (int c = 0; c < 3; ++c) {
              const auto& uc = u[static_cast<std::size_t>(c)];
              const double uf = m2 >= 0 ? 1.5 * uc[m] - 0.5 * uc[uz(m2)] : uc[m];
              flux += 0.5 * (geo_.b(d, c)[q] + geo_.b(d, c)[m]) * uf;
            }
            if (relax != nullptr) {
              const std::size_t face = 6 * q + 2 * uz(d) + (s > 0 ? 1 : 0);
              auto& faces = relax->faces;
              auto& previous = relax->previous;
              const double factor = relax->factor;
              if (closed < faces.size() && faces[closed] == face) {
                change += (flux - previous[closed]) * (flux - previous[closed]);
                size += previous[closed] * previous[closed];
                flux = previous[closed] + factor * (flux - previous[closed]);
                previous[closed] = flux;
              } else {
                faces.resize(closed);  // another face here: the rest held is not this one's
                previous.resize(closed);
                faces.push_back(face);
                previous.push_back(flux);
              }
              ++closed;
            }
            break;
          }
          case Face::Fixed:
            // m's velocity through the face's metrics (the mean of the two nodes', as the
            // interior faces have): a uniform stream then passes every cell unchanged (the
            // discrete GCL), where m's own metrics would feed a boundary cell the flux of the
            // boundary's larger (or smaller) section.
            flux = 0.0;
            for (int c = 0; c < 3; ++c)
              flux += 0.5 * (geo_.b(d, c)[q] + geo_.b(d, c)[m]) * u[static_cast<std::size_t>(c)][m];
            if (!bcs_.point_at(m).extrapolated) flux += half_face_shift(u, flux_at, m, d, s);
            break;
          case Face::FixedDirichlet:
            // Momentum interpolation as inside, m's nodal gradient one-sided across the
            // boundary: without it the first continuity cell lacks the O(a h^2) interpolation
            // term on one face, an O(a h) truncation error there.
            flux = mean + a * (0.5 * (g[q] + boundary_gradient(p, m, d)) -
                               face_gradient(p, central, ijk.block, q, m, d, s));
            break;
          case Face::Open:
            flux = mean + a * (0.5 * (g[q] + extrapolated_gradient(p, m, d)) -
                               face_gradient(p, central, ijk.block, q, m, d, s));
            break;
          case Face::Interior:
            flux =
                mean + a * (0.5 * (g[q] + g[m]) - face_gradient(p, central, ijk.block, q, m, d, s));
            break;
        }
        div[q] += static_cast<double>(s) * flux;
        if (s > 0 && kind == Face::Interior) upper[q % ring] = flux;
        if (bcs_.replaced(m) && bcs_.overset()->inner(m) && region_[m] >= 0) {
          const auto b = static_cast<std::size_t>(region_[m]);
          net[b] += static_cast<double>(s) * flux;
          through[b] += 0.5 * std::abs(flux);
          if (kind == Face::Fringe) {
            double bf = 0.0;
            for (int c = 0; c < 3; ++c) {
              const double v = 0.5 * (geo_.b(d, c)[q] + geo_.b(d, c)[m]);
              bf += v * v;
            }
            area[b] += std::sqrt(bf);
            fringe_faces.push_back({q, b, std::sqrt(bf)});
          }
        }
      }
    }
  }
  if (relax != nullptr) {  // faces held past the last one met are no longer closed
    relax->faces.resize(closed);
    relax->previous.resize(closed);
  }
  if (lay.ranks() > 1) {
    std::vector<double> all(net);
    all.insert(all.end(), through.begin(), through.end());
    all.insert(all.end(), area.begin(), area.end());
    all.push_back(change);
    all.push_back(size);
    MPI_Allreduce(MPI_IN_PLACE, all.data(), static_cast<int>(all.size()), MPI_DOUBLE, MPI_SUM,
                  lay.comm());
    std::copy(all.begin(), all.begin() + static_cast<long>(nb), net.begin());
    std::copy(all.begin() + static_cast<long>(nb), all.begin() + static_cast<long>(2 * nb),
              through.begin());
    std::copy(all.begin() + static_cast<long>(2 * nb), all.begin() + static_cast<long>(3 * nb),
              area.begin());
    change = all[all.size() - 2];
    size = all.back();
  }
  if (relax != nullptr) {
    relax->change = std::sqrt(change);
    relax->size = std::sqrt(size);
  }
  FringeBalance fb;
  for (std::size_t b = 0; b < nb; ++b) {
    fb.uncorrected += std::abs(net[b]);
    fb.through += through[b];
  }
  if (conservative_) {
    // one outward normal velocity per region over its faces, -net / area
    std::vector<double> delta(nb, 0.0);
    for (std::size_t b = 0; b < nb; ++b)
      if (area[b] > 0.0) delta[b] = -net[b] / area[b];
    for (const FringeFace& f : fringe_faces) div[f.point] += delta[f.region] * f.area;
    // what is left of each region's net flux (the sums above are over every rank already)
    for (std::size_t b = 0; b < nb; ++b) net[b] += delta[b] * area[b];
  }
  for (std::size_t b = 0; b < nb; ++b) fb.net += std::abs(net[b]);
  if (balance) *balance = fb;
  return div;
}

LinearSolveResult Projection::project(std::array<std::vector<double>, 3>& u, std::vector<double>& p,
                                      double a, double time, double g0_over_dt,
                                      std::vector<double> div, bool intermediate) {
  const Layout& lay = geo_.layout();
  const std::size_t n = lay.size();
  auto rhs = div.empty() ? divergence(u, p, a) : std::move(div);
  for (auto& r : rhs) r = -r / a;
  if (neumann_only_) {
    // Compatibility: the interior equations sum to the net boundary flux, which imposed
    // velocities balance only to their discretization error (a manufactured inflow on every
    // face; a closed cavity balances exactly). Held at the pinned point, that imbalance would
    // become one cell's O(1) divergence; spread over the volume (weights J), each cell takes
    // its share, and the pinned point's equation follows from the others.
    double net = 0.0, volume = 0.0;
    for (std::size_t q = 0; q < n; ++q) {
      if (!lay.owned(q) || !bcs_.solved(q)) continue;
      net += rhs[q];
      volume += geo_.jacobian()[q];
    }
    net = lay.sum(net);
    volume = lay.sum(volume);
    for (std::size_t q = 0; q < n; ++q) {
      if (lay.owned(q) && bcs_.solved(q)) rhs[q] -= net / volume * geo_.jacobian()[q];
    }
  }
  if (pinned_ >= 0) rhs[uz(pinned_)] = 0.0;
  std::fill(dp_.begin(), dp_.end(), 0.0);
  const auto result = solver_.solve(rhs, dp_, intermediate);
  restore_eliminated(dp_);
  for (std::size_t q = 0; q < n; ++q) {
    if (!lay.owned(q) || !bcs_.solved(q)) continue;
    const Eigen::Vector3d v = nodal_gradient(dp_, q);
    for (int c = 0; c < 3; ++c) u[static_cast<std::size_t>(c)][q] -= a * v[c];
  }
  // Extrapolated boundary velocities follow the corrected interior as their momentum rows say,
  // so that the open faces' fluxes change by exactly -a G'_face, as the correction assumed.
  for (const auto& bp : bcs_.points()) {
    const auto& bc = bcs_.conditions()[static_cast<std::size_t>(bp.condition)];
    const auto w = velocity_response(bc, bp, geo_, g0_over_dt);
    if (w[0] == 0.0 && w[1] == 0.0) continue;
    const auto ijk = lay.ijk(bp.node);
    Eigen::Vector3d dv =
        w[0] * nodal_gradient(dp_, uz(lay.neighbour(ijk, bp.direction, bp.inward)));
    if (w[1] != 0.0)
      dv += w[1] * nodal_gradient(dp_, uz(lay.neighbour(ijk, bp.direction, 2 * bp.inward)));
    for (int c = 0; c < 3; ++c) u[static_cast<std::size_t>(c)][bp.node] -= a * dv[c];
  }
  // Receptors follow their corrected donors (the momentum rows' interpolation), holes stay 0.
  if (bcs_.overset() != nullptr) {
    for (auto& c : u) {
      lay.exchange(c);  // donors that are copies take their owners' corrected values
      bcs_.overset()->interpolate(c, 0.0);
    }
  }
  for (auto& c : u) lay.exchange(c);
  // The next momentum solve moves the velocity by about (dt / g0) G dp' (its time term; more
  // where convection and diffusion dominate) where the correction assumed a G dp'. Where dt / g0
  // exceeds a (the first, BDF1 step: 1.5 a; a step longer than dt_rc) the pressure is thus
  // over-relaxed by that ratio, which the implicit couplings absorb but the conservative
  // overset coupling's lagged closed faces turn into a growing mode from n = 25 on
  // (docs/overset.md): there the increment is scaled to a g0 / dt. The converged fields do not
  // depend on it (dp' -> 0), but the fluxes after a scaled correction keep a(1 - relax) times
  // the momentum interpolation's share of dp' (its step's next outer iteration removes it).
  const double relax = conservative_ && g0_over_dt > 0.0 ? std::min(1.0, a * g0_over_dt) : 1.0;
  for (std::size_t q = 0; q < n; ++q) p[q] += relax * dp_[q];
  apply_pressure_boundaries(p, time);
  return result;
}

void Projection::apply_pressure_boundaries(std::vector<double>& p, double time) const {
  const Layout& lay = geo_.layout();
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& bp : bcs_.points()) {
      const auto& bc = bcs_.conditions()[static_cast<std::size_t>(bp.condition)];
      if (bp.pressure == PressureCondition::Dirichlet) {
        p[bp.node] = bc.pressure ? bc.pressure(geo_.point(bp.node), time) : 0.0;
        continue;
      }
      const auto ijk = lay.ijk(bp.node);
      const int d = bp.direction, s = bp.inward;
      const auto n1 = uz(lay.neighbour(ijk, d, s));
      const long n2 = lay.neighbour(ijk, d, 2 * s);
      // r = g^{dd} D_d p: the normal derivative's share less the tangential derivatives'
      double r = 0.0;
      if (bc.pressure_gradient) {
        const Eigen::Vector3d bd(geo_.b(d, 0)[bp.node], geo_.b(d, 1)[bp.node],
                                 geo_.b(d, 2)[bp.node]);
        const double norm = bd.norm();
        const Eigen::Vector3d n_out = -static_cast<double>(s) / norm * bd;
        r = -static_cast<double>(s) * norm * bc.pressure_gradient(geo_.point(bp.node), n_out, time);
      }
      // The tangential derivatives are extrapolated from the first two lines inside
      // (second order), not taken along the boundary itself: there they would feed on the
      // boundary values this loop sets, a fixed-point iteration that amplifies wherever
      // |g^dl / g^dd| is large (far-field cells long in d whose grid lines lean, as on a
      // C-grid's straight sides: 2e5 after one step of a NACA 0012 run).
      for (int l = 0; l < 3; ++l) {
        if (l == d || geo_.g(d, l)[bp.node] == 0.0) continue;  // orthogonal: no tangential share
        const double tangential =
            n2 >= 0 ? 2.0 * difference(p, n1, l) - difference(p, uz(n2), l) : difference(p, n1, l);
        r -= geo_.g(d, l)[bp.node] * tangential;
      }
      const double shift = static_cast<double>(s) * r / geo_.g(d, d)[bp.node];
      p[bp.node] = n2 >= 0 ? (4.0 * p[n1] - p[uz(n2)] - 2.0 * shift) / 3.0 : p[n1] - shift;
    }
  }
  lay.exchange(p);
}

}  // namespace carena::flow
