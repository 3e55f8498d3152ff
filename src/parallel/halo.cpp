#include "parallel/halo.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

#include "core/error.hpp"

namespace carena::parallel {

namespace {
std::size_t uz(int v) {
  return static_cast<std::size_t>(v);
}
std::size_t ul(long v) {
  return static_cast<std::size_t>(v);
}
/// Whether each line of face points just past an edge of the patch (below its first point,
/// above its last, per tangential direction) lies on its own image across the interface, to
/// round-off of the spacing between that line and the patch's edge.
std::array<std::array<bool, 2>, 3> pinched_edges(const grid::Grid& grid,
                                                 const grid::InterfaceMatch& m,
                                                 const std::array<std::array<int, 2>, 3>& range,
                                                 grid::Face face) {
  std::array<std::array<bool, 2>, 3> out{};
  const grid::Block& block = grid.blocks[uz(m.block)];
  const grid::Block& partner = grid.blocks[uz(m.partner_block)];
  const int d = grid::face_direction(face);
  for (int t = 0; t < 3; ++t) {
    if (t == d) continue;
    const int o = 3 - d - t;  // the other tangential direction
    for (int side = 0; side < 2; ++side) {
      const int edge = range[uz(t)][uz(side)];
      const int past = side == 0 ? edge - 1 : edge + 1;
      if (past < 0 || past >= block.dim(t)) continue;
      bool on_image = true;
      for (int a = range[uz(o)][0]; a <= range[uz(o)][1] && on_image; ++a) {
        std::array<int, 3> p{}, e{};
        p[uz(d)] = e[uz(d)] = range[uz(d)][0];
        p[uz(o)] = e[uz(o)] = a;
        p[uz(t)] = past;
        e[uz(t)] = edge;
        const auto img = m.to_partner.apply(p);
        for (int c = 0; c < 3; ++c) {
          if (img[uz(c)] < 0 || img[uz(c)] >= partner.dim(c)) on_image = false;
        }
        if (!on_image) break;
        const double gap =
            (block.point(p[0], p[1], p[2]) - partner.point(img[0], img[1], img[2])).norm();
        const double spacing =
            (block.point(p[0], p[1], p[2]) - block.point(e[0], e[1], e[2])).norm();
        on_image = gap <= 1e-9 * spacing;
      }
      out[uz(t)][uz(side)] = on_image;
    }
  }
  return out;
}

/// Deep enough for a corner reached through two interfaces and a third for a block that meets
/// the corner edge-on; deeper chains would only cycle back.
constexpr int kMaxDepth = 4;
}  // namespace

BlockHalos::BlockHalos(const grid::Grid& grid, int width) : width_(width) {
  if (width < 0) throw Error(fmt::format("halo width must not be negative (got {})", width));
  matches_ = grid::match_interfaces(grid);
  boxes_.resize(grid.blocks.size());
  for (std::size_t b = 0; b < grid.blocks.size(); ++b) {
    const auto& block = grid.blocks[b];
    Box& box = boxes_[b];
    box.real = block.dims();
    for (int d = 0; d < 3; ++d) {
      bool lo = false, hi = false;
      for (const auto& patch : block.patches()) {
        if (patch.kind != grid::BoundaryKind::Periodic || grid::face_direction(patch.face) != d)
          continue;
        (grid::face_is_max(patch.face) ? hi : lo) = true;
      }
      if (lo && hi && block.dim(d) >= 2) {
        box.periodic[uz(d)] = true;
        box.real[uz(d)] = block.dim(d) - 1;
      }
    }
    for (const auto& patch : block.patches()) {
      if (patch.kind != grid::BoundaryKind::Interface) continue;
      const auto d = uz(grid::face_direction(patch.face));
      (grid::face_is_max(patch.face) ? box.hi : box.lo)[d] = width;
    }
    box.offset = size_;
    size_ += box.size();
  }
  for (const auto& m : matches_) {
    const auto& block = grid.blocks[uz(m.block)];
    for (std::size_t d = 0; d < 3; ++d) {
      const auto to = uz(m.to_partner.perm[d]);
      if (boxes_[uz(m.block)].periodic[d] != boxes_[uz(m.partner_block)].periodic[to]) {
        throw Error(fmt::format(
            "block '{}', interface patch '{}': a periodic direction meets a direction of block "
            "'{}' that is not periodic",
            block.name(), block.patches()[uz(m.patch)].name,
            grid.blocks[uz(m.partner_block)].name()));
      }
      // A periodic direction stores its points once (the last plane is the first); joined in
      // the opposite sense, a line of the halo would take the partner's stored points from the
      // other side of its seam, a period away from where this block's line continues.
      if (boxes_[uz(m.block)].periodic[d] && m.to_partner.sign[d] < 0) {
        throw Error(fmt::format(
            "block '{}', interface patch '{}': its periodic direction {} runs the opposite way "
            "in block '{}'; renumber one of the blocks so that both run the same way",
            block.name(), block.patches()[uz(m.patch)].name, "ijk"[d],
            grid.blocks[uz(m.partner_block)].name()));
      }
    }
    ranges_.push_back(grid::patch_range(block, block.patches()[uz(m.patch)]));
    faces_.push_back(block.patches()[uz(m.patch)].face);
    pinched_.push_back(pinched_edges(grid, m, ranges_.back(), faces_.back()));
  }
  // Union of the coincident real points; the root of a set is its first point in storage.
  parent_.resize(size_);
  std::iota(parent_.begin(), parent_.end(), 0L);
  for (std::size_t mi = 0; mi < matches_.size(); ++mi) {
    const auto& m = matches_[mi];
    const auto& r = ranges_[mi];
    for (int k = r[2][0]; k <= r[2][1]; ++k) {
      for (int j = r[1][0]; j <= r[1][1]; ++j) {
        for (int i = r[0][0]; i <= r[0][1]; ++i) {
          const std::array<int, 3> p{i, j, k};
          const long x = find(index(m.block, p));
          const long y = find(index(m.partner_block, m.to_partner.apply(p)));
          if (x != y) parent_[ul(std::max(x, y))] = std::min(x, y);
        }
      }
    }
  }
  source_.assign(size_, -1);
  unknown_.assign(size_, -1);
  std::vector<bool> carries(size_, false);
  pinched_points_.assign(size_, 0);
  for (int b = 0; b < blocks(); ++b) {
    const Box& box = boxes_[uz(b)];
    for (int k = -box.lo[2]; k < box.real[2] + box.hi[2]; ++k) {
      for (int j = -box.lo[1]; j < box.real[1] + box.hi[1]; ++j) {
        for (int i = -box.lo[0]; i < box.real[0] + box.hi[0]; ++i) {
          const std::array<int, 3> p{i, j, k};
          const auto q = ul(index(b, p));
          bool pinch = false;
          const long s = resolve(b, p, 0, &pinch);
          if (s < 0) continue;
          carries[q] = true;
          if (pinch) pinched_points_[q] = 1;
          if (s != static_cast<long>(q)) source_[q] = s;
        }
      }
    }
  }
  for (std::size_t q = 0; q < size_; ++q) {
    if (carries[q] && source_[q] < 0) unknown_[q] = static_cast<long>(unknowns_++);
  }
  for (std::size_t q = 0; q < size_; ++q) {
    if (source_[q] < 0) continue;
    unknown_[q] = unknown_[ul(source_[q])];
    copies_.push_back(q);
  }
}

long BlockHalos::find(long q) const {
  auto u = static_cast<std::size_t>(q);
  while (parent_[u] != static_cast<long>(u)) {
    parent_[u] = parent_[static_cast<std::size_t>(parent_[u])];  // path halving
    u = static_cast<std::size_t>(parent_[u]);
  }
  return static_cast<long>(u);
}

long BlockHalos::resolve(int b, const std::array<int, 3>& p_in, int depth, bool* pinched) const {
  const Box& box = boxes_[uz(b)];
  const auto p = box.wrap(p_in);
  if (box.is_real(p)) return find(index(b, p));
  if (depth >= kMaxDepth) return -1;
  // First the interfaces p lies straight across, then those it lies across beyond an edge of
  // the patch (a corner of the box), through the partner's own halo.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t mi = 0; mi < matches_.size(); ++mi) {
      const auto& m = matches_[mi];
      if (m.block != b) continue;
      const auto& patch_face = ranges_[mi];
      const int d = grid::face_direction(faces_[mi]);
      const bool beyond =
          grid::face_is_max(faces_[mi]) ? p[uz(d)] >= box.real[uz(d)] : p[uz(d)] < 0;
      if (!beyond) continue;
      bool straight = true, near = true, through_pinch = false;
      for (int t = 0; t < 3; ++t) {
        if (t == d) continue;
        const auto ut = uz(t);
        const int below = patch_face[ut][0] - p[ut], above = p[ut] - patch_face[ut][1];
        if (below > 0 || above > 0) straight = false;
        if (below > width_ || above > width_) near = false;
        // Beyond the patch's edge only where that is also beyond the box's edge (a corner of
        // the box): a patch that covers part of a face (a C-grid's wake cut beside the foil)
        // must not lend its partner's points to the halo of the rest of the face.
        // Exception: one line past an edge whose points lie on their own images (pinched_).
        const bool pinch =
            (below == 1 && pinched_[mi][ut][0]) || (above == 1 && pinched_[mi][ut][1]);
        if ((below > 0 || above > 0) && p[ut] >= 0 && p[ut] < box.real[ut]) {
          if (pinch) {
            through_pinch = true;
          } else {
            near = false;
          }
        }
      }
      if (pass == 0 ? !straight : (straight || !near)) continue;
      const auto target = m.to_partner.apply(p);
      if (!boxes_[uz(m.partner_block)].stored(target)) continue;
      bool deeper = false;
      const long s = resolve(m.partner_block, target, depth + 1, &deeper);
      if (s >= 0) {
        *pinched = *pinched || deeper || (pass == 1 && through_pinch);
        return s;
      }
    }
  }
  return -1;
}

long BlockHalos::index(int b, const std::array<int, 3>& p_in) const {
  const Box& box = boxes_[uz(b)];
  const auto p = box.wrap(p_in);
  if (!box.stored(p)) return -1;
  const int si = p[0] + box.lo[0], sj = p[1] + box.lo[1], sk = p[2] + box.lo[2];  // >= 0: stored
  const auto i = static_cast<std::size_t>(si);
  const auto j = static_cast<std::size_t>(sj);
  const auto k = static_cast<std::size_t>(sk);
  const auto n0 = static_cast<std::size_t>(box.n(0)), n1 = static_cast<std::size_t>(box.n(1));
  return static_cast<long>(box.offset + i + n0 * (j + n1 * k));
}

std::pair<int, std::array<int, 3>> BlockHalos::locate(std::size_t q) const {
  int b = 0;
  while (b + 1 < blocks() && boxes_[uz(b + 1)].offset <= q) ++b;
  const Box& box = boxes_[uz(b)];
  std::size_t r = q - box.offset;
  const auto n0 = static_cast<std::size_t>(box.n(0)), n1 = static_cast<std::size_t>(box.n(1));
  const std::array<int, 3> p{static_cast<int>(r % n0) - box.lo[0],
                             static_cast<int>((r / n0) % n1) - box.lo[1],
                             static_cast<int>(r / (n0 * n1)) - box.lo[2]};
  return {b, p};
}

void BlockHalos::exchange(std::vector<double>& field) const {
  if (field.size() != size_) {
    throw Error(
        fmt::format("halo exchange: field of {} values, the blocks store {}", field.size(), size_));
  }
  for (std::size_t q : copies_) field[q] = field[static_cast<std::size_t>(source_[q])];
}

}  // namespace carena::parallel
