#include "flow/layout.hpp"

#include "core/error.hpp"

namespace carena::flow {

namespace {
bool face_periodic(const grid::Block& block, grid::Face face) {
  for (const auto& p : block.patches()) {
    if (p.face == face && p.kind == grid::BoundaryKind::Periodic) return true;
  }
  return false;
}
}  // namespace

Layout::Layout(const grid::Block& block) {
  size_ = 1;
  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    const bool lo = face_periodic(block, static_cast<grid::Face>(2 * d));
    const bool hi = face_periodic(block, static_cast<grid::Face>(2 * d + 1));
    if (lo != hi) {
      throw Error("block '" + block.name() + "': periodic faces must come in pairs (direction " +
                  std::to_string(d) + ")");
    }
    periodic_[ud] = lo && block.dim(d) >= 2;
    n_[ud] = periodic_[ud] ? block.dim(d) - 1 : block.dim(d);
    if (periodic_[ud]) {
      std::array<int, 3> last{0, 0, 0};
      last[ud] = block.dim(d) - 1;
      period_[ud] = block.point(last[0], last[1], last[2]) - block.point(0, 0, 0);
    }
    size_ *= static_cast<std::size_t>(n_[ud]);
  }
}

std::array<int, 3> Layout::ijk(std::size_t index) const {
  const auto ni = static_cast<std::size_t>(n_[0]);
  const auto nj = static_cast<std::size_t>(n_[1]);
  return {static_cast<int>(index % ni), static_cast<int>((index / ni) % nj),
          static_cast<int>(index / (ni * nj))};
}

bool Layout::on_boundary(const std::array<int, 3>& p) const {
  for (std::size_t d = 0; d < 3; ++d) {
    if (!periodic_[d] && (p[d] == 0 || p[d] == n_[d] - 1)) return true;
  }
  return false;
}

int Layout::room(const std::array<int, 3>& p, int d, int sign) const {
  const auto ud = static_cast<std::size_t>(d);
  if (periodic_[ud]) return 1 << 20;
  return sign > 0 ? n_[ud] - 1 - p[ud] : p[ud];
}

std::size_t Layout::block_index(const grid::Block& block, std::size_t idx) const {
  const auto p = ijk(idx);
  return block.index(p[0], p[1], p[2]);
}

}  // namespace carena::flow
