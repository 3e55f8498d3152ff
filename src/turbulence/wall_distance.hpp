// Distance from every grid point to the nearest no-slip wall, as the SST model's blending
// functions and the DDES length scales need it (Menter 1994, AIAA J. 32(8) 1598-1605; the wall
// distance d in F1, F2 and the omega wall value). Exact to the wall surface as the grid
// resolves it: every wall quad of every block (the four points of a face cell whose condition
// is a wall) split into two triangles, the closest point on those triangles found through a
// bounding-volume hierarchy (overset::TriangleTree). The distance to the true, curved wall then
// differs by at most the facets' sagitta, O(h^2). Over MPI every rank contributes its own wall
// quads and all ranks query the union, so a wall on another rank counts. One-cell-thick 2D
// grids (a flat direction) take their quads across one period, so the wall is a strip and the
// distance is the 2D one; a wall quad across a periodic seam takes the period's translation.
// update() recomputes the distances from the current positions: the SST model calls it after
// every overset re-assembly when bodies move relative to each other.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "flow/boundary.hpp"
#include "flow/geometry.hpp"

namespace carena::turbulence {

class WallDistance {
 public:
  /// Walls are the boundary points whose condition is of kind Wall.
  WallDistance(const flow::Geometry& geometry, const flow::BoundaryMap& boundaries);

  /// Recomputes the distances from the current point positions.
  void update();
  /// Distance of every stored point (halos included); +infinity where the grid has no wall.
  const std::vector<double>& distance() const { return distance_; }
  /// Wall triangles over all ranks.
  std::size_t wall_triangles() const { return triangles_; }

 private:
  /// This rank's wall triangles, nine coordinates each (three corners); `problem` names a
  /// grid whose walls cannot be triangulated (empty otherwise).
  std::vector<double> local_triangles(std::string& problem) const;

  const flow::Geometry& geo_;
  const flow::BoundaryMap& bcs_;
  std::vector<double> wall_;  ///< 1 at wall points, copies included
  std::vector<double> distance_;
  std::size_t triangles_ = 0;
};

}  // namespace carena::turbulence
