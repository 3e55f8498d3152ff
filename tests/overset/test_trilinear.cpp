// Trilinear map inversion: Newton reaches 1e-12 in the parametric coordinates on strongly
// skewed, non-planar cells, and the 8-node weights reproduce linear fields to round-off.
#include <gtest/gtest.h>

#include <random>

#include "overset/trilinear.hpp"

namespace carena::overset {
namespace {

/// A unit cube sheared, stretched, rotated and with every node displaced by up to +-0.3:
/// faces are non-planar and angles far from 90 degrees. Rejected if the map folds (the
/// Jacobian must keep its sign at the corners and the centre).
bool skewed_cell(std::mt19937& rng, CellPoints& x) {
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), shear(-0.8, 0.8);
  Eigen::Matrix3d a;
  a << 1.0, shear(rng), shear(rng), 0.0, 0.3, shear(rng), 0.0, 0.0, 2.5;
  const Eigen::Matrix3d rot =
      (Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  for (std::size_t n = 0; n < 8; ++n) {
    const Eigen::Vector3d c(static_cast<double>(n & 1), static_cast<double>((n >> 1) & 1),
                            static_cast<double>((n >> 2) & 1));
    x[n] = rot * a * (c + Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng))) +
           Eigen::Vector3d(5.0, -3.0, 2.0);
  }
  const double j0 = trilinear_jacobian(x, {0.5, 0.5, 0.5}).determinant();
  for (std::size_t n = 0; n < 8; ++n) {
    const Eigen::Vector3d c(static_cast<double>(n & 1), static_cast<double>((n >> 1) & 1),
                            static_cast<double>((n >> 2) & 1));
    if (trilinear_jacobian(x, c).determinant() / j0 < 0.1) return false;
  }
  return true;
}

TEST(Trilinear, WeightsArePartitionOfUnityAndNodal) {
  for (std::size_t n = 0; n < 8; ++n) {
    const Eigen::Vector3d c(static_cast<double>(n & 1), static_cast<double>((n >> 1) & 1),
                            static_cast<double>((n >> 2) & 1));
    const auto w = trilinear_weights(c);
    for (std::size_t m = 0; m < 8; ++m) EXPECT_DOUBLE_EQ(w[m], m == n ? 1.0 : 0.0);
  }
  const auto w = trilinear_weights({0.3, 0.7, 0.1});
  double s = 0.0;
  for (double v : w) s += v;
  EXPECT_NEAR(s, 1.0, 1e-15);
}

TEST(Trilinear, NewtonInvertsSkewedCellsAndReproducesLinearFields) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int cells = 0, worst_iterations = 0;
  double worst_uvw = 0.0, worst_field = 0.0;
  while (cells < 200) {
    CellPoints x;
    if (!skewed_cell(rng, x)) continue;
    ++cells;
    const Eigen::Vector3d g(0.7, -1.3, 2.1);  // linear field f = g . x + 4
    for (int s = 0; s < 20; ++s) {
      const Eigen::Vector3d uvw(unit(rng), unit(rng), unit(rng));
      const Eigen::Vector3d p = trilinear_map(x, uvw);
      const Inversion inv = invert_trilinear(x, p);
      ASSERT_TRUE(inv.converged);
      worst_iterations = std::max(worst_iterations, inv.iterations);
      worst_uvw = std::max(worst_uvw, (inv.uvw - uvw).cwiseAbs().maxCoeff());
      const auto w = trilinear_weights(inv.uvw);
      double f = 0.0;
      for (std::size_t n = 0; n < 8; ++n) f += w[n] * (g.dot(x[n]) + 4.0);
      worst_field = std::max(worst_field, std::abs(f - (g.dot(p) + 4.0)));
    }
  }
  // Newton converges quadratically: the last correction below 1e-12 leaves errors at
  // round-off of O(1) coordinates (|x| ~ 10 here, so 1e-12 absolute for the field).
  EXPECT_LT(worst_uvw, 1e-12);
  EXPECT_LT(worst_field, 1e-12);
  EXPECT_LE(worst_iterations, 12);
}

TEST(Trilinear, SmallCellsFarFromTheOriginConvergeAtTheirRoundOff) {
  // A 10 um cube 100 m from the origin (a ship's near-wall cell): the coordinates' round-off,
  // eps |x| / h = 2e-9 in u, is far above the 1e-12 tolerance, which Newton can then never
  // meet. It must stop converged at the round-off instead, with the point found inside.
  const double h = 1e-5;
  const Eigen::Vector3d o(100.0, -40.0, 7.0);
  CellPoints x;
  for (std::size_t n = 0; n < 8; ++n)
    x[n] = o + h * Eigen::Vector3d(static_cast<double>(n & 1), static_cast<double>((n >> 1) & 1),
                                   1.1 * static_cast<double>((n >> 2) & 1));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> in(0.0, 1.0);
  for (int m = 0; m < 200; ++m) {
    const Eigen::Vector3d uvw(in(rng), in(rng), in(rng));
    const Inversion r = invert_trilinear(x, trilinear_map(x, uvw));
    ASSERT_TRUE(r.converged) << m;
    EXPECT_LT((r.uvw - uvw).cwiseAbs().maxCoeff(), 1e-7) << m;  // 50 times the round-off
    EXPECT_TRUE(inside_unit_cube(r.uvw, 1e-7)) << m;
  }
}

TEST(Trilinear, PointsOutsideGiveCoordinatesOutsideTheUnitCube) {
  CellPoints x;
  for (std::size_t n = 0; n < 8; ++n) {
    x[n] = Eigen::Vector3d(static_cast<double>(n & 1), static_cast<double>((n >> 1) & 1),
                           static_cast<double>((n >> 2) & 1));
  }
  const Inversion inv = invert_trilinear(x, {2.5, 0.5, -0.5});
  ASSERT_TRUE(inv.converged);
  EXPECT_NEAR(inv.uvw.x(), 2.5, 1e-12);
  EXPECT_NEAR(inv.uvw.z(), -0.5, 1e-12);
  EXPECT_FALSE(inside_unit_cube(inv.uvw, 1e-9));
  EXPECT_NEAR(cell_volume(x), 1.0, 1e-15);
}

}  // namespace
}  // namespace carena::overset
