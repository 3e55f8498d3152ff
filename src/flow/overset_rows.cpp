#include "flow/overset_rows.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace carena::flow {

namespace {

/// The layout block of each grid block (-1: not stored on this rank).
std::vector<int> layout_blocks(const grid::Grid& grid, const Layout& layout) {
  std::vector<int> out(grid.blocks.size(), -1);
  for (int b = 0; b < layout.blocks(); ++b) out[static_cast<std::size_t>(layout.grid_block(b))] = b;
  return out;
}

}  // namespace

bool has_overset_patches(const grid::Grid& grid) {
  for (const auto& b : grid.blocks) {
    for (const auto& p : b.patches()) {
      if (p.kind == grid::BoundaryKind::Overset) return true;
    }
  }
  return false;
}

std::vector<overset::BlockView> overset_views(const grid::Grid& grid,
                                              const OversetSettings& settings) {
  const std::size_t n = grid.blocks.size();
  if (!settings.priority.empty() && settings.priority.size() != n)
    throw Error(fmt::format("overset: {} priorities for {} blocks", settings.priority.size(), n));
  if (!settings.group.empty() && settings.group.size() != n)
    throw Error(fmt::format("overset: {} groups for {} blocks", settings.group.size(), n));
  std::vector<overset::BlockView> views;
  for (std::size_t b = 0; b < n; ++b) {
    const grid::Block& block = grid.blocks[b];
    overset::BlockView v =
        overset::view_of(block, settings.group.empty() ? static_cast<int>(b) : settings.group[b],
                         settings.priority.empty() ? 0 : settings.priority[b]);
    views.push_back(std::move(v));
  }
  // A group without an overset outer boundary is a background: its walls bound the domain (a
  // channel's, a tank's) and cut no holes. A body's grids always end in an overset boundary,
  // though not each of them (a body of several blocks: the wall block inside, joined by an
  // interface to the block that ends in the overset boundary).
  for (auto& v : views) {
    v.cuts_holes = std::any_of(views.begin(), views.end(), [&](const overset::BlockView& o) {
      return o.group == v.group && !o.outer.empty();
    });
  }
  return views;
}

OversetRows::OversetRows(const grid::Grid& grid, const Layout& layout,
                         const overset::Connectivity& con) {
  const std::size_t n = layout.size();
  role_.assign(n, 0);
  inner_.assign(n, 0);
  row_of_.assign(n, -1);
  const std::vector<int> blocks = layout_blocks(grid, layout);
  // The stored point of a grid block's point (periodic planes wrap onto their twin), and whether
  // the grid point is that stored point itself (not its periodic repeat).
  const auto stored = [&](int gb, std::size_t point, bool* own) -> long {
    const int b = blocks[static_cast<std::size_t>(gb)];
    if (b < 0) return -1;
    const grid::Block& block = grid.blocks[static_cast<std::size_t>(gb)];
    const auto ni = static_cast<std::size_t>(block.ni());
    const auto nj = static_cast<std::size_t>(block.nj());
    const std::array<int, 3> p{static_cast<int>(point % ni), static_cast<int>((point / ni) % nj),
                               static_cast<int>(point / (ni * nj))};
    if (own != nullptr) {
      *own = true;
      for (int d = 0; d < 3; ++d) *own = *own && p[static_cast<std::size_t>(d)] < layout.n(b, d);
    }
    return static_cast<long>(layout.stored(b, p));
  };
  // holes first, then rows (a point both a hole and a receptor cannot occur)
  for (std::size_t gb = 0; gb < con.iblank.size() && gb < grid.blocks.size(); ++gb) {
    if (blocks[gb] < 0) continue;
    const auto& ib = con.iblank[gb];
    for (std::size_t p = 0; p < ib.size(); ++p) {
      if (ib[p] != 0) continue;
      bool own = false;
      const long q = stored(static_cast<int>(gb), p, &own);
      if (!own || !layout.owned(static_cast<std::size_t>(q))) continue;
      role_[static_cast<std::size_t>(q)] = 2;
      ++holes_;
    }
  }
  const auto add = [&](int gb, std::size_t point, std::vector<std::size_t> donors,
                       std::vector<double> weights, bool inner) {
    bool own = false;
    const long q = stored(gb, point, &own);
    if (q < 0 || !own || !layout.owned(static_cast<std::size_t>(q))) return false;
    const auto uq = static_cast<std::size_t>(q);
    role_[uq] = 1;
    inner_[uq] = inner ? 1 : 0;
    row_of_[uq] = static_cast<long>(rows_.size());
    rows_.push_back(Row{uq, std::move(donors), std::move(weights)});
    return true;
  };
  for (const auto& r : con.receptors) {
    std::vector<std::size_t> donors;
    std::vector<double> weights;
    for (std::size_t k = 0; k < 8; ++k) {
      const long d = stored(r.donor_block, r.donor_points[k], nullptr);
      if (d < 0) {
        throw Error(fmt::format(
            "overset: receptor ({}, {}, {}) of block '{}' has its donor in block '{}', which "
            "another process holds (overset grids run on one process)",
            r.ijk[0], r.ijk[1], r.ijk[2], grid.blocks[static_cast<std::size_t>(r.block)].name(),
            grid.blocks[static_cast<std::size_t>(r.donor_block)].name()));
      }
      if (r.weights[k] == 0.0) continue;
      const auto ud = static_cast<std::size_t>(d);
      const auto at = std::find(donors.begin(), donors.end(), ud);
      if (at != donors.end()) {  // a periodic repeat of another node (a one-cell-thick grid)
        weights[static_cast<std::size_t>(at - donors.begin())] += r.weights[k];
      } else {
        donors.push_back(ud);
        weights.push_back(r.weights[k]);
      }
    }
    if (add(r.block, r.point, std::move(donors), std::move(weights),
            r.kind != overset::FringeKind::Outer))
      ++receptors_;
  }
  for (const auto& o : con.orphans) {
    std::vector<std::size_t> donors;
    std::vector<double> weights;
    for (const auto p : o.neighbours) {
      donors.push_back(static_cast<std::size_t>(stored(o.block, p, nullptr)));
      weights.push_back(1.0 / static_cast<double>(o.neighbours.size()));
    }
    if (add(o.block, o.point, std::move(donors), std::move(weights),
            o.kind != overset::FringeKind::Outer))
      ++orphans_;
  }
  // Copies (halo and shared interface points: a C-grid's wake cut) take their owner's role,
  // so that faces across an interface see the receptor or hole the owner is.
  if (layout.has_copies()) {
    std::vector<double> role(n), in(n);
    for (std::size_t q = 0; q < n; ++q) {
      role[q] = role_[q];
      in[q] = inner_[q];
    }
    layout.exchange(role);
    layout.exchange(in);
    for (std::size_t q = 0; q < n; ++q) {
      if (layout.owned(q)) continue;
      role_[q] = static_cast<char>(role[q]);
      inner_[q] = static_cast<char>(in[q]);
    }
  }
  for (const Row& r : rows_) {
    for (const auto d : r.donors) chained_ = chained_ || role_[d] == 1;
  }
}

void OversetRows::add_row(std::size_t q, RowSink& a) const {
  a.add(static_cast<long>(q), 1.0);
  const long r = row_of_[q];
  if (r < 0) return;  // a hole
  const Row& row = rows_[static_cast<std::size_t>(r)];
  for (std::size_t k = 0; k < row.donors.size(); ++k)
    a.add(static_cast<long>(row.donors[k]), -row.weights[k]);
}

void OversetRows::interpolate(std::vector<double>& phi, double hole_value) const {
  if (role_.empty()) return;
  if (!std::isnan(hole_value)) {
    for (std::size_t q = 0; q < phi.size(); ++q)
      if (role_[q] == 2) phi[q] = hole_value;
  }
  // Donors that are themselves receptors (a forced receptor's best cell may hold fringe
  // points): Gauss-Seidel sweeps until nothing changes beyond round-off.
  double scale = 0.0;
  for (double v : phi) scale = std::max(scale, std::abs(v));
  for (int sweep = 0; sweep < (chained_ ? 50 : 1); ++sweep) {
    double change = 0.0;
    for (const Row& r : rows_) {
      double v = 0.0;
      for (std::size_t k = 0; k < r.donors.size(); ++k) v += r.weights[k] * phi[r.donors[k]];
      if (r.donors.empty()) {  // an orphan without active neighbours: 0, as its matrix row
        phi[r.point] = 0.0;
        continue;
      }
      change = std::max(change, std::abs(v - phi[r.point]));
      phi[r.point] = v;
    }
    if (!(change > 1e-14 * scale)) break;
  }
}

}  // namespace carena::flow
