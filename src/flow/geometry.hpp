// Node-based metrics of x = x(xi, eta, zeta) on the stored points of a Layout, in the
// conservative form of Thomas & Lombard (1979, AIAA J. 17(10) 1030-1037):
//   b^j_i = J d xi^j/d x_i = D_{j+2}(x_{i+2} D_{j+1} x_{i+1}) - D_{j+1}(x_{i+2} D_{j+2} x_{i+1}),
// indices cyclic. The one-dimensional differences D_d (central inside, one-sided second order at
// non-periodic ends, wrapped with the period's translation across periodic seams) commute, so
// sum_j D_j b^j_i = 0 to round-off (discrete GCL) also across periodic seams. This mirrors
// carena::grid::compute_metrics, extended to periodic directions, which the solver needs.
#pragma once

#include <array>
#include <vector>

#include "flow/layout.hpp"
#include "grid/block.hpp"

namespace carena::flow {

class Geometry {
 public:
  Geometry(const grid::Block& block, const Layout& layout);
  /// Every block of the grid; the halo points take the coordinates of the block across, and
  /// their metrics are computed as the block's own (exact in the first halo plane).
  Geometry(const grid::Grid& grid, const Layout& layout);

  const Layout& layout() const { return layout_; }
  /// J = det(d x_i / d xi^j).
  const std::vector<double>& jacobian() const { return jac_; }
  /// b[j][i] = J d xi^j / d x_i.
  const std::vector<double>& b(int j, int i) const { return b_[idx(j)][idx(i)]; }
  /// g[j][l] = b^j_k b^l_k / J (the contravariant metric tensor times J); a cross term
  /// (j != l) below 1e-12 sqrt(g[j][j] g[l][l]) is exactly zero (orthogonal grids).
  const std::vector<double>& g(int j, int l) const { return g_[idx(j)][idx(l)]; }
  /// Whether g[j][l] (j != l) is exactly zero at every stored point of layout block `block`,
  /// halos included (a Cartesian block, an overset background box): the stencils then skip the
  /// cross terms without reading them. Rigid motions keep it (place()).
  bool orthogonal(int block, int j, int l) const {
    return orthogonal_[idx(block)][idx(j)][idx(l)] != 0;
  }
  /// Position of a stored point.
  Eigen::Vector3d point(std::size_t n) const { return {x_[0][n], x_[1][n], x_[2][n]}; }
  const std::vector<double>& coord(int c) const { return x_[idx(c)]; }

  /// D_d f at every stored point; `shift` (may be empty) is added per crossing of a periodic
  /// seam in direction d (a coordinate's translation, or a product's). `through_pinch`: central
  /// also through a pinched halo (a C-grid's closed trailing edge; flow::Layout), as the metrics
  /// take it so that their discrete identities (the GCL) hold at the wake cut's last point;
  /// fields (a velocity at the wall) take the wall's one-sided difference there.
  std::vector<double> difference(const std::vector<double>& f, int d,
                                 const std::vector<double>& shift = {},
                                 bool through_pinch = false) const;
  /// The matrix (l, c) = b^l_c / J at stored point n, which turns index differences into
  /// Cartesian derivatives: df/dx_c = sum_l (l, c) D_l f (a gradient is its transpose times
  /// (D_0 f, D_1 f, D_2 f)).
  Eigen::Matrix3d cartesian_derivatives(std::size_t n) const {
    Eigen::Matrix3d m;
    const double jinv = 1.0 / jac_[n];
    for (int l = 0; l < 3; ++l) {
      for (int c = 0; c < 3; ++c) m(l, c) = b(l, c)[n] * jinv;
    }
    return m;
  }
  /// sum_j D_j b^j_i: the discrete GCL residual for coordinate i.
  std::vector<double> gcl_residual(int i) const;

  /// Places the block rigidly: x = origin + R (x0 - origin0) for the points x0 it was built
  /// with, b^j = R b0^j; J and g^{jl} do not change under a rigid motion, so the discrete GCL
  /// holds at every position and the pressure operator stays as it was built.
  /// With `moving` (per stored point), only the marked points move (blocks moving relative to
  /// others, overset); rotation() then stays the identity (the fixed blocks' boundaries keep
  /// their normals; the moving ones carry only walls and overset boundaries).
  void place(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& origin0,
             const Eigen::Vector3d& origin, const std::vector<char>* moving = nullptr);
  /// The rotation of the last place() of the whole grid (identity as built): it turns vectors
  /// of the built block, such as boundary normals, into the current ones.
  const Eigen::Matrix3d& rotation() const { return rotation_; }

 private:
  static std::size_t idx(int v) { return static_cast<std::size_t>(v); }
  Layout layout_;
  std::array<std::vector<double>, 3> x_, x0_;
  std::array<std::array<std::vector<double>, 3>, 3> b0_;
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
  std::vector<double> jac_;
  std::array<std::array<std::vector<double>, 3>, 3> b_;
  std::array<std::array<std::vector<double>, 3>, 3> g_;
  std::vector<std::array<std::array<char, 3>, 3>> orthogonal_;  ///< per layout block
};

}  // namespace carena::flow
