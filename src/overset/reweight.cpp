#include "overset/reweight.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "core/error.hpp"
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
  std::vector<std::optional<std::array<bool, 3>>> seam(current.size());
  std::vector<Receptor> next = con.receptors;
  for (Receptor& r : next) {
    const BlockView& donor = current[static_cast<std::size_t>(r.donor_block)];
    const BlockView& own = current[static_cast<std::size_t>(r.block)];
    const std::size_t cell = donor.cell_index(r.donor_cell[0], r.donor_cell[1], r.donor_cell[2]);
    const Eigen::Vector3d p = own.point(r.point);
    r.x = p;
    // one rigid body: the relative positions, and so the weights, are those it was built with
    if (own.group == donor.group) continue;
    auto& s = seam[static_cast<std::size_t>(r.donor_block)];
    if (!s) {
      Eigen::AlignedBox3d bounds;
      for (std::size_t q = 0; q < donor.size(); ++q) bounds.extend(donor.point(q));
      // as the donor search pads its blocks' boxes
      const double pad = 1e-10 * bounds.diagonal().norm();
      bounds.min().array() -= pad;
      bounds.max().array() += pad;
      s = seams(donor, bounds);
    }
    // the walk of the donor search, from the old cell: the same cell and weights for the point
    CellHit hit;
    if (!walk_to_cell(donor, *s, p, static_cast<std::int64_t>(cell), hit)) {
      out.reason = "receptor " + std::to_string(r.point) + " of block '" + own.name +
                   "' left the donor block '" + donor.name + "'";
      return out;
    }
    if (static_cast<std::size_t>(hit.cell) != cell) {
      // Into a neighbouring cell: usable if its points stand as the old cell's had to (all
      // active for a clean receptor, none a hole otherwise).
      const auto& iblank = con.iblank[static_cast<std::size_t>(r.donor_block)];
      const auto nodes = donor.cell_nodes(static_cast<std::size_t>(hit.cell));
      for (const std::size_t q : nodes) {
        if (iblank[q] == 0 || (r.clean && iblank[q] != 1)) {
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
