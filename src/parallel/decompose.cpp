#include "parallel/decompose.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

#include "core/error.hpp"

namespace carena::parallel {

double Decomposition::imbalance() const {
  if (points.empty()) return 1.0;
  const double total = static_cast<double>(std::accumulate(points.begin(), points.end(), 0UL));
  const double top = static_cast<double>(*std::max_element(points.begin(), points.end()));
  return total > 0.0 ? top * static_cast<double>(points.size()) / total : 1.0;
}

std::string Decomposition::report(const grid::Grid& grid) const {
  std::string out;
  for (std::size_t r = 0; r < points.size(); ++r) {
    std::string names;
    for (std::size_t b = 0; b < rank_of_block.size(); ++b) {
      if (rank_of_block[b] != static_cast<int>(r)) continue;
      names += (names.empty() ? "" : ", ") + grid.blocks[b].name();
    }
    out += fmt::format("rank {}: {} points ({})\n", r, points[r], names);
  }
  out += fmt::format("load imbalance (largest over mean): {:.3f}", imbalance());
  return out;
}

Decomposition decompose(const grid::Grid& grid, int ranks) {
  if (ranks < 1) throw Error(fmt::format("decomposition over {} ranks", ranks));
  if (grid.blocks.size() < static_cast<std::size_t>(ranks)) {
    throw Error(
        fmt::format("{} ranks but {} blocks: split the grid into at least as many blocks as ranks "
                    "(flow.grid.split)",
                    ranks, grid.blocks.size()));
  }
  std::vector<std::size_t> order(grid.blocks.size());
  std::iota(order.begin(), order.end(), 0UL);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return grid.blocks[a].size() > grid.blocks[b].size();
  });
  Decomposition d;
  d.rank_of_block.assign(grid.blocks.size(), 0);
  d.points.assign(static_cast<std::size_t>(ranks), 0);
  for (std::size_t b : order) {
    const auto r = static_cast<std::size_t>(std::min_element(d.points.begin(), d.points.end()) -
                                            d.points.begin());
    d.rank_of_block[b] = static_cast<int>(r);
    d.points[r] += grid.blocks[b].size();
  }
  return d;
}

}  // namespace carena::parallel
