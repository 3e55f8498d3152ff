#include "flow/layout.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.hpp"
#include "flow/petsc_session.hpp"
#include "parallel/halo.hpp"

namespace carena::flow {

namespace {
bool face_is(const grid::Block& block, grid::Face face, grid::BoundaryKind kind) {
  for (const auto& p : block.patches()) {
    if (p.face == face && p.kind == kind) return true;
  }
  return false;
}
}  // namespace

void Layout::add_box(const grid::Block& block, const std::array<int, 3>& lo,
                     const std::array<int, 3>& hi) {
  Box x;
  x.name = block.name();
  x.lo = lo;
  x.hi = hi;
  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    const bool pl = face_is(block, static_cast<grid::Face>(2 * d), grid::BoundaryKind::Periodic);
    const bool ph =
        face_is(block, static_cast<grid::Face>(2 * d + 1), grid::BoundaryKind::Periodic);
    if (pl != ph) {
      throw Error("block '" + block.name() + "': periodic faces must come in pairs (direction " +
                  std::to_string(d) + ")");
    }
    x.periodic[ud] = pl && block.dim(d) >= 2;
    x.n[ud] = x.periodic[ud] ? block.dim(d) - 1 : block.dim(d);
    if (x.periodic[ud]) {
      std::array<int, 3> last{0, 0, 0};
      last[ud] = block.dim(d) - 1;
      x.period[ud] = block.point(last[0], last[1], last[2]) - block.point(0, 0, 0);
    }
  }
  std::array<std::size_t, 3> total{};
  for (std::size_t d = 0; d < 3; ++d) {
    total[d] = static_cast<std::size_t>(x.n[d]) + static_cast<std::size_t>(lo[d]) +
               static_cast<std::size_t>(hi[d]);
  }
  x.stride = {1, total[0], total[0] * total[1]};
  x.size = total[0] * total[1] * total[2];
  x.offset = size_;
  for (std::size_t d = 0; d < 3; ++d) x.halo = x.halo || lo[d] > 0 || hi[d] > 0;
  size_ += x.size;
  boxes_.push_back(x);
}

Layout::Layout(const grid::Block& block) : Layout(grid::single_block_grid(block)) {}

Layout::Layout(const grid::Grid& grid, const Distribution& dist) : comm_(dist.comm) {
  if (comm_ != MPI_COMM_SELF) {  // one process needs no MPI (nor MPI_Init)
    PetscSession::ensure();
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &ranks_);
  }
  const auto nblocks = grid.blocks.size();
  std::vector<int> rank_of(nblocks, rank_);
  if (!dist.rank_of_block.empty()) {
    if (dist.rank_of_block.size() != nblocks) {
      throw Error(fmt::format("layout: a distribution of {} blocks for a grid of {}",
                              dist.rank_of_block.size(), nblocks));
    }
    rank_of = dist.rank_of_block;
    for (int r : rank_of) {
      if (r < 0 || r >= ranks_)
        throw Error(fmt::format("layout: block on rank {} of {}", r, ranks_));
    }
  } else if (ranks_ > 1) {
    throw Error("layout: several ranks need a distribution of the blocks");
  }
  rank_of_block_ = rank_of;
  const parallel::BlockHalos h(grid, kHalo);
  // This rank's boxes, in grid order; where each global storage point lives here (or -1).
  std::vector<long> local(h.size(), -1);
  for (int b = 0; b < h.blocks(); ++b) {
    if (rank_of[static_cast<std::size_t>(b)] != rank_) continue;
    const auto& hb = h.box(b);
    add_box(grid.blocks[static_cast<std::size_t>(b)], hb.lo, hb.hi);
    boxes_.back().grid_block = b;
    for (std::size_t i = 0; i < hb.size(); ++i)
      local[hb.offset + i] = static_cast<long>(boxes_.back().offset + i);
  }
  // The block of every global storage point, and its rank.
  std::vector<int> block_of(h.size(), 0);
  for (int b = 0; b < h.blocks(); ++b) {
    const auto& hb = h.box(b);
    std::fill(block_of.begin() + static_cast<long>(hb.offset),
              block_of.begin() + static_cast<long>(hb.offset + hb.size()), b);
  }
  const auto rank_at = [&](std::size_t g) {
    return rank_of[static_cast<std::size_t>(block_of[g])];
  };
  // Unknowns numbered rank after rank, each rank's in storage order.
  std::vector<long> count(static_cast<std::size_t>(ranks_), 0);
  std::vector<long> global(h.size(), -1);
  for (std::size_t g = 0; g < h.size(); ++g) {
    if (h.owned(g)) global[g] = count[static_cast<std::size_t>(rank_at(g))]++;
  }
  std::vector<long> first(static_cast<std::size_t>(ranks_) + 1, 0);
  for (std::size_t r = 0; r < count.size(); ++r) first[r + 1] = first[r] + count[r];
  for (std::size_t g = 0; g < h.size(); ++g) {
    if (h.owned(g)) global[g] += first[static_cast<std::size_t>(rank_at(g))];
  }
  for (std::size_t g = 0; g < h.size(); ++g) {
    if (h.source(g) >= 0) global[g] = global[static_cast<std::size_t>(h.source(g))];
  }
  first_unknown_ = first[static_cast<std::size_t>(rank_)];
  unknowns_ = static_cast<std::size_t>(count[static_cast<std::size_t>(rank_)]);
  global_unknowns_ = static_cast<std::size_t>(first.back());
  real_.assign(size_, 0);
  owned_.assign(size_, 0);
  pinched_.assign(size_, 0);
  unknown_.assign(size_, -1);
  source_.assign(size_, -1);
  std::vector<std::vector<std::size_t>> recv(static_cast<std::size_t>(ranks_)),
      send(static_cast<std::size_t>(ranks_));
  for (std::size_t g = 0; g < h.size(); ++g) {
    const long q = local[g];
    if (q >= 0) {
      const auto uq = static_cast<std::size_t>(q);
      const auto [b, p] = h.locate(g);
      real_[uq] = h.box(b).is_real(p) ? 1 : 0;
      owned_[uq] = h.owned(g) ? 1 : 0;
      pinched_[uq] = h.pinched(g) ? 1 : 0;
      unknown_[uq] = global[g];
      const long s = h.source(g);
      if (s < 0) continue;
      const long ls = local[static_cast<std::size_t>(s)];
      if (ls >= 0) {
        source_[uq] = ls;
        copies_.push_back(uq);
      } else {
        recv[static_cast<std::size_t>(rank_at(static_cast<std::size_t>(s)))].push_back(uq);
      }
    } else if (h.source(g) >= 0) {
      // another rank's copy: this rank sends it when it owns the source
      const long ls = local[static_cast<std::size_t>(h.source(g))];
      if (ls >= 0)
        send[static_cast<std::size_t>(rank_at(g))].push_back(static_cast<std::size_t>(ls));
    }
  }
  for (int r = 0; r < ranks_; ++r) {
    const auto ur = static_cast<std::size_t>(r);
    if (recv[ur].empty() && send[ur].empty()) continue;
    peers_.push_back({r, std::move(send[ur]), std::move(recv[ur])});
  }
  finish();
}

void Layout::finish() {
  block_of_.resize(size_);
  for (std::size_t b = 0; b < boxes_.size(); ++b) {
    std::fill(block_of_.begin() + static_cast<long>(boxes_[b].offset),
              block_of_.begin() + static_cast<long>(boxes_[b].offset + boxes_[b].size),
              static_cast<int>(b));
  }
  if (pinched_.size() != size_) pinched_.assign(size_, 0);
  for (std::size_t q = 0; q < size_; ++q) {
    if (pinched_[q]) boxes_[static_cast<std::size_t>(block_of_[q])].pinched = true;
  }
  owned_points_.assign(unknowns_, 0);
  for (std::size_t q = 0; q < size_; ++q) {
    if (owned_[q]) owned_points_[static_cast<std::size_t>(unknown_[q] - first_unknown_)] = q;
  }
}

double Layout::sum(double v) const {
  if (ranks_ == 1) return v;
  double out = 0.0;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_SUM, comm_);
  return out;
}

double Layout::max(double v) const {
  if (ranks_ == 1) return v;
  double out = 0.0;
  MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return out;
}

void Layout::broadcast(std::string& text, int root) const {
  if (ranks_ == 1) return;
  long n = static_cast<long>(text.size());
  MPI_Bcast(&n, 1, MPI_LONG, root, comm_);
  text.resize(static_cast<std::size_t>(n));
  MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, root, comm_);
}

long Layout::min(long v) const {
  if (ranks_ == 1) return v;
  long out = 0;
  MPI_Allreduce(&v, &out, 1, MPI_LONG, MPI_MIN, comm_);
  return out;
}

Ijk Layout::ijk(std::size_t index) const {
  const auto b = static_cast<std::size_t>(block_of_[index]);
  const Box& x = boxes_[b];
  const std::size_t r = index - x.offset;
  Ijk p;
  p.block = static_cast<int>(b);
  p.index = index;
  p.v = {static_cast<int>(r % x.stride[1]) - x.lo[0],
         static_cast<int>((r % x.stride[2]) / x.stride[1]) - x.lo[1],
         static_cast<int>(r / x.stride[2]) - x.lo[2]};
  return p;
}

bool Layout::on_boundary(const Ijk& p) const {
  const Box& x = box(p.block);
  for (std::size_t d = 0; d < 3; ++d) {
    if (x.periodic[d]) continue;
    const int dd = static_cast<int>(d);
    if (p.v[d] == 0 && neighbour(p, dd, -1) < 0) return true;
    if (p.v[d] == x.n[d] - 1 && neighbour(p, dd, 1) < 0) return true;
  }
  return false;
}

int Layout::room(const Ijk& p, int d, int sign) const {
  if (periodic(p.block, d)) return 1 << 20;
  // Within the block's own points nothing is empty; beyond them, count the stored halo points.
  const int nd = n(p.block, d);
  const int own =
      sign > 0 ? nd - 1 - p[static_cast<std::size_t>(d)] : p[static_cast<std::size_t>(d)];
  if (own >= 4) return 4;
  int r = std::max(own, 0);
  while (r < 4 && neighbour(p, d, sign * (r + 1)) >= 0) ++r;
  return r;
}

std::size_t Layout::block_index(const grid::Block& block, std::size_t idx) const {
  const auto p = ijk(idx);
  return block.index(p[0], p[1], p[2]);
}

std::vector<char> Layout::sent_to_other_ranks() const {
  std::vector<char> sent(size_, 0);
  for (const Peer& peer : peers_)
    for (std::size_t q : peer.send) sent[q] = 1;
  return sent;
}

template <class Send, class Receive>
void Layout::exchange_with_peers(std::size_t lanes, int tag, const Send& send,
                                 const Receive& receive) const {
  std::vector<std::vector<double>> out(peers_.size()), in(peers_.size());
  std::vector<MPI_Request> requests;
  requests.reserve(2 * peers_.size());
  for (std::size_t i = 0; i < peers_.size(); ++i) {
    in[i].resize(lanes * peers_[i].recv.size());
    if (!in[i].empty()) {
      requests.emplace_back();
      MPI_Irecv(in[i].data(), static_cast<int>(in[i].size()), MPI_DOUBLE, peers_[i].rank, tag,
                comm_, &requests.back());
    }
  }
  for (std::size_t i = 0; i < peers_.size(); ++i) {
    const Peer& peer = peers_[i];
    out[i].resize(lanes * peer.send.size());
    for (std::size_t k = 0; k < peer.send.size(); ++k) send(peer.send[k], &out[i][lanes * k]);
    if (!out[i].empty()) {
      requests.emplace_back();
      MPI_Isend(out[i].data(), static_cast<int>(out[i].size()), MPI_DOUBLE, peer.rank, tag, comm_,
                &requests.back());
    }
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  for (std::size_t i = 0; i < peers_.size(); ++i) {
    for (std::size_t k = 0; k < peers_[i].recv.size(); ++k)
      receive(peers_[i].recv[k], &in[i][lanes * k]);
  }
}

void Layout::exchange(std::vector<double>& field) const {
  if (field.size() != size_) {
    throw Error(fmt::format("halo exchange: a field of {} values, the layout stores {}",
                            field.size(), size_));
  }
  for (std::size_t q : copies_) field[q] = field[static_cast<std::size_t>(source_[q])];
  if (peers_.empty()) return;
  exchange_with_peers(
      1, 4711, [&](std::size_t q, double* out) { *out = field[q]; },
      [&](std::size_t q, const double* in) { field[q] = *in; });
}

void Layout::exchange_unknowns(const double* values, std::size_t lanes,
                               std::vector<double>& halo) const {
  if (halo.size() < lanes * size_) {
    throw Error(fmt::format("halo exchange: {} values for {} lanes of {} stored points",
                            halo.size(), lanes, size_));
  }
  if (peers_.empty()) return;
  exchange_with_peers(
      lanes, 4712,
      [&](std::size_t q, double* out) {
        const long local = unknown_[q] - first_unknown_;
        if (local < 0 || static_cast<std::size_t>(local) >= unknowns_) {
          throw Error(
              "halo exchange: a point sent to another rank is not one of this rank's unknowns");
        }
        std::copy_n(values + lanes * static_cast<std::size_t>(local), lanes, out);
      },
      [&](std::size_t q, const double* in) { std::copy_n(in, lanes, halo.data() + lanes * q); });
}

}  // namespace carena::flow
