#include "flow/transport_stencil.hpp"

#include <algorithm>

namespace carena::flow {

namespace {
std::size_t uz(long v) {
  return static_cast<std::size_t>(v);
}
struct Stencil {
  int count = 0;
  std::array<int, 5> offset{};
  std::array<double, 5> weight{};
  void add(int o, double w) {
    offset[static_cast<std::size_t>(count)] = o;
    weight[static_cast<std::size_t>(count)] = w;
    ++count;
  }
};
// d/dxi biased against the flow coming from side `from` (-1: from below, U > 0).
Stencil upwind(ConvectionScheme scheme, int room_up, int room_down, int from) {
  Stencil s;
  const double m = -static_cast<double>(from);  // mirror factor
  const int f = from;
  if (scheme == ConvectionScheme::FirstOrderUpwind && room_up >= 1) {
    s.add(f, -m);
    s.add(0, m);
  } else if (scheme == ConvectionScheme::FourthOrderUpwindBiased && room_up >= 3 &&
             room_down >= 1) {
    s.add(3 * f, -m / 12.0);
    s.add(2 * f, 6.0 * m / 12.0);
    s.add(f, -18.0 * m / 12.0);
    s.add(0, 10.0 * m / 12.0);
    s.add(-f, 3.0 * m / 12.0);
  } else if (room_up >= 2) {
    s.add(2 * f, 0.5 * m);
    s.add(f, -2.0 * m);
    s.add(0, 1.5 * m);
  } else {
    s.add(-1, -0.5);
    s.add(1, 0.5);
  }
  return s;
}
/// add_convection_diffusion() for a point at least three points inside its block in every
/// direction that is not flat, second-order upwind, no cross metric in its block, whose row so
/// far holds only its diagonal: every stencil reaches only the block's own points, one stride
/// a step, and the columns of the directions are distinct, so they are appended (SparseRows::
/// append) rather than looked up. The entries, their order in the row and the order in which
/// each one's terms are summed are those of the general code below, so the matrix is the same
/// to the bit. False (nothing added) where it does not apply.
bool add_deep_row(const Geometry& geometry, ConvectionScheme scheme,
                  const std::array<std::vector<double>, 3>& contravariant,
                  const std::vector<double>& gamma, std::size_t n, const Ijk& p, RowSink& a) {
  if (scheme != ConvectionScheme::SecondOrderUpwind || a.rows == nullptr) return false;
  const Layout& lay = geometry.layout();
  for (int j = 0; j < 3; ++j) {
    if (lay.flat(p.block, j)) continue;
    const int own = p[static_cast<std::size_t>(j)];
    if (own < 3 || lay.n(p.block, j) - 1 - own < 3) return false;
    for (int l = 0; l < 3; ++l) {
      if (l != j && !lay.flat(p.block, l) && !geometry.orthogonal(p.block, j, l)) return false;
    }
  }
  SparseRows& rows = *a.rows;
  const long diagonal = rows.find(static_cast<long>(n));
  if (diagonal < 0 || rows.row_size() != 1) return false;
  const double jinv = 1.0 / geometry.jacobian()[n];
  const auto at = static_cast<long>(n);
  for (int j = 0; j < 3; ++j) {
    if (lay.flat(p.block, j)) continue;
    const auto stride = static_cast<long>(lay.stride(p.block, j));
    const double u = contravariant[static_cast<std::size_t>(j)][n];
    const double below = std::max(u, 0.0), above = std::min(u, 0.0);
    const auto& gjj = geometry.g(j, j);
    const auto up = static_cast<std::size_t>(at + stride),
               dn = static_cast<std::size_t>(at - stride);
    const double fp = 0.5 * (gamma[n] * gjj[n] + gamma[up] * gjj[up]);
    const double fm = 0.5 * (gamma[n] * gjj[n] + gamma[dn] * gjj[dn]);
    // The general code's order: the upwind stencil from below (-2, -1, 0), from above (+2, +1,
    // 0), then the diffusion (+1, -1, 0); each entry the sum of its terms in that order.
    rows.entry(diagonal) += below * 1.5;
    rows.entry(diagonal) += above * -1.5;
    rows.entry(diagonal) += jinv * (fp + fm);
    rows.append(at - 2 * stride, below * 0.5);
    rows.append(at - stride, below * -2.0 + -jinv * fm);
    rows.append(at + 2 * stride, above * -0.5);
    rows.append(at + stride, above * 2.0 + -jinv * fp);
  }
  return true;
}

}  // namespace

void add_convection_diffusion(const Geometry& geometry, ConvectionScheme scheme,
                              const std::array<std::vector<double>, 3>& contravariant,
                              const std::vector<double>& diffusivity, std::size_t n, RowSink& a) {
  const Layout& lay = geometry.layout();
  const auto p = lay.ijk(n);
  if (add_deep_row(geometry, scheme, contravariant, diffusivity, n, p, a)) return;
  const double jinv = 1.0 / geometry.jacobian()[n];
  const auto& gamma = diffusivity;
  for (int j = 0; j < 3; ++j) {
    if (lay.flat(p.block, j)) continue;  // every difference across it is zero
    const auto up = uz(lay.neighbour(p, j, 1)), dn = uz(lay.neighbour(p, j, -1));
    // convection: both biased stencils always enter, so the pattern does not change
    const double u = contravariant[static_cast<std::size_t>(j)][n];
    // Three or more own points on both sides: the stencils of ample room, and each neighbour
    // within the block's box, one stride per step (Layout::neighbour's index, without its
    // checks); elsewhere the room that is there, and neighbour() for each point.
    const int own = p[static_cast<std::size_t>(j)];
    const bool deep = own >= 3 && lay.n(p.block, j) - 1 - own >= 3;
    // (upwind() asks for at most 3 points of room: 3 stands for any more, as room() counts)
    const int rm = deep ? 3 : lay.room(p, j, -1), rp = deep ? 3 : lay.room(p, j, 1);
    const Stencil from_below = upwind(scheme, rm, rp, -1);
    const Stencil from_above = upwind(scheme, rp, rm, 1);
    const long stride = static_cast<long>(up) - static_cast<long>(n);
    const auto at = [&](int offset) {
      return deep ? static_cast<long>(n) + offset * stride : lay.neighbour(p, j, offset);
    };
    for (int t = 0; t < from_below.count; ++t) {
      const auto ut = static_cast<std::size_t>(t);
      a.add(at(from_below.offset[ut]), std::max(u, 0.0) * from_below.weight[ut]);
    }
    for (int t = 0; t < from_above.count; ++t) {
      const auto ut = static_cast<std::size_t>(t);
      a.add(at(from_above.offset[ut]), std::min(u, 0.0) * from_above.weight[ut]);
    }
    // diffusion, normal part: face values by averaging
    const auto& gjj = geometry.g(j, j);
    const double fp = 0.5 * (gamma[n] * gjj[n] + gamma[up] * gjj[up]);
    const double fm = 0.5 * (gamma[n] * gjj[n] + gamma[dn] * gjj[dn]);
    a.add(static_cast<long>(up), -jinv * fp);
    a.add(static_cast<long>(dn), -jinv * fm);
    a.add(static_cast<long>(n), jinv * (fp + fm));
    // diffusion, cross terms d/dxi^j (Gamma g^{jl} d/dxi^l), central at the neighbours
    for (int l = 0; l < 3; ++l) {
      if (l == j || lay.flat(p.block, l) || geometry.orthogonal(p.block, j, l)) continue;
      const auto& gjl = geometry.g(j, l);
      for (int sj = -1; sj <= 1; sj += 2) {
        const auto m = uz(lay.neighbour(p, j, sj));
        // Where the grid is orthogonal (g^jl exactly zero, Geometry) the cross term is left
        // out of the pattern: the metrics never change (a moving grid moves rigidly), so every
        // assembly leaves out the same entries.
        if (gjl[m] == 0.0) continue;
        const double w = -jinv * 0.25 * static_cast<double>(sj) * gamma[m] * gjl[m];
        std::array<int, 3> o{0, 0, 0};
        o[static_cast<std::size_t>(j)] = sj;
        o[static_cast<std::size_t>(l)] = 1;
        a.add(lay.offset(p, o), w);
        o[static_cast<std::size_t>(l)] = -1;
        a.add(lay.offset(p, o), -w);
      }
    }
  }
}

}  // namespace carena::flow
