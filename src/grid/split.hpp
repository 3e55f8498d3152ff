// Splits a block into sub-blocks joined by point-matched interfaces (the sub-blocks share their
// interface planes): a multi-block grid made from one block, and the unit of a decomposition over
// MPI ranks. Each direction d is cut into parts[d] pieces of nearly equal point counts; the
// block's patches are restricted to the sub-blocks' faces that lie on them, and every new
// internal face is an Interface patch named "interface" with its partner's block and face.
#pragma once

#include <array>

#include "grid/block.hpp"

namespace carena::grid {

/// Throws carena::Error naming the block when a direction has fewer than 3 points per part or a
/// periodic direction is cut.
Grid split_block(const Block& block, const std::array<int, 3>& parts);

}  // namespace carena::grid
