// Overlapping test grids for the overset flow coupling: the skewed cube of the manufactured
// solution (mms_solution.hpp) as a background and a warped box inside it, rotated and shifted,
// whose six faces are overset outer boundaries.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>

#include "grid/block.hpp"

namespace carena::flow::test {

/// A box of side `side` and n^3 points, its lines warped (no line straight), rotated by 0.5 rad
/// about z and then 0.3 rad about x, centred at `centre`; every face an overset boundary.
inline grid::Block rotated_box(const std::string& name, int n, double side,
                               const Eigen::Vector3d& centre) {
  grid::Block b(name, n, n, n);
  const double pi = std::numbers::pi;
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const double a = static_cast<double>(i) / (n - 1) - 0.5;
        const double c = static_cast<double>(j) / (n - 1) - 0.5;
        const double e = static_cast<double>(k) / (n - 1) - 0.5;
        const Eigen::Vector3d local(a + 0.04 * std::sin(pi * (c + 0.5)) * std::sin(pi * (e + 0.5)),
                                    c + 0.04 * std::sin(pi * (a + 0.5)) * std::sin(pi * (e + 0.5)),
                                    e + 0.03 * std::sin(pi * (a + 0.5)) * std::sin(pi * (c + 0.5)));
        b.set_point(i, j, k, centre + r * (side * local));
      }
    }
  }
  for (int face = 0; face < 6; ++face)
    b.set_face(static_cast<grid::Face>(face), grid::BoundaryKind::Overset, "overset");
  return b;
}

}  // namespace carena::flow::test
