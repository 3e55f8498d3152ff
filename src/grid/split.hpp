// Splits a block into sub-blocks joined by point-matched interfaces (the sub-blocks share their
// interface planes): a multi-block grid made from one block, and the unit of a decomposition over
// MPI ranks. Each direction d is cut into parts[d] pieces of nearly equal point counts; the
// block's patches are restricted to the sub-blocks' faces that lie on them, and every new
// internal face is an Interface patch named "interface" with its partner's block and face.
#pragma once

#include <array>
#include <vector>

#include "grid/block.hpp"

namespace carena::grid {

/// Throws carena::Error naming the block when a direction has fewer than 3 points per part or a
/// periodic direction is cut. An interface of the block with itself (a C-grid's wake cut; its
/// neighbour_block is `self`, the block's index in its grid) is cut with the block: each piece
/// of the patch on a sub-block joins the sub-block(s) that hold its image across the
/// interface. A block with interfaces to other blocks is cut with its grid (split_grid); here
/// it can only stay whole ({1, 1, 1}: the block as it is).
Grid split_block(const Block& block, const std::array<int, 3>& parts, int self = 0);

/// Where a block of a cut grid lies in the grid it was cut from.
struct BlockOrigin {
  int block = 0;                       ///< the uncut block
  std::array<int, 3> offset{0, 0, 0};  ///< the uncut block's index of its point (0, 0, 0)
  std::array<int, 3> dims{0, 0, 0};
};

/// Every block b of `grid` cut into parts[b] (as split_block cuts one); the sub-blocks of a
/// block follow one another in block order, with the interfaces renumbered. An interface between
/// two blocks, either of them cut or both, is cut as a block's interface with itself is: each
/// piece of the patch on a sub-block joins the sub-blocks of the partner that hold its image
/// (the index maps from grid::match_interfaces on the uncut grid, whose errors it passes on).
/// `origin`, when given, receives every new block's place in the uncut grid.
Grid split_grid(const Grid& grid, const std::vector<std::array<int, 3>>& parts,
                std::vector<BlockOrigin>* origin = nullptr);

}  // namespace carena::grid
