// Unit tests of the flow solver's layout and metrics: periodic indexing, exact metrics of affine
// grids, the discrete geometric conservation law on a skewed grid and across periodic seams.
#include <gtest/gtest.h>

#include <cmath>

#include "flow/box_grid.hpp"
#include "flow/geometry.hpp"
#include "grid/foil_grid.hpp"
#include "grid/split.hpp"
#include "mms_solution.hpp"

namespace carena::flow {
namespace {

TEST(FlowLayout, PeriodicThinDirectionStoresOnePlane) {
  BoxSpec spec;
  spec.points = {5, 4, 2};
  const auto block = make_box(spec);
  const Layout lay(block);
  EXPECT_TRUE(lay.periodic(2));
  EXPECT_FALSE(lay.periodic(0));
  EXPECT_EQ(lay.n(2), 1);
  EXPECT_EQ(lay.size(), 20u);
  EXPECT_EQ(lay.neighbour({1, 1, 0}, 2, 1), static_cast<long>(lay.index(1, 1, 0)));
  EXPECT_EQ(lay.neighbour({0, 1, 0}, 0, -1), -1);
  EXPECT_NEAR(lay.period(2).z(), 0.1, 1e-15);
}

TEST(FlowGeometry, AffineGridMetricsAreExact) {
  BoxSpec spec;
  spec.points = {6, 5, 2};
  spec.upper = {2.0, 1.0, 0.5};
  const Geometry g(make_box(spec), Layout(make_box(spec)));
  const double hx = 2.0 / 5, hy = 1.0 / 4, hz = 0.5;
  for (std::size_t q = 0; q < g.layout().size(); ++q) {
    EXPECT_NEAR(g.jacobian()[q], hx * hy * hz, 1e-14);
    EXPECT_NEAR(g.b(0, 0)[q], hy * hz, 1e-14);
    EXPECT_NEAR(g.b(1, 1)[q], hx * hz, 1e-14);
    EXPECT_NEAR(g.b(2, 2)[q], hx * hy, 1e-14);
    EXPECT_NEAR(g.b(0, 1)[q], 0.0, 1e-14);
  }
}

// The flags that let the stencils skip cross metrics (Geometry::orthogonal): per block, halos
// included. A box of 11 x 5 x 4 points cut in two along i, its second half sheared in the x-y
// plane by a shear that vanishes on the interface (so that the points there still match): the
// first half's own points have no cross metric, but its halo planes hold the second half's,
// so its x-y pair is not flagged; the second half's x-z and y-z pairs are. The skewed cube
// has none; no diagonal pair is flagged; wherever a flag is set the metric is zero.
TEST(FlowGeometry, OrthogonalPairsAreFoundPerBlockHalosIncluded) {
  BoxSpec spec;
  spec.points = {11, 5, 4};
  spec.thin = false;
  grid::Grid halves = grid::split_block(make_box(spec), {2, 1, 1});
  grid::Block& sheared = halves.blocks[1];
  const double x0 = sheared.point(0, 0, 0).x();  // the interface plane
  for (int k = 0; k < sheared.nk(); ++k) {
    for (int j = 0; j < sheared.nj(); ++j) {
      for (int i = 0; i < sheared.ni(); ++i) {
        const Eigen::Vector3d x = sheared.point(i, j, k);
        sheared.set_point(i, j, k, {x.x() + 0.3 * x.y() * (x.x() - x0), x.y(), x.z()});
      }
    }
  }
  const Geometry two(halves, Layout(halves));
  const Layout& lay = two.layout();
  ASSERT_EQ(lay.blocks(), 2);
  double own = 0.0, halo = 0.0;  // |g^01| over the first half's own and halo points
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (lay.ijk(q).block != 0) continue;
    (lay.real(q) ? own : halo) += std::abs(two.g(0, 1)[q]);
  }
  EXPECT_EQ(own, 0.0);
  EXPECT_GT(halo, 0.0);
  const grid::Block skewed = test::skewed_cube(7);
  const Geometry alone(skewed, Layout(skewed));
  for (int j = 0; j < 3; ++j) {
    for (int l = 0; l < 3; ++l) {
      const bool cross = l != j;
      const bool xy = (j == 0 && l == 1) || (j == 1 && l == 0);
      EXPECT_EQ(two.orthogonal(0, j, l), cross && !xy) << j << l;
      EXPECT_EQ(two.orthogonal(1, j, l), cross && !xy) << j << l;
      EXPECT_FALSE(alone.orthogonal(0, j, l)) << j << l;
      for (std::size_t q = 0; q < lay.size(); ++q) {
        if (cross && two.orthogonal(lay.ijk(q).block, j, l)) {
          EXPECT_EQ(two.g(j, l)[q], 0.0);
        }
      }
    }
  }
}

TEST(FlowGeometry, GclHoldsToRoundOffOnSkewedGrid) {
  const auto block = test::skewed_cube(9);
  const Geometry g(block, Layout(block));
  for (int i = 0; i < 3; ++i) {
    for (double r : g.gcl_residual(i)) EXPECT_LT(std::abs(r), 1e-13);
  }
}

TEST(FlowGeometry, GclHoldsAcrossPeriodicSeam) {
  // A warped annulus sector periodic in i (a full ring, period zero) and thin in k.
  grid::Block b("ring", 17, 6, 2);
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < 6; ++j) {
      for (int i = 0; i < 17; ++i) {
        const double th = -2.0 * M_PI * i / 16.0;
        const double r = 1.0 + 0.3 * j + 0.05 * std::sin(3.0 * th);
        b.set_point(i, j, k, {r * std::cos(th), r * std::sin(th), 0.2 * k});
      }
    }
  }
  b.set_face(grid::Face::IMin, grid::BoundaryKind::Periodic, "seam");
  b.set_face(grid::Face::IMax, grid::BoundaryKind::Periodic, "seam");
  b.set_face(grid::Face::KMin, grid::BoundaryKind::Periodic, "thin");
  b.set_face(grid::Face::KMax, grid::BoundaryKind::Periodic, "thin");
  const Layout lay(b);
  ASSERT_EQ(lay.n(0), 16);
  const Geometry g(b, lay);
  for (int i = 0; i < 3; ++i) {
    for (double r : g.gcl_residual(i)) EXPECT_LT(std::abs(r), 1e-13);
  }
  for (double jac : g.jacobian()) EXPECT_GT(jac, 0.0);
}

// The C-grid's wake cut ends at the closed trailing edge, where the halo continues through a
// pinched edge (parallel::BlockHalos) that the trailing edge's own wall points do not see along
// j (flow::Layout). The metrics take their differences through it all the same, so that the GCL
// holds at every point, the cut's last points included (with the trailing edge's metrics
// one-sided in j it left 4 % of D_j y there on cases/naca0012_a0.toml's grid).
TEST(FlowGeometry, GclHoldsOnTheCGridThroughItsTrailingEdge) {
  grid::FoilParams fp;
  fp.side_points = 33;
  fp.nj = 17;
  fp.wake_points = 13;
  const grid::Grid g = grid::single_block_grid(grid::generate_foil(fp));
  const Layout lay(g);
  const Geometry geo(g, lay);
  double scale = 0.0;
  for (int l = 0; l < 3; ++l)
    for (int c = 0; c < 3; ++c)
      for (double v : geo.b(l, c)) scale = std::max(scale, std::abs(v));
  // every point the continuity equation is solved at: the wall's points (the trailing edge,
  // where the stencils turn one-sided along the wall) and the halo are left out
  const int nw = fp.wake_points - 1, ni = lay.n(0, 0);
  for (int i = 0; i < 3; ++i) {
    double worst = 0.0, at_cut_end = 0.0;
    const auto res = geo.gcl_residual(i);
    for (std::size_t q = 0; q < res.size(); ++q) {
      const auto p = lay.ijk(q);
      if (!lay.real(q) || (p[1] == 0 && p[0] >= nw && p[0] <= ni - 1 - nw)) continue;
      worst = std::max(worst, std::abs(res[q]));
      if (p[1] == 0 && (p[0] == nw - 1 || p[0] == ni - nw)) at_cut_end += 1.0;
    }
    EXPECT_EQ(at_cut_end, 4.0);  // the cut's last point on each side, both k planes
    EXPECT_LT(worst, 1e-12 * scale) << "component " << i;
  }
}

}  // namespace
}  // namespace carena::flow
