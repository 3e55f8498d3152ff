#include "flow/overset_rows.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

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
                         const overset::Connectivity& con)
    : stored_(layout.size()), comm_(layout.comm()), ranks_(layout.ranks()) {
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
  // The stored point whose row a fringe point of the connectivity is here (-1: another rank's,
  // or a periodic repeat).
  const auto target = [&](int gb, std::size_t point) -> long {
    bool own = false;
    const long q = stored(gb, point, &own);
    return q < 0 || !own || !layout.owned(static_cast<std::size_t>(q)) ? -1 : q;
  };
  // holes first, then rows (a point both a hole and a receptor cannot occur)
  for (std::size_t gb = 0; gb < con.iblank.size() && gb < grid.blocks.size(); ++gb) {
    if (blocks[gb] < 0) continue;
    const auto& ib = con.iblank[gb];
    for (std::size_t p = 0; p < ib.size(); ++p) {
      if (ib[p] != 0) continue;
      const long q = target(static_cast<int>(gb), p);
      if (q < 0) continue;
      role_[static_cast<std::size_t>(q)] = 2;
      ++holes_;
    }
  }
  const auto add = [&](long q, std::vector<std::size_t> donors, std::vector<double> weights,
                       bool inner) {
    const auto uq = static_cast<std::size_t>(q);
    role_[uq] = 1;
    inner_[uq] = inner ? 1 : 0;
    row_of_[uq] = static_cast<long>(rows_.size());
    rows_.push_back(Row{uq, std::move(donors), std::move(weights)});
  };
  // Donor nodes another rank stores: requested from their rank by (grid block, point); a row
  // holds n + request id until the slots are known.
  const auto ranks = static_cast<std::size_t>(ranks_);
  std::vector<std::vector<long>> asked(ranks);  // per rank: (grid block, point) pairs
  std::vector<int> request_rank;
  std::vector<std::size_t> request_pos;
  std::map<std::pair<int, std::size_t>, std::size_t> request_of;
  const auto remote = [&](int gb, std::size_t point) -> std::size_t {
    const auto [it, fresh] = request_of.try_emplace({gb, point}, request_rank.size());
    if (fresh) {
      const int r = layout.rank_of_block(gb);
      request_rank.push_back(r);
      request_pos.push_back(asked[static_cast<std::size_t>(r)].size() / 2);
      asked[static_cast<std::size_t>(r)].insert(asked[static_cast<std::size_t>(r)].end(),
                                                {gb, static_cast<long>(point)});
    }
    return n + it->second;
  };
  for (const auto& r : con.receptors) {
    const long q = target(r.block, r.point);
    if (q < 0) continue;
    std::vector<std::size_t> donors;
    std::vector<double> weights;
    for (std::size_t k = 0; k < 8; ++k) {
      if (r.weights[k] == 0.0) continue;
      const long d = stored(r.donor_block, r.donor_points[k], nullptr);
      const std::size_t ud =
          d >= 0 ? static_cast<std::size_t>(d) : remote(r.donor_block, r.donor_points[k]);
      const auto at = std::find(donors.begin(), donors.end(), ud);
      if (at != donors.end()) {  // a periodic repeat of another node (a one-cell-thick grid)
        weights[static_cast<std::size_t>(at - donors.begin())] += r.weights[k];
      } else {
        donors.push_back(ud);
        weights.push_back(r.weights[k]);
      }
    }
    add(q, std::move(donors), std::move(weights), r.kind != overset::FringeKind::Outer);
    ++receptors_;
  }
  for (const auto& o : con.orphans) {
    const long q = target(o.block, o.point);
    if (q < 0) continue;
    std::vector<std::size_t> donors;
    std::vector<double> weights;
    for (const auto p : o.neighbours) {  // the orphan's own block: stored here
      donors.push_back(static_cast<std::size_t>(stored(o.block, p, nullptr)));
      weights.push_back(1.0 / static_cast<double>(o.neighbours.size()));
    }
    add(q, std::move(donors), std::move(weights), o.kind != overset::FringeKind::Outer);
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
    for (const auto d : r.donors) chained_ = chained_ || (d < n && role_[d] == 1);
  }
  if (ranks_ > 1) {
    // The requests to their ranks; each answers with the point's global unknown and role.
    auto& m = remote_;
    m.recv_counts.assign(ranks, 0);
    for (std::size_t r = 0; r < ranks; ++r)
      m.recv_counts[r] = static_cast<int>(asked[r].size() / 2);
    m.send_counts.assign(ranks, 0);
    MPI_Alltoall(m.recv_counts.data(), 1, MPI_INT, m.send_counts.data(), 1, MPI_INT, comm_);
    const auto displs = [&](const std::vector<int>& counts, std::vector<int>& out, int per) {
      out.assign(ranks, 0);
      for (std::size_t r = 1; r < ranks; ++r) out[r] = out[r - 1] + per * counts[r - 1];
      return out.back() + per * counts.back();
    };
    std::vector<int> c2(ranks), r2(ranks), cd, rd;
    for (std::size_t r = 0; r < ranks; ++r) {
      c2[r] = 2 * m.recv_counts[r];
      r2[r] = 2 * m.send_counts[r];
    }
    const int asked_total = displs(m.recv_counts, cd, 2);
    const int served_total = displs(m.send_counts, rd, 2);
    std::vector<long> out(static_cast<std::size_t>(asked_total)),
        in(static_cast<std::size_t>(served_total));
    for (std::size_t r = 0; r < ranks; ++r)
      std::copy(asked[r].begin(), asked[r].end(), out.begin() + cd[r]);
    MPI_Alltoallv(out.data(), c2.data(), cd.data(), MPI_LONG, in.data(), r2.data(), rd.data(),
                  MPI_LONG, comm_);
    std::vector<long> answer(in.size());
    for (std::size_t k = 0; k < in.size(); k += 2) {
      const long q = stored(static_cast<int>(in[k]), static_cast<std::size_t>(in[k + 1]), nullptr);
      if (q < 0) {
        throw Error(
            fmt::format("overset: rank {} was asked for a donor of block '{}', which it "
                        "does not hold",
                        layout.rank(), grid.blocks[static_cast<std::size_t>(in[k])].name()));
      }
      m.send.push_back(static_cast<std::size_t>(q));
      answer[k] = layout.unknown(static_cast<std::size_t>(q));
      answer[k + 1] = role_[static_cast<std::size_t>(q)];
    }
    std::vector<long> back(out.size());
    MPI_Alltoallv(answer.data(), r2.data(), rd.data(), MPI_LONG, back.data(), c2.data(), cd.data(),
                  MPI_LONG, comm_);
    (void)displs(m.recv_counts, m.recv_displs, 1);
    (void)displs(m.send_counts, m.send_displs, 1);
    m.unknown.assign(request_rank.size(), -1);
    std::vector<std::size_t> slot(request_rank.size());
    for (std::size_t id = 0; id < request_rank.size(); ++id) {
      const auto r = static_cast<std::size_t>(request_rank[id]);
      slot[id] = static_cast<std::size_t>(m.recv_displs[r]) + request_pos[id];
      const std::size_t at = static_cast<std::size_t>(cd[r]) + 2 * request_pos[id];
      m.unknown[slot[id]] = back[at];
      chained_ = chained_ || back[at + 1] == 1;
    }
    for (Row& r : rows_) {
      for (auto& d : r.donors)
        if (d >= n) d = n + slot[d - n];
    }
    // What every rank's interpolation does depends on all ranks' rows: the sweeps, the counts.
    int chained = chained_ ? 1 : 0;
    MPI_Allreduce(MPI_IN_PLACE, &chained, 1, MPI_INT, MPI_MAX, comm_);
    chained_ = chained != 0;
    std::array<unsigned long, 3> counts{receptors_, orphans_, holes_};
    MPI_Allreduce(MPI_IN_PLACE, counts.data(), 3, MPI_UNSIGNED_LONG, MPI_SUM, comm_);
    receptors_ = counts[0];
    orphans_ = counts[1];
    holes_ = counts[2];
  } else if (!request_rank.empty()) {
    throw Error("overset: a donor lies in a block that this process does not hold");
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
  // points): Gauss-Seidel sweeps until nothing changes beyond round-off (over the ranks: Jacobi
  // between them, each sweep taking the others' last values).
  double scale = 0.0;
  for (double v : phi) scale = std::max(scale, std::abs(v));
  std::vector<double> far;
  for (int sweep = 0; sweep < (chained_ ? 50 : 1); ++sweep) {
    fetch(phi, far);
    double change = 0.0;
    for (const Row& r : rows_) {
      double v = 0.0;
      for (std::size_t k = 0; k < r.donors.size(); ++k)
        v += r.weights[k] * value(phi, far, r.donors[k]);
      if (r.donors.empty()) {  // an orphan without active neighbours: 0, as its matrix row
        phi[r.point] = 0.0;
        continue;
      }
      change = std::max(change, std::abs(v - phi[r.point]));
      phi[r.point] = v;
    }
    int more = change > 1e-14 * scale ? 1 : 0;
    if (ranks_ > 1) MPI_Allreduce(MPI_IN_PLACE, &more, 1, MPI_INT, MPI_MAX, comm_);
    if (more == 0) break;
  }
}

void OversetRows::fetch(const std::vector<double>& phi, std::vector<double>& far) const {
  if (ranks_ == 1) return;
  const Remote& m = remote_;
  std::vector<double> out(m.send.size());
  for (std::size_t k = 0; k < m.send.size(); ++k) out[k] = phi[m.send[k]];
  far.assign(m.unknown.size(), 0.0);
  MPI_Alltoallv(out.data(), m.send_counts.data(), m.send_displs.data(), MPI_DOUBLE, far.data(),
                m.recv_counts.data(), m.recv_displs.data(), MPI_DOUBLE, comm_);
}

void OversetRows::extend(const std::vector<double>& phi, std::vector<double>& out) const {
  out.assign(phi.begin(), phi.end());
  if (ranks_ == 1 || role_.empty()) return;
  std::vector<double> far;
  fetch(phi, far);
  out.insert(out.end(), far.begin(), far.end());
}

}  // namespace carena::flow
