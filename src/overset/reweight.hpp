// The lagged assembly of a body moved by the flow: its connectivity is assembled in its own
// thread for a forecast of the next step's pose, and reweight() then brings it to the pose the
// step actually has. Each receptor's donor cell is found again by the donor search's own steps
// at the blocks' current positions (the stencil walk from its old cell, then, where the walk
// fails, as across an O-grid's seam, the search from the nearest seed cells: CellLocator), and
// its parametric coordinates and weights by the same Newton inversion. So where the
// classification is the one the direct assembly would make, the result is the direct
// assembly's, bit for bit. A receptor that crossed into a neighbouring cell keeps it only if
// its stencil was clean and every point of the new cell is active. Receptors whose donor is in
// their own group (one rigid body) keep their weights: the group's internal connectivity does
// not change as it moves (the assembler caches it from the positions as built).
//
// The classification itself (iblank, the hole cut, the fringe layers, each receptor's donor
// block) stays the forecast's. The forecast is refused, and the caller assembles directly, when
// the blocks moved farther from it than `max_shift_fraction` of the smallest edge of any donor
// cell, when a receptor left its donor block, or when it crossed into a cell it may not take.
// The shift bound keeps the forecast's classification within that fraction of a cell of the
// true one; it does not make it the direct assembly's (a point within the shift of a wall, or a
// donor choice between grids of equal priority decided by cell volumes, may fall the other way).
#pragma once

#include <string>
#include <vector>

#include "overset/block_view.hpp"
#include "overset/connectivity.hpp"

namespace carena::overset {

struct Reweighting {
  bool accepted = false;
  std::string reason;             ///< why the forecast was refused (empty when accepted)
  std::size_t reweighted = 0;     ///< receptors given new weights
  std::size_t changed_cells = 0;  ///< of them, those that moved into a neighbouring donor cell
  double shift = 0.0;             ///< the largest point displacement from the forecast
  double smallest_edge = 0.0;     ///< of the donor cells, at the current positions
};

/// `forecast` holds the blocks as the connectivity was assembled, `current` as they are now
/// (the same blocks, in the same order). On success updates `con` in place (receptor and
/// orphan coordinates, parametric coordinates, weights); on refusal leaves it unchanged.
Reweighting reweight(Connectivity& con, const std::vector<BlockView>& forecast,
                     const std::vector<BlockView>& current, double max_shift_fraction = 0.05);

}  // namespace carena::overset
