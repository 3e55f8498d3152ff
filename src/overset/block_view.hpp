// Non-owning descriptors of the structured blocks the overset assembler connects: dimensions,
// coordinates, an optional input iblank, wall and overset-outer-boundary face ranges, a group
// (blocks that move together as one body) and a priority. The engine reads nothing else, so it
// is tested alone and fed by any grid container (carena::grid::Block through view_of).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "grid/block.hpp"

namespace carena::overset {

/// A rectangle of points on one block face: half-open tangential point ranges in the face's
/// remaining directions in (i, j, k) order, as in grid::Patch; end = -1 means to the last point.
struct FaceRange {
  grid::Face face = grid::Face::IMin;
  std::array<int, 2> begin{0, 0};
  std::array<int, 2> end{-1, -1};
};

/// Inclusive point index box {lo_i, lo_j, lo_k, hi_i, hi_j, hi_k} of a face range.
struct IndexBox {
  std::array<int, 3> lo{0, 0, 0};
  std::array<int, 3> hi{0, 0, 0};
};

struct BlockView {
  std::string name;
  std::array<int, 3> dims{0, 0, 0};  ///< points along i, j, k (each at least 2); i fastest
  const double* x = nullptr;
  const double* y = nullptr;
  const double* z = nullptr;
  /// Optional input: points with iblank 0 are excluded beforehand (treated as holes).
  const int* iblank = nullptr;
  /// Solid walls: they close the group's body surface, which cuts holes in other groups.
  std::vector<FaceRange> walls;
  /// Overset outer boundaries: their fringe_depth point layers are receptors.
  std::vector<FaceRange> outer;
  /// Blocks of one group move together: they do not cut each other and their mutual donor
  /// search is computed once while the group moves rigidly.
  int group = 0;
  /// Higher priority wins a point outright; equal priorities compare cell volumes.
  int priority = 0;
  /// False for walls that bound the domain (a tank floor) rather than a body.
  bool cuts_holes = true;
  /// Blocks (indices among the views) joined to this one by point-matched interfaces: they
  /// continue it and share its interface points, so they neither donate to it nor take its
  /// donations (a background split into sub-blocks stays one grid).
  std::vector<int> joined;

  std::size_t size() const {
    return static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) *
           static_cast<std::size_t>(dims[2]);
  }
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(dims[0]) *
               (static_cast<std::size_t>(j) +
                static_cast<std::size_t>(dims[1]) * static_cast<std::size_t>(k));
  }
  std::array<int, 3> ijk(std::size_t n) const {
    const auto ni = static_cast<std::size_t>(dims[0]);
    const auto nj = static_cast<std::size_t>(dims[1]);
    return {static_cast<int>(n % ni), static_cast<int>((n / ni) % nj),
            static_cast<int>(n / (ni * nj))};
  }
  Eigen::Vector3d point(std::size_t n) const { return {x[n], y[n], z[n]}; }
  /// Number of cells and the linear index of cell (i, j, k) (its lowest node).
  std::size_t cells() const {
    return static_cast<std::size_t>(dims[0] - 1) * static_cast<std::size_t>(dims[1] - 1) *
           static_cast<std::size_t>(dims[2] - 1);
  }
  std::size_t cell_index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(dims[0] - 1) *
               (static_cast<std::size_t>(j) +
                static_cast<std::size_t>(dims[1] - 1) * static_cast<std::size_t>(k));
  }
  std::array<int, 3> cell_ijk(std::size_t c) const {
    const auto ci = static_cast<std::size_t>(dims[0] - 1);
    const auto cj = static_cast<std::size_t>(dims[1] - 1);
    return {static_cast<int>(c % ci), static_cast<int>((c / ci) % cj),
            static_cast<int>(c / (ci * cj))};
  }
  /// The 8 node indices of a cell, node n = a + 2 b + 4 c at (i + a, j + b, k + c).
  std::array<std::size_t, 8> cell_nodes(std::size_t c) const;
  std::array<Eigen::Vector3d, 8> cell_points(std::size_t c) const;
  /// Inclusive point box of a face range (throws carena::Error when out of the block).
  IndexBox box(const FaceRange& range) const;
};

/// A view of a grid block: Wall patches become walls, Overset patches outer boundaries; the
/// block's own iblank (the assembler's output) is not read. The block must outlive the view.
BlockView view_of(const grid::Block& block, int group, int priority);

}  // namespace carena::overset
