#include "flow/geometry.hpp"

#include <Eigen/LU>
#include <cmath>

#include "core/error.hpp"

namespace carena::flow {

Geometry::Geometry(const grid::Block& block, const Layout& layout)
    : Geometry(grid::single_block_grid(block), layout) {}

Geometry::Geometry(const grid::Grid& grid, const Layout& layout) : layout_(layout) {
  const std::size_t n = layout_.size();
  for (int c = 0; c < 3; ++c) {
    auto& x = x_[idx(c)];
    x.assign(n, 0.0);
    for (std::size_t q = 0; q < n; ++q) {
      if (!layout_.real(q)) continue;
      const auto& block =
          grid.blocks[static_cast<std::size_t>(layout_.grid_block(layout_.ijk(q).block))];
      x[q] = block.coord(c)[layout_.block_index(block, q)];
    }
    layout_.exchange(x);  // halo points: the coordinates of the block across
  }
  // The periodic translations of each point's block (zero outside periodic directions).
  const auto period = [&](int d, int c) {
    std::vector<double> v(n, 0.0);
    for (std::size_t q = 0; q < n; ++q) v[q] = layout_.period(layout_.ijk(q).block, d)[c];
    return v;
  };
  // dx[c][d] = D_d x_c
  std::array<std::array<std::vector<double>, 3>, 3> dx;
  for (int c = 0; c < 3; ++c) {
    for (int d = 0; d < 3; ++d) {
      dx[idx(c)][idx(d)] = difference(x_[idx(c)], d, period(d, c), true);
    }
  }
  for (int j = 0; j < 3; ++j) {
    const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
    for (int i = 0; i < 3; ++i) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
      std::vector<double> p1(n), s1 = period(j2, i2), p2(n), s2 = period(j1, i2);
      for (std::size_t q = 0; q < n; ++q) {
        p1[q] = x_[idx(i2)][q] * dx[idx(i1)][idx(j1)][q];
        s1[q] *= dx[idx(i1)][idx(j1)][q];
        p2[q] = x_[idx(i2)][q] * dx[idx(i1)][idx(j2)][q];
        s2[q] *= dx[idx(i1)][idx(j2)][q];
      }
      const auto a = difference(p1, j2, s1, true);
      const auto c = difference(p2, j1, s2, true);
      auto& out = b_[idx(j)][idx(i)];
      out.resize(n);
      for (std::size_t q = 0; q < n; ++q) out[q] = a[q] - c[q];
    }
  }
  jac_.assign(n, 0.0);
  for (std::size_t q = 0; q < n; ++q) {
    if (layout_.empty(q)) continue;
    Eigen::Matrix3d m;
    for (int c = 0; c < 3; ++c) {
      for (int d = 0; d < 3; ++d) m(c, d) = dx[idx(c)][idx(d)][q];
    }
    jac_[q] = m.determinant();
    if (!(jac_[q] > 0.0) && layout_.real(q)) {
      const auto p = layout_.ijk(q);
      throw Error("block '" + layout_.block_name(p.block) + "': non-positive Jacobian at (" +
                  std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) +
                  "); the grid must be right-handed and not folded");
    }
  }
  for (int j = 0; j < 3; ++j) {
    for (int l = 0; l < 3; ++l) {
      auto& out = g_[idx(j)][idx(l)];
      out.assign(n, 0.0);
      for (std::size_t q = 0; q < n; ++q) {
        double s = 0.0;
        for (int k = 0; k < 3; ++k) s += b_[idx(j)][idx(k)][q] * b_[idx(l)][idx(k)][q];
        out[q] = jac_[q] > 0.0 ? s / jac_[q] : 0.0;
      }
    }
  }
  // An orthogonal grid (a box, an O-grid) has no cross metric but round-off: made exactly zero,
  // so that the assemblies leave those entries out of their matrix patterns.
  for (int j = 0; j < 3; ++j) {
    for (int l = 0; l < 3; ++l) {
      if (l == j) continue;
      auto& gjl = g_[idx(j)][idx(l)];
      for (std::size_t q = 0; q < n; ++q) {
        const double scale = std::sqrt(g_[idx(j)][idx(j)][q] * g_[idx(l)][idx(l)][q]);
        if (std::abs(gjl[q]) <= 1e-12 * scale) gjl[q] = 0.0;
      }
    }
  }
  // Per block, the pairs whose cross metric is zero at every stored point (halos included:
  // the stencils of a block's points reach only into its own box).
  orthogonal_.assign(static_cast<std::size_t>(layout_.blocks()), {});
  for (auto& pairs : orthogonal_) {
    for (int j = 0; j < 3; ++j) {
      for (int l = 0; l < 3; ++l) pairs[idx(j)][idx(l)] = l != j;
    }
  }
  for (int j = 0; j < 3; ++j) {
    for (int l = 0; l < 3; ++l) {
      if (l == j) continue;
      const auto& gjl = g_[idx(j)][idx(l)];
      for (std::size_t q = 0; q < n; ++q) {
        if (gjl[q] != 0.0) orthogonal_[idx(layout_.block_of(q))][idx(j)][idx(l)] = false;
      }
    }
  }
}

void Geometry::place(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& origin0,
                     const Eigen::Vector3d& origin, const std::vector<char>* moving) {
  const std::size_t n = layout_.size();
  if (x0_[0].empty()) {
    x0_ = x_;
    b0_ = b_;
  }
  if (moving == nullptr) rotation_ = rotation;
  for (std::size_t q = 0; q < n; ++q) {
    if (moving != nullptr && (*moving)[q] == 0) continue;
    const Eigen::Vector3d x0(x0_[0][q], x0_[1][q], x0_[2][q]);
    const Eigen::Vector3d x = origin + rotation * (x0 - origin0);
    for (int c = 0; c < 3; ++c) x_[idx(c)][q] = x[c];
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d b0(b0_[idx(j)][0][q], b0_[idx(j)][1][q], b0_[idx(j)][2][q]);
      const Eigen::Vector3d b = rotation * b0;
      for (int c = 0; c < 3; ++c) b_[idx(j)][idx(c)][q] = b[c];
    }
  }
}

std::vector<double> Geometry::difference(const std::vector<double>& f, int d,
                                         const std::vector<double>& shift,
                                         bool through_pinch) const {
  // Central where both neighbours are stored, one-sided second order at the domain's edges
  // (first order with only two points), across interfaces through the halo as inside a block.
  const std::size_t n = layout_.size();
  std::vector<double> out(n, 0.0);
  const auto ud = idx(d);
  for (std::size_t q = 0; q < n; ++q) {
    if (layout_.empty(q)) continue;
    const auto p = layout_.ijk(q);
    if (layout_.periodic(p.block, d)) {
      const int nd = layout_.n(p.block, d);
      const auto up = static_cast<std::size_t>(layout_.neighbour(p, d, 1));
      const auto dn = static_cast<std::size_t>(layout_.neighbour(p, d, -1));
      double fu = f[up], fd = f[dn];
      if (!shift.empty()) {
        if (p[ud] + 1 >= nd) fu += shift[up];
        if (p[ud] - 1 < 0) fd -= shift[dn];
      }
      out[q] = 0.5 * (fu - fd);
      continue;
    }
    const auto next = [&](int offset) {
      return through_pinch ? layout_.neighbour_through_pinch(p, d, offset)
                           : layout_.neighbour(p, d, offset);
    };
    const long up = next(1), dn = next(-1);
    if (up >= 0 && dn >= 0) {
      out[q] = 0.5 * (f[static_cast<std::size_t>(up)] - f[static_cast<std::size_t>(dn)]);
    } else if (up >= 0 || dn >= 0) {
      const int s = up >= 0 ? 1 : -1;
      const auto a = static_cast<std::size_t>(up >= 0 ? up : dn);
      const long b = next(2 * s);
      out[q] = b >= 0 ? s * 0.5 * (-3.0 * f[q] + 4.0 * f[a] - f[static_cast<std::size_t>(b)])
                      : s * (f[a] - f[q]);
    }
  }
  return out;
}

std::vector<double> Geometry::gcl_residual(int i) const {
  std::vector<double> r(layout_.size(), 0.0);
  for (int j = 0; j < 3; ++j) {
    const auto dj = difference(b_[idx(j)][idx(i)], j, {}, true);
    for (std::size_t q = 0; q < r.size(); ++q) r[q] += dj[q];
  }
  return r;
}

}  // namespace carena::flow
