#include "overset/block_view.hpp"

#include "core/error.hpp"

namespace carena::overset {

std::array<std::size_t, 8> BlockView::cell_nodes(std::size_t c) const {
  const auto [i, j, k] = cell_ijk(c);
  std::array<std::size_t, 8> n{};
  for (int m = 0; m < 8; ++m)
    n[static_cast<std::size_t>(m)] = index(i + (m & 1), j + ((m >> 1) & 1), k + ((m >> 2) & 1));
  return n;
}

std::array<Eigen::Vector3d, 8> BlockView::cell_points(std::size_t c) const {
  const auto n = cell_nodes(c);
  std::array<Eigen::Vector3d, 8> p;
  for (std::size_t m = 0; m < 8; ++m) p[m] = point(n[m]);
  return p;
}

IndexBox BlockView::box(const FaceRange& range) const {
  const int dir = grid::face_direction(range.face);
  IndexBox b;
  b.lo[static_cast<std::size_t>(dir)] = b.hi[static_cast<std::size_t>(dir)] =
      grid::face_is_max(range.face) ? dims[static_cast<std::size_t>(dir)] - 1 : 0;
  int t = 0;
  for (int d = 0; d < 3; ++d) {
    if (d == dir) continue;
    const auto ud = static_cast<std::size_t>(d);
    const auto ut = static_cast<std::size_t>(t);
    const int end = range.end[ut] < 0 ? dims[ud] : range.end[ut];
    if (range.begin[ut] < 0 || range.begin[ut] >= end || end > dims[ud]) {
      throw Error("overset: block '" + name + "': face range on " + grid::to_string(range.face) +
                  " lies outside the block");
    }
    b.lo[ud] = range.begin[ut];
    b.hi[ud] = end - 1;
    ++t;
  }
  return b;
}

BlockView view_of(const grid::Block& block, int group, int priority) {
  BlockView v;
  v.name = block.name();
  v.dims = block.dims();
  v.x = block.x().data();
  v.y = block.y().data();
  v.z = block.z().data();
  // The block's iblank is the engine's output, not a pre-blanking: it is not fed back.
  v.group = group;
  v.priority = priority;
  for (const auto& p : block.patches()) {
    const FaceRange r{p.face, p.begin, p.end};
    if (p.kind == grid::BoundaryKind::Wall) v.walls.push_back(r);
    if (p.kind == grid::BoundaryKind::Overset) v.outer.push_back(r);
    if (p.kind == grid::BoundaryKind::Interface && p.neighbour_block >= 0)
      v.joined.push_back(p.neighbour_block);
  }
  return v;
}

}  // namespace carena::overset
