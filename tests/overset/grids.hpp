// Hand-built test grids for the overset engine (the engine sees only BlockViews): a Cartesian
// box and a cylinder O-grid, both extruded along z, plus checks every assembly must satisfy.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "grid/block.hpp"
#include "overset/block_view.hpp"
#include "overset/connectivity.hpp"

namespace carena::overset::testing {

/// Uniform box [x0, x1] x [y0, y1] x [z0, z1]; `overset_sides`: the four side faces are
/// overset outer boundaries (a refinement box), else none is tagged (a background).
inline grid::Block box_block(const std::string& name, double x0, double x1, int nx, double y0,
                             double y1, int ny, double z0, double z1, int nz,
                             bool overset_sides = false) {
  grid::Block b(name, nx, ny, nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        b.set_point(i, j, k,
                    {x0 + (x1 - x0) * i / (nx - 1), y0 + (y1 - y0) * j / (ny - 1),
                     z0 + (z1 - z0) * k / (nz - 1)});
      }
  if (overset_sides) {
    for (auto f : {grid::Face::IMin, grid::Face::IMax, grid::Face::JMin, grid::Face::JMax}) {
      b.set_face(f, grid::BoundaryKind::Overset);
    }
  }
  return b;
}

/// O-grid around a cylinder of radius r0 centred at (cx, cy): i clockwise around (the seam
/// point at angle 0 counted twice), j outward to r1 with radial spacings growing by `ratio`,
/// k along z. Wall at jmin, overset outer boundary at jmax.
inline grid::Block ogrid_block(const std::string& name, double cx, double cy, double r0, double r1,
                               int ni, int nj, double z0, double z1, int nk, double ratio = 1.0) {
  grid::Block b(name, ni, nj, nk);
  std::vector<double> s(static_cast<std::size_t>(nj), 0.0);
  double h = 1.0;
  for (std::size_t j = 1; j < s.size(); ++j, h *= ratio) s[j] = s[j - 1] + h;
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) {
        const double t = -2.0 * std::numbers::pi * i / (ni - 1);
        const double r = r0 + (r1 - r0) * s[static_cast<std::size_t>(j)] / s.back();
        b.set_point(i, j, k,
                    {cx + r * std::cos(t), cy + r * std::sin(t), z0 + (z1 - z0) * k / (nk - 1)});
      }
  b.set_face(grid::Face::JMin, grid::BoundaryKind::Wall);
  b.set_face(grid::Face::JMax, grid::BoundaryKind::Overset);
  return b;
}

/// Checks that hold for every assembly: receptors interpolate a linear field exactly, donor
/// stencils contain no holes, and every active point's stencil (fringe_depth, max norm) sees
/// no hole, so the solver never reads a hole.
inline void expect_consistent(const std::vector<BlockView>& views, const Connectivity& con,
                              int depth) {
  auto f = [](const Eigen::Vector3d& x) { return 1.0 + 2.0 * x.x() - 3.0 * x.y() + 0.5 * x.z(); };
  std::vector<std::vector<double>> field(views.size());
  for (std::size_t b = 0; b < views.size(); ++b) {
    for (std::size_t p = 0; p < views[b].size(); ++p) field[b].push_back(f(views[b].point(p)));
  }
  std::size_t bad_interp = 0, hole_donor = 0, hole_in_stencil = 0;
  for (const auto& r : con.receptors) {
    if (std::abs(con.interpolate(r, field) - f(r.x)) > 1e-9) ++bad_interp;
    for (auto q : r.donor_points) {
      if (con.iblank[static_cast<std::size_t>(r.donor_block)][q] == 0) ++hole_donor;
    }
  }
  for (std::size_t b = 0; b < views.size(); ++b) {
    const auto& v = views[b];
    for (std::size_t p = 0; p < v.size(); ++p) {
      if (con.iblank[b][p] != 1) continue;
      const auto c = v.ijk(p);
      for (int k = std::max(0, c[2] - depth); k <= std::min(v.dims[2] - 1, c[2] + depth); ++k)
        for (int j = std::max(0, c[1] - depth); j <= std::min(v.dims[1] - 1, c[1] + depth); ++j)
          for (int i = std::max(0, c[0] - depth); i <= std::min(v.dims[0] - 1, c[0] + depth); ++i)
            if (con.iblank[b][v.index(i, j, k)] == 0) ++hole_in_stencil;
    }
  }
  EXPECT_EQ(bad_interp, 0u);
  EXPECT_EQ(hole_donor, 0u);
  EXPECT_EQ(hole_in_stencil, 0u);
  std::size_t fringe = 0;
  for (const auto& ib : con.iblank)
    for (int v : ib) fringe += v == -1;
  EXPECT_EQ(fringe, con.receptors.size() + con.orphans.size());
}

}  // namespace carena::overset::testing

namespace carena::overset::testing {

/// Two assemblies are the same: iblank everywhere, the receptors, and the interpolation
/// operator (compared through a smooth field: a point on a face shared by two donor cells, or
/// on the seam of an O-grid where nodes are duplicated, may be given either cell).
inline void expect_same(const std::vector<BlockView>& views, const Connectivity& a,
                        const Connectivity& b) {
  ASSERT_EQ(a.iblank.size(), b.iblank.size());
  for (std::size_t n = 0; n < a.iblank.size(); ++n) EXPECT_TRUE(a.iblank[n] == b.iblank[n]);
  ASSERT_EQ(a.receptors.size(), b.receptors.size());
  std::vector<std::vector<double>> field(views.size());
  for (std::size_t n = 0; n < views.size(); ++n)
    for (std::size_t p = 0; p < views[n].size(); ++p) {
      const Eigen::Vector3d x = views[n].point(p);
      field[n].push_back(std::sin(1.3 * x.x() + 0.7 * x.y()) + std::cos(0.9 * x.z() + 0.4 * x.x()));
    }
  std::size_t differ = 0;
  for (std::size_t r = 0; r < a.receptors.size(); ++r) {
    const auto &x = a.receptors[r], &y = b.receptors[r];
    differ += x.block != y.block || x.point != y.point || x.donor_block != y.donor_block ||
              x.clean != y.clean ||
              std::abs(a.interpolate(x, field) - b.interpolate(y, field)) > 1e-12;
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(a.orphans.size(), b.orphans.size());
}

/// A cylinder O-grid (priority 1) in a Cartesian background (priority 0), one cell thick;
/// `n` refines both grids by n in every direction (the radial stretching ratio 1.05 of the
/// coarse grid becomes 1.05^(1/n), so the refined grids keep the same distribution).
struct TwoLevel {
  grid::Block bg, cyl;
  explicit TwoLevel(int n = 1, double outer = 1.5, int nj = 0)
      : bg(box_block("bg", -3.0, 3.0, 30 * n + 1, -3.0, 3.0, 30 * n + 1, 0.0, 0.2, 2)),
        cyl(ogrid_block("cyl", 0.0, 0.0, 0.5, outer, 48 * n + 1, nj > 0 ? nj : 10 * n + 1, 0.0, 0.2,
                        2, std::pow(1.05, 1.0 / n))) {}
  std::vector<BlockView> views() const { return {view_of(bg, 0, 0), view_of(cyl, 1, 1)}; }
};

}  // namespace carena::overset::testing
