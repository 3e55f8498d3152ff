#include "grid/split.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <utility>

#include "core/error.hpp"
#include "grid/interfaces.hpp"

namespace carena::grid {

namespace {
using Box = std::array<std::array<int, 2>, 3>;

std::size_t uz(int v) {
  return static_cast<std::size_t>(v);
}
/// Tangential directions of a face direction, in (i, j, k) order (as Patch ranges have them).
std::array<int, 2> tangential(int d) {
  return {d == 0 ? 1 : 0, d == 2 ? 1 : 2};
}
/// The first point of each of np parts of n points (part p spans cuts[p] .. cuts[p + 1]).
std::vector<int> part_starts(int n, int np) {
  std::vector<int> cuts;
  for (int p = 0; p <= np; ++p)
    cuts.push_back(static_cast<int>((static_cast<long>(p) * (n - 1) + np / 2) / np));
  return cuts;
}
/// The index box spanned by the images of a box's two corners.
Box image(const IndexTransform& t, const Box& box) {
  const auto a = t.apply({box[0][0], box[1][0], box[2][0]});
  const auto b = t.apply({box[0][1], box[1][1], box[2][1]});
  Box out{};
  for (std::size_t d = 0; d < 3; ++d) out[d] = {std::min(a[d], b[d]), std::max(a[d], b[d])};
  return out;
}

/// How one block is cut: its part counts, the first point of each part along each direction
/// (part p spans starts[d][p] .. starts[d][p + 1], shared planes) and the index of its first
/// piece in the cut grid (pieces in i, j, k part order, i fastest).
struct BlockCuts {
  std::array<int, 3> parts{1, 1, 1};
  std::array<std::vector<int>, 3> starts;
  int first = 0;
  bool whole() const { return parts == std::array<int, 3>{1, 1, 1}; }
  int piece(const std::array<int, 3>& at) const {
    return first + at[0] + parts[0] * (at[1] + parts[1] * at[2]);
  }
  int count() const { return parts[0] * parts[1] * parts[2]; }
  /// The part numbers of piece s of the block (0 <= s < count()).
  std::array<int, 3> part(int s) const {
    return {s % parts[0], (s / parts[0]) % parts[1], s / (parts[0] * parts[1])};
  }
};

/// The points (and iblank) of `from` from its point `lo` on, into `to`, which they fill.
void copy_points(const Block& from, const std::array<int, 3>& lo, Block& to) {
  if (from.has_iblank()) to.iblank().resize(to.size());
  for (int k = 0; k < to.nk(); ++k) {
    for (int j = 0; j < to.nj(); ++j) {
      for (int i = 0; i < to.ni(); ++i) {
        to.set_point(i, j, k, from.point(lo[0] + i, lo[1] + j, lo[2] + k));
        if (from.has_iblank()) {
          to.iblank()[to.index(i, j, k)] =
              from.iblank()[from.index(lo[0] + i, lo[1] + j, lo[2] + k)];
        }
      }
    }
  }
}

BlockCuts block_cuts(const Block& block, const std::array<int, 3>& parts, int first) {
  BlockCuts out;
  out.parts = parts;
  out.first = first;
  for (int d = 0; d < 3; ++d) {
    const int np = parts[uz(d)], n = block.dim(d);
    if (np < 1) {
      throw Error(
          fmt::format("block '{}': split into {} parts along {}", block.name(), np, "ijk"[d]));
    }
    if (np > 1) {
      // At least 3 points a part: a point next to a shared plane then never has a boundary
      // point of the block across as its neighbour.
      if ((n - 1) / np < 2) {
        throw Error(fmt::format(
            "block '{}': {} points along {} cannot be split into {} parts of at least 3 points",
            block.name(), n, "ijk"[d], np));
      }
      for (const auto& p : block.patches()) {
        if (p.kind == BoundaryKind::Periodic && face_direction(p.face) == d) {
          throw Error(fmt::format("block '{}': the periodic direction {} cannot be split",
                                  block.name(), "ijk"[d]));
        }
      }
    }
    out.starts[uz(d)] = part_starts(n, np);
  }
  return out;
}

/// Adds to `sub` (a piece of a block whose point (0, 0, 0) is the block's point `lo`) the
/// patches of `own`, the part of interface patch `op` on it (its points in the block), whose
/// map to the partner block is `to`: one patch per piece of the partner that holds part of the
/// image. A piece's overlap one point wide in a direction the image spans lies on a shared plane
/// of the partner's cut, which the neighbouring piece holds too, and is left to it.
void add_interface_pieces(Block& sub, const Patch& op, const Box& own, const std::array<int, 3>& lo,
                          const IndexTransform& to, const BlockCuts& partner) {
  const auto t = tangential(face_direction(op.face));
  const Box img = image(to, own);
  const IndexTransform back = to.inverse();
  for (int s = 0; s < partner.count(); ++s) {
    const std::array<int, 3> other = partner.part(s);
    Box part_img{};
    bool overlap = true, thin = false;
    for (std::size_t e = 0; e < 3; ++e) {
      const int l0 = partner.starts[e][uz(other[e])];
      const int l1 = partner.starts[e][uz(other[e] + 1)];
      part_img[e] = {std::max(img[e][0], l0), std::min(img[e][1], l1)};
      if (part_img[e][0] > part_img[e][1]) overlap = false;
      if (img[e][1] > img[e][0] && part_img[e][0] == part_img[e][1]) thin = true;
    }
    if (!overlap || thin) continue;
    const Box pre = image(back, part_img);
    Patch q = op;
    for (std::size_t r = 0; r < 2; ++r) {
      const auto ut = uz(t[r]);
      const int n = sub.dim(t[r]);
      q.begin[r] = pre[ut][0] - lo[ut];
      q.end[r] = pre[ut][1] - lo[ut] + 1 == n ? -1 : pre[ut][1] - lo[ut] + 1;
    }
    q.neighbour_block = partner.piece(other);
    sub.add_patch(q);
  }
}
}  // namespace

Grid split_block(const Block& block, const std::array<int, 3>& parts, int self) {
  if (parts == std::array<int, 3>{1, 1, 1}) {
    Grid grid;
    grid.blocks.push_back(block);
    return grid;
  }
  Grid solo;
  solo.blocks.push_back(block);
  for (auto& p : solo.blocks[0].patches()) {
    if (p.kind != BoundaryKind::Interface) continue;
    if (p.neighbour_block != self) {
      throw Error(fmt::format(
          "block '{}': its interface '{}' joins another block; split_grid cuts it with the grid",
          block.name(), p.name));
    }
    p.neighbour_block = 0;
  }
  return split_grid(solo, {parts});
}

Grid split_grid(const Grid& grid, const std::vector<std::array<int, 3>>& parts,
                std::vector<BlockOrigin>* origin) {
  const std::size_t nb = grid.blocks.size();
  if (parts.size() != nb)
    throw Error(fmt::format("split: {} part counts for {} blocks", parts.size(), nb));
  std::vector<BlockCuts> cuts;
  int first = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    cuts.push_back(block_cuts(grid.blocks[b], parts[b], first));
    first += cuts.back().count();
  }
  const auto partner_of = [&](const Block& block, const Patch& p) {
    if (p.neighbour_block < 0 || uz(p.neighbour_block) >= nb) {
      throw Error(fmt::format("block '{}': interface '{}' joins block {}, which the grid lacks",
                              block.name(), p.name, p.neighbour_block));
    }
    return uz(p.neighbour_block);
  };
  // The index maps of the interfaces with a cut block on either side (from the coordinates).
  std::map<std::pair<std::size_t, std::size_t>, IndexTransform> maps;
  bool mapped = false;
  for (std::size_t b = 0; b < nb; ++b) {
    for (const auto& p : grid.blocks[b].patches()) {
      if (p.kind != BoundaryKind::Interface) continue;
      const std::size_t q = partner_of(grid.blocks[b], p);
      mapped = mapped || !cuts[b].whole() || !cuts[q].whole();
    }
  }
  if (mapped) {
    for (const auto& m : match_interfaces(grid))
      maps.emplace(std::make_pair(uz(m.block), uz(m.patch)), m.to_partner);
  }
  Grid out;
  if (origin != nullptr) origin->clear();
  for (std::size_t bi = 0; bi < nb; ++bi) {
    const Block& block = grid.blocks[bi];
    const BlockCuts& bc = cuts[bi];
    for (int piece = 0; piece < bc.count(); ++piece) {
      const std::array<int, 3> part = bc.part(piece);
      std::array<int, 3> lo{}, n{};
      for (std::size_t d = 0; d < 3; ++d) {
        lo[d] = bc.starts[d][uz(part[d])];
        n[d] = bc.starts[d][uz(part[d] + 1)] - lo[d] + 1;
      }
      const std::string name =
          bc.whole() ? block.name()
                     : fmt::format("{}.{}.{}.{}", block.name(), part[0], part[1], part[2]);
      Block sub(name, n[0], n[1], n[2]);
      copy_points(block, lo, sub);
      for (int f = 0; f < 6; ++f) {
        const auto face = static_cast<Face>(f);
        const int d = face_direction(face);
        const bool hi = face_is_max(face);
        const int at = hi ? lo[uz(d)] + n[uz(d)] - 1 : lo[uz(d)];
        const bool outer = hi ? at == block.dim(d) - 1 : at == 0;
        if (!outer) {
          Patch p;
          p.face = face;
          p.kind = BoundaryKind::Interface;
          p.name = "interface";
          auto across = part;
          across[uz(d)] += hi ? 1 : -1;
          p.neighbour_block = bc.piece(across);
          p.neighbour_face = static_cast<Face>(hi ? f - 1 : f + 1);
          sub.add_patch(p);
          continue;
        }
        const auto t = tangential(d);
        for (std::size_t pi = 0; pi < block.patches().size(); ++pi) {
          const Patch& op = block.patches()[pi];
          if (op.face != face) continue;
          Patch p = op;
          bool empty = false;
          for (std::size_t s = 0; s < 2; ++s) {
            const auto ut = uz(t[s]);
            const int end = op.end[s] < 0 ? block.dim(t[s]) : op.end[s];
            const int b0 = std::max(op.begin[s], lo[ut]);
            const int e0 = std::min(end, lo[ut] + n[ut]);
            if (e0 <= b0) empty = true;
            p.begin[s] = b0 - lo[ut];
            p.end[s] = e0 - lo[ut] == n[ut] ? -1 : e0 - lo[ut];
          }
          if (empty) continue;
          if (op.kind != BoundaryKind::Interface) {
            // a periodic patch of a cut block wraps onto its own piece (its direction is never
            // cut); a whole block's partner index is renumbered (the solver reads only the face
            // kinds of periodic patches)
            if (op.neighbour_block >= 0 && uz(op.neighbour_block) < nb) {
              p.neighbour_block = bc.whole() ? cuts[uz(op.neighbour_block)].first : bc.piece(part);
            }
            sub.add_patch(p);
            continue;
          }
          const std::size_t partner = partner_of(block, op);
          if (bc.whole() && cuts[partner].whole()) {
            p.neighbour_block = cuts[partner].first;
            sub.add_patch(p);
            continue;
          }
          // the piece's points in the uncut block
          Box own = patch_range(sub, p);
          for (std::size_t e = 0; e < 3; ++e) own[e] = {own[e][0] + lo[e], own[e][1] + lo[e]};
          add_interface_pieces(sub, op, own, lo, maps.at({bi, pi}), cuts[partner]);
        }
      }
      if (origin != nullptr) origin->push_back({static_cast<int>(bi), lo, n});
      out.blocks.push_back(std::move(sub));
    }
  }
  return out;
}

}  // namespace carena::grid
