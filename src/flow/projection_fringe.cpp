// The overset part of the projection: the enclosed regions of each grid's inner fringe, each
// of which the fringe mass balance and the conservative correction close by itself
// (docs/overset.md).
#include <mpi.h>

#include <algorithm>
#include <vector>

#include "flow/projection.hpp"

namespace carena::flow {

namespace {
std::size_t uz(long v) {
  return static_cast<std::size_t>(v);
}
}  // namespace

void Projection::label_fringe_regions() {
  region_.clear();
  regions_ = 0;
  const OversetRows* o = bcs_.overset();
  if (o == nullptr) return;
  const Layout& lay = geo_.layout();
  const std::size_t n = lay.size();
  const auto receptor = [&](std::size_t q) {
    return o->role(q) == OversetRole::Interpolated && o->inner(q);
  };
  // Every enclosed point starts with its own global number; each takes the smallest of its
  // enclosed neighbours' until nothing changes anywhere (forward and backward sweeps, the
  // copies refreshed from their owners in between): a region ends with its smallest number.
  std::vector<double> label(n, -1.0);
  std::vector<std::size_t> points;
  const double offset = static_cast<double>(lay.rank()) * lay.max(static_cast<double>(n));
  for (std::size_t q = 0; q < n; ++q) {
    if (!lay.owned(q) || !(receptor(q) || o->role(q) == OversetRole::Hole)) continue;
    label[q] = offset + static_cast<double>(q);
    points.push_back(q);
  }
  lay.exchange(label);
  const auto relax = [&](std::size_t q) {
    bool changed = false;
    const Ijk ijk = lay.ijk(q);
    for (int d = 0; d < 3; ++d) {
      if (lay.flat(ijk.block, d)) continue;
      for (int s = -1; s <= 1; s += 2) {
        const long nb = lay.neighbour(ijk, d, s);
        if (nb < 0) continue;
        const double l = label[uz(nb)];
        if (l >= 0.0 && l < label[q]) {
          label[q] = l;
          changed = true;
        }
      }
    }
    return changed;
  };
  for (;;) {
    bool changed = false;
    for (const auto q : points) changed = relax(q) || changed;
    for (auto it = points.rbegin(); it != points.rend(); ++it) changed = relax(*it) || changed;
    lay.exchange(label);
    if (!(lay.max(changed ? 1.0 : 0.0) > 0.0)) break;
  }
  // The regions that have inner receptors (a hole region of a grid with no fringe has no
  // faces), numbered in the order of their labels on every rank.
  std::vector<double> all;
  for (std::size_t q = 0; q < n; ++q)
    if (lay.owned(q) && receptor(q)) all.push_back(label[q]);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  if (lay.ranks() > 1) {
    int mine = static_cast<int>(all.size());
    std::vector<int> counts(static_cast<std::size_t>(lay.ranks())), at(counts.size(), 0);
    MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, lay.comm());
    for (std::size_t r = 1; r < counts.size(); ++r) at[r] = at[r - 1] + counts[r - 1];
    std::vector<double> every(static_cast<std::size_t>(at.back() + counts.back()));
    MPI_Allgatherv(all.data(), mine, MPI_DOUBLE, every.data(), counts.data(), at.data(), MPI_DOUBLE,
                   lay.comm());
    std::sort(every.begin(), every.end());
    every.erase(std::unique(every.begin(), every.end()), every.end());
    all = std::move(every);
  }
  region_.assign(n, -1);
  for (std::size_t q = 0; q < n; ++q) {
    if (!receptor(q) || label[q] < 0.0) continue;
    region_[q] = static_cast<int>(std::lower_bound(all.begin(), all.end(), label[q]) - all.begin());
  }
  regions_ = static_cast<int>(all.size());
}

}  // namespace carena::flow
