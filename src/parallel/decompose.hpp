// Blocks over MPI ranks: the largest block first, each to the rank with the fewest points so far
// (longest-processing-time list scheduling, within 4/3 of the best balance). Blocks are not cut
// here: grid::split_block makes sub-blocks first when there are fewer blocks than ranks or
// they balance badly.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "grid/block.hpp"

namespace carena::parallel {

struct Decomposition {
  std::vector<int> rank_of_block;
  std::vector<std::size_t> points;  ///< per rank
  /// Largest rank load over the mean (1 is perfect balance).
  double imbalance() const;
  /// One line per rank: its blocks and points, then the imbalance (the load-balance report).
  std::string report(const grid::Grid& grid) const;
};

/// Throws carena::Error when there are fewer blocks than ranks.
Decomposition decompose(const grid::Grid& grid, int ranks);

/// The longest direction of a block that may be cut (not periodic), or -1.
int cut_direction(const grid::Block& block);

/// Part counts per block (grid::split_grid) with which decompose() spreads the grid over
/// `ranks` within `target` (the busiest rank's points over the mean): the block with the
/// largest pieces gets one more part along its longest direction that is not periodic, until
/// the balance is met or that block cannot be cut further (at least 3 points a part). Blocks
/// with interfaces (to others or to themselves) are cut like any other with `cut_joined`,
/// grid::split_grid cutting their interfaces with them, and stay whole without it. All
/// {1, 1, 1} when the blocks balance as they are.
std::vector<std::array<int, 3>> balancing_cuts(const grid::Grid& grid, int ranks,
                                               double target = 1.1, bool cut_joined = true);

}  // namespace carena::parallel
