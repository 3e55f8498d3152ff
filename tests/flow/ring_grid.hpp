// A ring of points between radii r1 (j = 0, wall patch "inner") and r2 (j = nj - 1, "outer"),
// one cell of thickness dz in z, periodic around ("seam") and across ("thin"); i turns
// clockwise so that the grid is right-handed, as the flow solver requires. For the Couette and
// moving-grid tests.
#pragma once

#include <cmath>
#include <numbers>

#include "grid/block.hpp"

namespace carena::flow::testing {

inline grid::Block ring_block(int ni, int nj, double r1, double r2, double dz) {
  grid::Block b("ring", ni, nj, 2);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) {
        const double th = -2.0 * std::numbers::pi * i / (ni - 1);
        const double r = r1 + (r2 - r1) * j / (nj - 1);
        b.set_point(i, j, k, {r * std::cos(th), r * std::sin(th), dz * k});
      }
  b.set_face(grid::Face::IMin, grid::BoundaryKind::Periodic, "seam");
  b.set_face(grid::Face::IMax, grid::BoundaryKind::Periodic, "seam");
  b.set_face(grid::Face::JMin, grid::BoundaryKind::Wall, "inner");
  b.set_face(grid::Face::JMax, grid::BoundaryKind::Wall, "outer");
  b.set_face(grid::Face::KMin, grid::BoundaryKind::Periodic, "thin");
  b.set_face(grid::Face::KMax, grid::BoundaryKind::Periodic, "thin");
  return b;
}

}  // namespace carena::flow::testing
