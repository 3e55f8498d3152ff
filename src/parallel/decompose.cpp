#include "parallel/decompose.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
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

namespace {

/// The busiest rank's load over the mean when pieces of the given sizes are scheduled as
/// decompose() schedules blocks (largest first, each to the least loaded rank).
double scheduled_imbalance(std::vector<double> pieces, int ranks) {
  std::sort(pieces.begin(), pieces.end(), std::greater<>());
  std::vector<double> load(static_cast<std::size_t>(ranks), 0.0);
  double total = 0.0;
  for (double p : pieces) {
    *std::min_element(load.begin(), load.end()) += p;
    total += p;
  }
  return total > 0.0 ? *std::max_element(load.begin(), load.end()) * ranks / total : 1.0;
}

}  // namespace

int cut_direction(const grid::Block& b) {
  int longest = -1;
  for (int d = 0; d < 3; ++d) {
    bool periodic = false;
    for (const auto& p : b.patches()) {
      periodic =
          periodic || (p.kind == grid::BoundaryKind::Periodic && grid::face_direction(p.face) == d);
    }
    if (!periodic && (longest < 0 || b.dim(d) > b.dim(longest))) longest = d;
  }
  return longest;
}

std::vector<std::array<int, 3>> balancing_cuts(const grid::Grid& grid, int ranks, double target,
                                               bool cut_joined) {
  const std::size_t nb = grid.blocks.size();
  std::vector<std::array<int, 3>> parts(nb, {1, 1, 1});
  std::vector<int> count(nb, 1), direction(nb, -1);
  for (std::size_t b = 0; b < nb; ++b) {
    const grid::Block& block = grid.blocks[b];
    const bool joined =
        std::any_of(block.patches().begin(), block.patches().end(),
                    [](const grid::Patch& p) { return p.kind == grid::BoundaryKind::Interface; });
    if (cut_joined || !joined) direction[b] = cut_direction(block);
  }
  const auto pieces = [&] {
    std::vector<double> out;
    for (std::size_t b = 0; b < nb; ++b) {
      for (int k = 0; k < count[b]; ++k)
        out.push_back(static_cast<double>(grid.blocks[b].size()) / count[b]);
    }
    return out;
  };
  for (int round = 0; round < 256; ++round) {
    const auto p = pieces();
    if (p.size() >= static_cast<std::size_t>(ranks) && scheduled_imbalance(p, ranks) <= target)
      break;
    // the block with the largest pieces among those that can be cut further
    const auto piece = [&](std::size_t b) {
      return static_cast<double>(grid.blocks[b].size()) / count[b];
    };
    const auto cuttable = [&](std::size_t b) {
      const int d = direction[b];
      return d >= 0 && (grid.blocks[b].dim(d) - 1) / (count[b] + 1) >= 2;
    };
    // a piece that cannot be cut and alone exceeds a rank's share sets the balance: no cut of
    // the others lowers it
    double total = 0.0, top = 0.0;
    bool top_cuttable = false;
    for (std::size_t b = 0; b < nb; ++b) {
      total += static_cast<double>(grid.blocks[b].size());
      if (piece(b) > top) {
        top = piece(b);
        top_cuttable = cuttable(b);
      }
    }
    if (!top_cuttable && top >= total / ranks) break;
    long largest = -1;
    for (std::size_t b = 0; b < nb; ++b) {
      if (cuttable(b) && (largest < 0 || piece(b) > piece(static_cast<std::size_t>(largest))))
        largest = static_cast<long>(b);
    }
    if (largest < 0) break;
    ++count[static_cast<std::size_t>(largest)];
  }
  for (std::size_t b = 0; b < nb; ++b) {
    if (direction[b] >= 0) parts[b][static_cast<std::size_t>(direction[b])] = count[b];
  }
  return parts;
}

}  // namespace carena::parallel
