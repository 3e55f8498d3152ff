#include "overset/reweight.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "core/error.hpp"
#include "overset/assembler.hpp"
#include "overset/cell_locator.hpp"
#include "overset/trilinear.hpp"

namespace carena::overset {

namespace {

double smallest_edge(const CellPoints& x) {
  // the 12 edges of the hexahedron, nodes n = a + 2 b + 4 c
  double h = std::numeric_limits<double>::infinity();
  for (int n = 0; n < 8; ++n) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if ((n & bit) == 0) {
        h = std::min(
            h, (x[static_cast<std::size_t>(n)] - x[static_cast<std::size_t>(n | bit)]).norm());
      }
    }
  }
  return h;
}

}  // namespace

Reweighting reweight(Connectivity& con, const std::vector<BlockView>& forecast,
                     const std::vector<BlockView>& current, double max_shift_fraction) {
  if (forecast.size() != current.size() || current.size() != con.iblank.size()) {
    throw Error(
        "overset reweight: the forecast, the current blocks and the connectivity differ "
        "in their number of blocks");
  }
  Reweighting out;
  for (std::size_t b = 0; b < current.size(); ++b) {
    if (forecast[b].dims != current[b].dims)
      throw Error("overset reweight: block '" + current[b].name + "' changed its dimensions");
    for (std::size_t p = 0; p < current[b].size(); ++p)
      out.shift = std::max(out.shift, (current[b].point(p) - forecast[b].point(p)).norm());
  }
  if (con.receptors.empty()) {
    out.reason = "the connectivity has no receptors to measure the shift against";
    return out;
  }
  out.smallest_edge = std::numeric_limits<double>::infinity();
  for (const Receptor& r : con.receptors) {
    const BlockView& donor = current[static_cast<std::size_t>(r.donor_block)];
    out.smallest_edge =
        std::min(out.smallest_edge, smallest_edge(donor.cell_points(donor.cell_index(
                                        r.donor_cell[0], r.donor_cell[1], r.donor_cell[2]))));
  }
  if (!(out.shift <= max_shift_fraction * out.smallest_edge)) {
    out.reason = "the blocks moved " + std::to_string(out.shift) +
                 " from the forecast, more than " + std::to_string(max_shift_fraction) +
                 " of the smallest donor cell's edge (" + std::to_string(out.smallest_edge) + ")";
    return out;
  }
  // per donor block, made when first needed: its padded bounds and seams (as the donor
  // search has them), and a locator for a receptor the walk from its old cell does not reach
  struct Donor {
    bool ready = false;
    Eigen::AlignedBox3d bounds;
    std::array<bool, 3> seam{false, false, false};
    std::unique_ptr<CellLocator> locator;
  };
  std::vector<Donor> donors(current.size());
  std::vector<Receptor> next = con.receptors;
  for (Receptor& r : next) {
    const BlockView& donor = current[static_cast<std::size_t>(r.donor_block)];
    const BlockView& own = current[static_cast<std::size_t>(r.block)];
    const std::size_t cell = donor.cell_index(r.donor_cell[0], r.donor_cell[1], r.donor_cell[2]);
    const Eigen::Vector3d p = own.point(r.point);
    r.x = p;
    // one rigid body: the relative positions, and so the weights, are those it was built with
    // (the group's connectivity, cached by the assembler from the positions as built)
    if (own.group == donor.group) continue;
    Donor& d = donors[static_cast<std::size_t>(r.donor_block)];
    if (!d.ready) {
      for (std::size_t q = 0; q < donor.size(); ++q) d.bounds.extend(donor.point(q));
      const double pad = 1e-10 * d.bounds.diagonal().norm();
      d.bounds.min().array() -= pad;
      d.bounds.max().array() += pad;
      d.seam = seams(donor, d.bounds);
      d.ready = true;
    }
    // The donor search's own steps: the walk from the old cell, then (across an O-grid's seam,
    // where the walk does not wrap) the search from the nearest seed cells.
    CellHit hit;
    bool found = d.bounds.contains(p) &&
                 walk_to_cell(donor, d.seam, p, static_cast<std::int64_t>(cell), hit);
    if (!found && d.bounds.contains(p)) {
      if (!d.locator)
        d.locator = std::make_unique<CellLocator>(donor, AssemblyOptions{}.search_stride);
      found = d.locator->find(p, -1, hit);
    }
    if (!found) {
      out.reason = "receptor " + std::to_string(r.point) + " of block '" + own.name +
                   "' left the donor block '" + donor.name + "'";
      return out;
    }
    if (static_cast<std::size_t>(hit.cell) != cell) {
      // Into a neighbouring cell: usable if its points stand as the old cell's had to (all
      // active for a clean receptor, none a hole otherwise).
      const auto& iblank = con.iblank[static_cast<std::size_t>(r.donor_block)];
      const auto nodes = donor.cell_nodes(static_cast<std::size_t>(hit.cell));
      if (!r.clean) {
        // its old stencil held fringe points, which made the classification promote points
        // around it: whether the new one would be chosen is the classification's to say
        out.reason = "receptor " + std::to_string(r.point) + " of block '" + own.name +
                     "', whose stencil holds fringe points, moved into another donor cell";
        return out;
      }
      for (const std::size_t q : nodes) {
        if (iblank[q] != 1) {
          out.reason = "receptor " + std::to_string(r.point) + " of block '" + own.name +
                       "' moved into a donor cell with " +
                       (iblank[q] == 0 ? "a hole" : "a fringe point") + " of block '" + donor.name +
                       "'";
          return out;
        }
      }
      r.donor_cell = donor.cell_ijk(static_cast<std::size_t>(hit.cell));
      r.donor_points = nodes;
      ++out.changed_cells;
    }
    r.uvw = hit.uvw;
    r.weights = trilinear_weights(hit.uvw);
    ++out.reweighted;
  }
  con.receptors = std::move(next);
  for (Orphan& o : con.orphans) o.x = current[static_cast<std::size_t>(o.block)].point(o.point);
  out.accepted = true;
  return out;
}

}  // namespace carena::overset
