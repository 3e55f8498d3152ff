// Donor-cell search in one block: a k-d tree (PointTree) over the centres of a sub-sample of
// the cells gives starting cells, and a stencil walk (Newton inversion of the trilinear map of
// the current cell, then a step towards the parametric coordinates that lie outside [0, 1])
// reaches the containing cell. A hint cell (the previous step's donor, or the donor of the
// previous point in the sweep) is tried first, which makes most searches O(1).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>

#include "overset/block_view.hpp"
#include "overset/point_tree.hpp"

namespace carena::overset {

/// Per direction, whether the block's first and last point planes coincide (an O-grid's seam,
/// to 1e-12 of the diagonal of `bounds`, the block's bounding box).
std::array<bool, 3> seams(const BlockView& block, const Eigen::AlignedBox3d& bounds);

struct CellHit {
  std::int64_t cell = -1;
  Eigen::Vector3d uvw{0.5, 0.5, 0.5};
};

/// Parametric tolerance of "inside a cell".
inline constexpr double kCellInsideEps = 1e-9;

/// The hit for p found in cell c at uvw, moved to a lower neighbour where p lies on their
/// shared face (within eps; across a seam, the last cell): the donor cell and its weights then
/// depend on the point alone, not on where a walk came from.
CellHit settle(const BlockView& block, const std::array<bool, 3>& seam, const Eigen::Vector3d& p,
               std::array<int, 3> c, Eigen::Vector3d uvw, double eps = kCellInsideEps);

/// The stencil walk from cell `start` (CellLocator::walk) on a block with these seams.
bool walk_to_cell(const BlockView& block, const std::array<bool, 3>& seam, const Eigen::Vector3d& p,
                  std::int64_t start, CellHit& hit);

class CellLocator {
 public:
  /// `stride`: one cell in stride^3 (per direction, where the block is long enough) seeds the tree.
  CellLocator(const BlockView& block, int stride);

  const BlockView& block() const { return block_; }
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }
  /// Finds the cell that contains p (parametric coordinates within [-eps, 1 + eps]); the walk
  /// starts from `hint` (-1: none), then from the nearest seed cells.
  bool find(const Eigen::Vector3d& p, std::int64_t hint, CellHit& hit) const;
  /// Walks from one cell; false when the walk leaves the block or stalls.
  bool walk(const Eigen::Vector3d& p, std::int64_t start, CellHit& hit) const;

  static constexpr double kInsideEps = kCellInsideEps;

 private:
  std::array<bool, 3> seam_{false, false, false};  ///< first and last planes coincide
  BlockView block_;
  Eigen::AlignedBox3d bounds_;
  std::vector<std::int64_t> seed_cells_;
  std::unique_ptr<PointTree> seeds_;
  double reject_radius_ = 0.0;  ///< a point farther than this from every seed is outside
};

}  // namespace carena::overset
