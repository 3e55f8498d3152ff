#include "flow/overset_rows.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "core/error.hpp"

namespace carena::flow {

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
                         const overset::Connectivity& con,
                         const std::vector<grid::BlockOrigin>& origin)
    : stored_(layout.size()), comm_(layout.comm()), ranks_(layout.ranks()), layout_(&layout) {
  const std::size_t n = layout.size();
  role_.assign(n, 0);
  inner_.assign(n, 0);
  row_of_.assign(n, -1);
  // The solver's blocks cut from each assembled block (without origins: the same blocks).
  std::vector<grid::BlockOrigin> from = origin;
  if (from.empty()) {
    for (std::size_t gb = 0; gb < grid.blocks.size(); ++gb)
      from.push_back({static_cast<int>(gb), {0, 0, 0}, grid.blocks[gb].dims()});
  }
  std::vector<std::vector<int>> pieces(grid.blocks.size());
  for (std::size_t gb = 0; gb < from.size(); ++gb)
    pieces[static_cast<std::size_t>(from[gb].block)].push_back(static_cast<int>(gb));
  std::vector<int> blocks(from.size(), -1);  // the layout block of each solver block
  for (int b = 0; b < layout.blocks(); ++b)
    blocks[static_cast<std::size_t>(layout.grid_block(b))] = b;
  // The solver blocks holding an assembled block's point, with the point's index there.
  const auto places = [&](int ab, std::size_t point) {
    const grid::Block& block = grid.blocks[static_cast<std::size_t>(ab)];
    const auto ni = static_cast<std::size_t>(block.ni());
    const auto nj = static_cast<std::size_t>(block.nj());
    const std::array<int, 3> p{static_cast<int>(point % ni), static_cast<int>((point / ni) % nj),
                               static_cast<int>(point / (ni * nj))};
    std::vector<std::pair<int, std::array<int, 3>>> out;
    for (const int gb : pieces[static_cast<std::size_t>(ab)]) {
      const grid::BlockOrigin& o = from[static_cast<std::size_t>(gb)];
      std::array<int, 3> l{};
      bool inside = true;
      for (std::size_t d = 0; d < 3; ++d) {
        l[d] = p[d] - o.offset[d];
        inside = inside && l[d] >= 0 && l[d] < o.dims[d];
      }
      if (inside) out.emplace_back(gb, l);
    }
    return out;
  };
  // The stored point of a solver block's point (periodic planes wrap onto their twin; -1: not
  // held here), and whether the point is that stored point itself (not its periodic repeat).
  const auto stored = [&](int gb, const std::array<int, 3>& l, bool* own) -> long {
    const int b = blocks[static_cast<std::size_t>(gb)];
    if (b < 0) return -1;
    if (own != nullptr) {
      *own = true;
      for (int d = 0; d < 3; ++d) *own = *own && l[static_cast<std::size_t>(d)] < layout.n(b, d);
    }
    return static_cast<long>(layout.stored(b, l));
  };
  // The stored point whose row an assembled point's role is here (-1: another rank's, or a
  // periodic repeat).
  const auto target = [&](int ab, std::size_t point) -> long {
    for (const auto& [gb, l] : places(ab, point)) {
      bool own = false;
      const long q = stored(gb, l, &own);
      if (q >= 0 && own && layout.owned(static_cast<std::size_t>(q))) return q;
    }
    return -1;
  };
  // Donor nodes another rank stores: requested from their rank by (solver block, i, j, k); a
  // row holds n + request id until the slots are known.
  const auto ranks = static_cast<std::size_t>(ranks_);
  std::vector<std::vector<long>> asked(ranks);  // per rank: (block, i, j, k)
  std::vector<int> request_rank;
  std::vector<std::size_t> request_pos;
  std::map<std::pair<int, std::array<int, 3>>, std::size_t> request_of;
  constexpr std::size_t kAsk = 4;
  // The column of an assembled point: a stored point here, else a request.
  const auto column = [&](int ab, std::size_t point) -> std::size_t {
    const auto at = places(ab, point);
    for (const auto& [gb, l] : at) {
      const long q = stored(gb, l, nullptr);
      if (q >= 0) return static_cast<std::size_t>(q);
    }
    if (at.empty()) throw Error("overset: a donor point lies in no block of the solver's grid");
    const auto& [gb, l] = at.front();
    const auto [it, fresh] = request_of.try_emplace({gb, l}, request_rank.size());
    if (fresh) {
      const int r = layout.rank_of_block(gb);
      auto& list = asked[static_cast<std::size_t>(r)];
      request_rank.push_back(r);
      request_pos.push_back(list.size() / kAsk);
      list.insert(list.end(), {gb, l[0], l[1], l[2]});
    }
    return n + it->second;
  };
  // holes first, then rows (a point both a hole and a receptor cannot occur)
  for (std::size_t gb = 0; gb < con.iblank.size() && gb < grid.blocks.size(); ++gb) {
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
  for (const auto& r : con.receptors) {
    const long q = target(r.block, r.point);
    if (q < 0) continue;
    std::vector<std::size_t> donors;
    std::vector<double> weights;
    for (std::size_t k = 0; k < 8; ++k) {
      if (r.weights[k] == 0.0) continue;
      const std::size_t ud = column(r.donor_block, r.donor_points[k]);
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
    for (const auto p : o.neighbours) {
      donors.push_back(column(o.block, p));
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
      m.recv_counts[r] = static_cast<int>(asked[r].size() / kAsk);
    m.send_counts.assign(ranks, 0);
    MPI_Alltoall(m.recv_counts.data(), 1, MPI_INT, m.send_counts.data(), 1, MPI_INT, comm_);
    const auto displs = [&](const std::vector<int>& counts, std::vector<int>& out, int per) {
      out.assign(ranks, 0);
      for (std::size_t r = 1; r < ranks; ++r) out[r] = out[r - 1] + per * counts[r - 1];
      return out.back() + per * counts.back();
    };
    constexpr int kAskInt = static_cast<int>(kAsk);
    std::vector<int> c2(ranks), r2(ranks), cd, rd, ca(ranks), ra(ranks), cad, rad;
    for (std::size_t r = 0; r < ranks; ++r) {
      c2[r] = kAskInt * m.recv_counts[r];
      r2[r] = kAskInt * m.send_counts[r];
      ca[r] = 2 * m.recv_counts[r];  // the answers: (unknown, role)
      ra[r] = 2 * m.send_counts[r];
    }
    const int asked_total = displs(m.recv_counts, cd, kAskInt);
    const int served_total = displs(m.send_counts, rd, kAskInt);
    (void)displs(m.recv_counts, cad, 2);
    (void)displs(m.send_counts, rad, 2);
    std::vector<long> out(static_cast<std::size_t>(asked_total)),
        in(static_cast<std::size_t>(served_total));
    for (std::size_t r = 0; r < ranks; ++r)
      std::copy(asked[r].begin(), asked[r].end(), out.begin() + cd[r]);
    MPI_Alltoallv(out.data(), c2.data(), cd.data(), MPI_LONG, in.data(), r2.data(), rd.data(),
                  MPI_LONG, comm_);
    std::vector<long> answer(in.size() / kAsk * 2);
    for (std::size_t k = 0; k < in.size(); k += kAsk) {
      const std::array<int, 3> l{static_cast<int>(in[k + 1]), static_cast<int>(in[k + 2]),
                                 static_cast<int>(in[k + 3])};
      const long q = stored(static_cast<int>(in[k]), l, nullptr);
      if (q < 0) {
        throw Error(
            fmt::format("overset: rank {} was asked for a donor in block {}, which it "
                        "does not hold",
                        layout.rank(), in[k]));
      }
      m.send.push_back(static_cast<std::size_t>(q));
      answer[k / kAsk * 2] = layout.unknown(static_cast<std::size_t>(q));
      answer[k / kAsk * 2 + 1] = static_cast<unsigned char>(role_[static_cast<std::size_t>(q)]);
    }
    std::vector<long> back(out.size() / kAsk * 2);
    MPI_Alltoallv(answer.data(), ra.data(), rad.data(), MPI_LONG, back.data(), ca.data(),
                  cad.data(), MPI_LONG, comm_);
    (void)displs(m.recv_counts, m.recv_displs, 1);
    (void)displs(m.send_counts, m.send_displs, 1);
    m.unknown.assign(request_rank.size(), -1);
    std::vector<std::size_t> slot(request_rank.size());
    for (std::size_t id = 0; id < request_rank.size(); ++id) {
      const auto r = static_cast<std::size_t>(request_rank[id]);
      slot[id] = static_cast<std::size_t>(m.recv_displs[r]) + request_pos[id];
      const std::size_t at = static_cast<std::size_t>(cad[r]) + 2 * request_pos[id];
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

void OversetRows::interpolate(std::vector<double>& phi, double hole_value,
                              const std::vector<char>* only) const {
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
  if (ranks_ > 1) MPI_Allreduce(MPI_IN_PLACE, &scale, 1, MPI_DOUBLE, MPI_MAX, comm_);
  std::vector<double> far;
  for (int sweep = 0; sweep < (chained_ ? 50 : 1); ++sweep) {
    // a donor may be a copy (a shared plane of a cut block) of a receptor updated last sweep
    if (sweep > 0 && layout_ != nullptr) layout_->exchange(phi);
    fetch(phi, far);
    double change = 0.0;
    for (const Row& r : rows_) {
      if (only != nullptr && (*only)[r.point] == 0) continue;
      double v = 0.0;
      for (std::size_t k = 0; k < r.donors.size(); ++k)
        v += r.weights[k] * value(phi, far, r.donors[k]);
      if (r.donors.empty()) {  // an orphan without active neighbours: as a hole
        if (!std::isnan(hole_value)) phi[r.point] = hole_value;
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
