// The boundary side of the projection: which boundary lines take the trapezoidal half-face flux
// (find_closed_loops), and the boundary points' rows taken out of the p' system before it
// reaches the solver (eliminate_boundary_rows, restore_eliminated); docs/numerics.md.
#include <mpi.h>

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "flow/projection.hpp"

namespace carena::flow {

namespace {
std::size_t uz(long v) {
  return static_cast<std::size_t>(v);
}
}  // namespace

void Projection::find_closed_loops() {
  // A boundary point's line along a tangential direction takes the trapezoidal half-face flux
  // (half_face_shift) where its sum along the line telescopes to what one boundary condition
  // holds:
  // - along a periodic direction of its block, when the line closes on itself with every point
  //   on it of the same condition, facing the same way and imposed (or extrapolated) alike;
  // - along any other direction, when every point of the whole line, across block interfaces
  //   and ranks, is of the same condition with its velocity imposed, up to the grid's ends,
  //   where the line meets the faces across at edge points whose boundary neighbours are all of
  //   that condition too (or when such a line closes on itself through interfaces). The ends of
  //   the sum then carry the tangential fluxes of one imposed velocity on both faces of each edge
  //   (a manufactured solution on every face; walls at rest meeting walls at rest), an O(h^2)
  //   share of the boundary flux, which a closed domain's interior takes up with the rest of its
  //   imbalance.
  // A line with several conditions or ending at another one (an O-grid's far field with its
  // inflow and outflow arcs; a wall meeting an inflow or a moving lid, whose velocity jumps at
  // the edge: there q's tangential flux would put an eighth of the corner's through-flow into
  // the wall; a slot in a wall) keeps the Taylor step. The decision is the whole line's, so that
  // it does not depend on how the grid is cut into blocks or ranks (a switch within a line
  // would leave its cell an O(1) truncation).
  const Layout& lay = geo_.layout();
  const auto& points = bcs_.points();
  const std::size_t n = lay.size();
  closed_loop_.assign(points.size(), 0);
  const auto alike = [](const BoundaryPoint& a, const BoundaryPoint& b) {
    return a.condition == b.condition && a.direction == b.direction && a.inward == b.inward &&
           a.extrapolated == b.extrapolated;
  };
  const auto closed = [&](const BoundaryPoint& bp, const Ijk& start, int t) {
    Ijk p = start;
    for (int steps = 0;; ++steps) {
      const long next = lay.neighbour(p, t, 1);
      if (next < 0 || steps > lay.n(start.block, t)) return false;
      if (uz(next) == bp.node) return true;
      if (!bcs_.is_boundary(uz(next)) || !alike(bcs_.point_at(uz(next)), bp)) return false;
      p = lay.ijk(uz(next));
    }
  };
  // Per stored point (copies their owners'): the condition of a boundary point that imposes its
  // velocity, -1 at another boundary point, -2 elsewhere; and the grid lines' directions, to
  // match a direction here with the owner's across a block interface.
  std::vector<double> kind(n, -2.0);
  for (const auto& bp : points) kind[bp.node] = bp.extrapolated ? -1.0 : bp.condition;
  lay.exchange(kind);
  std::array<std::array<std::vector<double>, 3>, 3> tangent;
  for (int t = 0; t < 3; ++t) {
    for (int c = 0; c < 3; ++c) tangent[uz(t)][uz(c)].assign(n, 0.0);
    for (std::size_t q = 0; q < n; ++q) {
      if (lay.empty(q)) continue;
      const Ijk p = lay.ijk(q);
      const long up = lay.neighbour(p, t, 1), dn = lay.neighbour(p, t, -1);
      const Eigen::Vector3d v = geo_.point(up >= 0 ? uz(up) : q) - geo_.point(dn >= 0 ? uz(dn) : q);
      for (int c = 0; c < 3; ++c) tangent[uz(t)][uz(c)][q] = v[c];
    }
    for (auto& c : tangent[uz(t)]) lay.exchange(c);
  }
  // status[t][side][q]: along t from q's line, toward side (0: -, 1: +), the line ends alike (1),
  // does not (-1) or is not known yet (0). Known from the line's own points where it meets the
  // grid's end; through an interface, from the owner of the first point beyond (exchanged).
  std::array<std::array<std::vector<double>, 2>, 3> status;
  for (auto& t : status)
    for (auto& side : t) side.assign(n, 0.0);
  const auto end_alike = [&](const Ijk& p, int t, double c) {
    for (int l = 0; l < 3; ++l) {
      if (l == t || lay.flat(p.block, l)) continue;
      for (const int sign : {-1, 1}) {
        const long nb = lay.neighbour(p, l, sign);
        if (nb >= 0 && kind[uz(nb)] >= -1.0 && kind[uz(nb)] != c) return false;
      }
    }
    return true;
  };
  // the status beyond line end `p` through the interface point h, in the owner's frame
  const auto beyond = [&](const Ijk& p, std::size_t h, double c) {
    if (lay.empty(h) || kind[h] != c) return -1.0;
    const Eigen::Vector3d v = geo_.point(h) - geo_.point(lay.index(p.block, p[0], p[1], p[2]));
    int best = -1;
    double cosine = 0.0;
    for (int t = 0; t < 3; ++t) {
      const Eigen::Vector3d w(tangent[uz(t)][0][h], tangent[uz(t)][1][h], tangent[uz(t)][2][h]);
      const double denom = v.norm() * w.norm();
      if (!(denom > 0.0)) continue;
      const double cs = v.dot(w) / denom;
      if (std::abs(cs) > std::abs(cosine)) {
        cosine = cs;
        best = t;
      }
    }
    if (best < 0 || std::abs(cosine) < 0.5) return -1.0;
    return status[uz(best)][cosine > 0.0 ? 1 : 0][h];
  };
  const int rounds = lay.grid_blocks() + 2;
  for (int round = 0; round < rounds; ++round) {
    long changed = 0;
    for (int b = 0; b < lay.blocks(); ++b) {
      for (int t = 0; t < 3; ++t) {
        if (lay.flat(b, t) || lay.periodic(b, t)) continue;
        const int u1 = (t + 1) % 3, u2 = (t + 2) % 3;
        for (int a1 = 0; a1 < lay.n(b, u1); ++a1) {
          for (int a2 = 0; a2 < lay.n(b, u2); ++a2) {
            std::array<int, 3> v{0, 0, 0};
            v[uz(u1)] = a1;
            v[uz(u2)] = a2;
            const auto at = [&](int k) {
              v[uz(t)] = k;
              return lay.index(b, v[0], v[1], v[2]);
            };
            // a line of boundary points of one condition that imposes the velocity (or else
            // one that is not: -1 both ways), or a line inside (-2 throughout: left out)
            const double c = kind[at(0)];
            bool same = c >= 0.0, inside = c == -2.0;
            for (int k = 1; k < lay.n(b, t); ++k) {
              same = same && kind[at(k)] == c;
              inside = inside && kind[at(k)] == -2.0;
            }
            if (inside) continue;
            std::array<double, 2> end{-1.0, -1.0};
            if (same) {
              for (int side = 0; side < 2; ++side) {
                const Ijk p = lay.ijk(at(side == 0 ? 0 : lay.n(b, t) - 1));
                const long h = lay.neighbour(p, t, side == 0 ? -1 : 1);
                end[uz(side)] = h < 0 ? (end_alike(p, t, c) ? 1.0 : -1.0) : beyond(p, uz(h), c);
              }
            }
            for (int k = 0; k < lay.n(b, t); ++k) {
              const std::size_t q = at(k);
              if (!lay.owned(q)) continue;  // a copy: its owner's, in the owner's frame
              for (int side = 0; side < 2; ++side) {
                if (status[uz(t)][uz(side)][q] != end[uz(side)]) ++changed;
                status[uz(t)][uz(side)][q] = end[uz(side)];
              }
            }
          }
        }
      }
    }
    for (auto& t : status)
      for (auto& side : t) lay.exchange(side);
    long total = changed;
    MPI_Allreduce(&changed, &total, 1, MPI_LONG, MPI_SUM, lay.comm());
    if (total == 0) break;
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const BoundaryPoint& bp = points[i];
    const Ijk start = lay.ijk(bp.node);
    for (int t = 0; t < 3; ++t) {
      if (t == bp.direction || lay.flat(start.block, t)) continue;
      // a line that never meets the grid's end stays unknown: it closes on itself
      const bool trapezoidal = lay.periodic(start.block, t)
                                   ? closed(bp, start, t)
                                   : status[uz(t)][0][bp.node] >= 0.0 &&
                                         status[uz(t)][1][bp.node] >= 0.0 && !bp.extrapolated;
      if (trapezoidal) closed_loop_[i] = static_cast<char>(closed_loop_[i] | (1 << t));
    }
  }
}

void Projection::eliminate_boundary_rows() {
  const Layout& lay = geo_.layout();
  const std::size_t n = lay.size();
  const OversetRows* overset = bcs_.overset();
  constexpr long kKept = -2, kZero = -1;
  // what each owned boundary point's row says its p' is: the stored point it follows, or 0
  std::vector<long> follows(n, kKept);
  std::vector<char> shared = lay.sent_to_other_ranks();
  if (overset != nullptr) {
    for (std::size_t q : overset->sent_donors()) shared[q] = 1;
  }
  for (std::size_t q = 0; q < n; ++q) {
    if (!lay.owned(q) || !bcs_.is_boundary(q) || bcs_.replaced(q) || shared[q] != 0) continue;
    const auto& bp = bcs_.point_at(q);
    if (bp.pressure != PressureCondition::Neumann) {
      follows[q] = kZero;
      continue;
    }
    const long m = lay.neighbour(lay.ijk(q), bp.direction, bp.inward);
    if (m >= 0 && !lay.empty(uz(m))) follows[q] = m;
  }
  // The owned point that stands for column c (c itself, or the owner of a copy on this rank).
  const long first = lay.first_unknown();
  const auto owner = [&](long c) -> long {
    if (lay.owned(uz(c))) return c;
    const long u = lay.unknown(uz(c)) - first;
    if (u < 0 || u >= static_cast<long>(lay.unknowns())) return -1;  // another rank's
    return static_cast<long>(lay.owned_points()[uz(u)]);
  };
  // Each column's final stand-in: followed through eliminated points (an edge point follows a
  // face point, which follows an interior one) to a kept column or to 0. A chain that does not
  // end within a few steps keeps its first point's row, and the resolution starts again.
  std::vector<long> column(n);
  for (bool again = true; again;) {
    again = false;
    for (std::size_t c = 0; c < n; ++c) {
      long at = static_cast<long>(c);
      int hops = 0;
      for (; hops < 8 && at >= 0; ++hops) {
        const long o = lay.empty(uz(at)) ? -1 : owner(at);
        if (o < 0 || follows[uz(o)] == kKept) break;
        at = follows[uz(o)];
      }
      if (hops == 8) {
        follows[uz(owner(static_cast<long>(c)))] = kKept;
        again = true;
        break;
      }
      column[c] = at;
    }
  }
  eliminated_.clear();
  SparseRows reduced;
  const auto& ptr = matrix_.ptr();
  const auto& cols = matrix_.cols();
  const auto& values = matrix_.values();
  reduced.reset(n, overset != nullptr ? overset->columns() : n);
  for (std::size_t q = 0; q < n; ++q) {
    if (!lay.owned(q)) continue;
    reduced.begin_row(q);
    if (follows[q] != kKept) {
      reduced.add(static_cast<long>(q), 1.0);
      eliminated_.emplace_back(q, column[q]);
      continue;
    }
    for (auto k = static_cast<std::size_t>(ptr[q]); k < static_cast<std::size_t>(ptr[q + 1]); ++k) {
      const auto c = static_cast<std::size_t>(cols[k]);
      const long to = c < n ? column[c] : static_cast<long>(c);
      if (to != kZero) reduced.add(to, values[k]);
    }
  }
  reduced.finish();
  matrix_ = std::move(reduced);
}

void Projection::restore_eliminated(std::vector<double>& dp) const {
  if (eliminated_.empty()) return;
  for (const auto& [q, to] : eliminated_) dp[q] = to >= 0 ? dp[uz(to)] : 0.0;
  geo_.layout().exchange(dp);
}

}  // namespace carena::flow
