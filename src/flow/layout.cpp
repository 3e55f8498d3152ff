#include "flow/layout.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "parallel/halo.hpp"

namespace carena::flow {

namespace {
bool face_is(const grid::Block& block, grid::Face face, grid::BoundaryKind kind) {
  for (const auto& p : block.patches()) {
    if (p.face == face && p.kind == kind) return true;
  }
  return false;
}
bool has_interfaces(const grid::Grid& grid) {
  for (const auto& b : grid.blocks) {
    for (const auto& p : b.patches()) {
      if (p.kind == grid::BoundaryKind::Interface) return true;
    }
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
  for (std::size_t d = 0; d < 3; ++d) total[d] = static_cast<std::size_t>(x.n[d] + lo[d] + hi[d]);
  x.stride = {1, total[0], total[0] * total[1]};
  x.size = total[0] * total[1] * total[2];
  x.offset = size_;
  size_ += x.size;
  boxes_.push_back(x);
}

Layout::Layout(const grid::Block& block) {
  add_box(block, {0, 0, 0}, {0, 0, 0});
  real_.assign(size_, 1);
  owned_.assign(size_, 1);
  unknown_.resize(size_);
  for (std::size_t q = 0; q < size_; ++q) unknown_[q] = static_cast<long>(q);
  source_.assign(size_, -1);
  unknowns_ = size_;
  finish();
}

void Layout::finish() {
  owned_points_.assign(unknowns_, 0);
  for (std::size_t q = 0; q < size_; ++q) {
    if (owned_[q]) owned_points_[static_cast<std::size_t>(unknown_[q])] = q;
  }
}

Layout::Layout(const grid::Grid& grid) {
  if (!has_interfaces(grid)) {
    for (const auto& b : grid.blocks) add_box(b, {0, 0, 0}, {0, 0, 0});
    real_.assign(size_, 1);
    owned_.assign(size_, 1);
    unknown_.resize(size_);
    for (std::size_t q = 0; q < size_; ++q) unknown_[q] = static_cast<long>(q);
    source_.assign(size_, -1);
    unknowns_ = size_;
    finish();
    return;
  }
  const parallel::BlockHalos h(grid, kHalo);
  for (int b = 0; b < h.blocks(); ++b) {
    add_box(grid.blocks[static_cast<std::size_t>(b)], h.box(b).lo, h.box(b).hi);
  }
  if (size_ != h.size()) throw Error("layout: the halo storage differs from the layout's");
  real_.assign(size_, 0);
  owned_.assign(size_, 0);
  unknown_.resize(size_);
  source_.resize(size_);
  for (std::size_t q = 0; q < size_; ++q) {
    const auto [b, p] = h.locate(q);
    real_[q] = h.box(b).is_real(p) ? 1 : 0;
    owned_[q] = h.owned(q) ? 1 : 0;
    unknown_[q] = h.unknown(q);
    source_[q] = h.source(q);
    if (source_[q] >= 0) copies_.push_back(q);
  }
  unknowns_ = h.unknowns();
  finish();
}

Ijk Layout::ijk(std::size_t index) const {
  std::size_t b = 0;
  while (b + 1 < boxes_.size() && boxes_[b + 1].offset <= index) ++b;
  const Box& x = boxes_[b];
  const std::size_t r = index - x.offset;
  Ijk p;
  p.block = static_cast<int>(b);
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
  int r = 0;
  while (r < 4 && neighbour(p, d, sign * (r + 1)) >= 0) ++r;
  return r;
}

std::size_t Layout::block_index(const grid::Block& block, std::size_t idx) const {
  const auto p = ijk(idx);
  return block.index(p[0], p[1], p[2]);
}

void Layout::exchange(std::vector<double>& field) const {
  if (field.size() != size_) {
    throw Error(fmt::format("halo exchange: a field of {} values, the layout stores {}",
                            field.size(), size_));
  }
  for (std::size_t q : copies_) field[q] = field[static_cast<std::size_t>(source_[q])];
}

}  // namespace carena::flow
