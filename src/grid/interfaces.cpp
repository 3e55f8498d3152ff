#include "grid/interfaces.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace carena::grid {

namespace {

std::size_t uz(int v) {
  return static_cast<std::size_t>(v);
}

std::string point_text(const std::array<int, 3>& p) {
  return fmt::format("({}, {}, {})", p[0], p[1], p[2]);
}

Eigen::Vector3d at(const Block& b, const std::array<int, 3>& p) {
  return b.point(p[0], p[1], p[2]);
}

/// The shortest edge from p to its neighbours in the block.
double shortest_edge(const Block& b, const std::array<int, 3>& p) {
  double h = std::numeric_limits<double>::infinity();
  for (std::size_t d = 0; d < 3; ++d) {
    for (int s = -1; s <= 1; s += 2) {
      auto q = p;
      q[d] += s;
      if (q[d] < 0 || q[d] >= b.dim(static_cast<int>(d))) continue;
      h = std::min(h, (at(b, q) - at(b, p)).norm());
    }
  }
  return h;
}

bool inside(const std::array<std::array<int, 2>, 3>& r, const std::array<int, 3>& p) {
  for (std::size_t d = 0; d < 3; ++d) {
    if (p[d] < r[d][0] || p[d] > r[d][1]) return false;
  }
  return true;
}

}  // namespace

IndexTransform IndexTransform::inverse() const {
  IndexTransform inv;
  for (std::size_t d = 0; d < 3; ++d) {
    inv.perm[uz(perm[d])] = static_cast<int>(d);
    inv.sign[uz(perm[d])] = sign[d];
  }
  const auto back = inv.apply(offset);  // P^-1 offset
  for (std::size_t d = 0; d < 3; ++d) inv.offset[d] = -back[d];
  return inv;
}

std::array<std::array<int, 2>, 3> patch_range(const Block& block, const Patch& patch) {
  const int d = face_direction(patch.face);
  const int t1 = d == 0 ? 1 : 0;
  const int t2 = d == 2 ? 1 : 2;
  std::array<std::array<int, 2>, 3> r{};
  const int fixed = face_is_max(patch.face) ? block.dim(d) - 1 : 0;
  r[uz(d)] = {fixed, fixed};
  const std::array<int, 2> t{t1, t2};
  for (std::size_t a = 0; a < 2; ++a) {
    const int n = block.dim(t[a]);
    const int end = patch.end[a] < 0 ? n : std::min(patch.end[a], n);
    r[uz(t[a])] = {patch.begin[a], end - 1};
  }
  return r;
}

std::vector<InterfaceMatch> match_interfaces(const Grid& grid, double tolerance) {
  std::vector<InterfaceMatch> out;
  for (std::size_t a = 0; a < grid.blocks.size(); ++a) {
    const Block& A = grid.blocks[a];
    for (std::size_t pi = 0; pi < A.patches().size(); ++pi) {
      const Patch& patch = A.patches()[pi];
      if (patch.kind != BoundaryKind::Interface) continue;
      const std::string what = fmt::format("block '{}', interface patch '{}' on face {}", A.name(),
                                           patch.name, to_string(patch.face));
      if (patch.neighbour_block < 0 ||
          static_cast<std::size_t>(patch.neighbour_block) >= grid.blocks.size()) {
        throw Error(fmt::format("{}: partner block {} does not exist (the grid has {} blocks)",
                                what, patch.neighbour_block, grid.blocks.size()));
      }
      const Block& B = grid.blocks[uz(patch.neighbour_block)];
      const Face fb = patch.neighbour_face;
      const int da = face_direction(patch.face), db = face_direction(fb);
      const auto range = patch_range(A, patch);
      for (std::size_t d = 0; d < 3; ++d) {
        if (range[d][0] > range[d][1] || range[d][0] < 0) {
          throw Error(fmt::format("{}: empty or invalid point range", what));
        }
      }
      // The points of B's face, less the patch itself when it faces its own block's face.
      const bool self = B.name() == A.name() && uz(patch.neighbour_block) == a && fb == patch.face;
      std::vector<std::array<int, 3>> candidates;
      {
        Patch whole;
        whole.face = fb;
        const auto fr = patch_range(B, whole);
        for (int k = fr[2][0]; k <= fr[2][1]; ++k)
          for (int j = fr[1][0]; j <= fr[1][1]; ++j)
            for (int i = fr[0][0]; i <= fr[0][1]; ++i) {
              const std::array<int, 3> p{i, j, k};
              if (self && inside(range, p)) continue;
              candidates.push_back(p);
            }
      }
      const auto nearest = [&](const std::array<int, 3>& p) {
        const Eigen::Vector3d x = at(A, p);
        const double tol = tolerance * shortest_edge(A, p);
        double best = std::numeric_limits<double>::infinity();
        std::array<int, 3> arg{-1, -1, -1};
        for (const auto& c : candidates) {
          const double dist = (at(B, c) - x).norm();
          if (dist < best) {
            best = dist;
            arg = c;
          }
        }
        if (!(best <= tol)) {
          throw Error(fmt::format(
              "{}: point {} at ({:.6g}, {:.6g}, {:.6g}) has no coincident point on face {} of "
              "block '{}' (nearest {:.3g} away, tolerance {:.3g}): the interface is not "
              "point-matched",
              what, point_text(p), x.x(), x.y(), x.z(), to_string(fb), B.name(), best, tol));
        }
        return arg;
      };
      std::array<int, 3> c0{range[0][0], range[1][0], range[2][0]};
      const auto m0 = nearest(c0);
      IndexTransform t;
      std::array<bool, 3> used{false, false, false};
      used[uz(db)] = true;
      t.perm[uz(da)] = db;
      const int out_a = face_is_max(patch.face) ? 1 : -1;
      const int in_b = face_is_max(fb) ? -1 : 1;
      t.sign[uz(da)] = out_a * in_b;
      std::vector<int> unresolved;
      for (int d = 0; d < 3; ++d) {
        if (d == da) continue;
        if (range[uz(d)][1] == range[uz(d)][0]) {
          unresolved.push_back(d);
          continue;
        }
        auto c1 = c0;
        c1[uz(d)] += 1;
        const auto m1 = nearest(c1);
        int dir = -1, sgn = 0;
        for (int e = 0; e < 3; ++e) {
          const int diff = m1[uz(e)] - m0[uz(e)];
          if (std::abs(diff) == 1 && dir < 0) {
            dir = e;
            sgn = diff;
          } else if (diff != 0) {
            dir = -2;
          }
        }
        if (dir < 0 || used[uz(dir)]) {
          throw Error(fmt::format(
              "{}: neighbouring points {} and {} match points {} and {} of block '{}', which are "
              "not neighbours along one face direction: the interface is not point-matched",
              what, point_text(c0), point_text(c1), point_text(m0), point_text(m1), B.name()));
        }
        used[uz(dir)] = true;
        t.perm[uz(d)] = dir;
        t.sign[uz(d)] = sgn;
      }
      for (int d : unresolved) {  // one point wide (a thin block): the remaining direction
        for (int e = 0; e < 3; ++e) {
          if (used[uz(e)]) continue;
          used[uz(e)] = true;
          t.perm[uz(d)] = e;
          t.sign[uz(d)] = 1;
          break;
        }
      }
      const auto pm0 = IndexTransform{t.perm, t.sign, {0, 0, 0}}.apply(c0);
      for (std::size_t d = 0; d < 3; ++d) t.offset[d] = m0[d] - pm0[d];
      // Every point of the patch must land on a coincident point of B's face.
      for (int k = range[2][0]; k <= range[2][1]; ++k)
        for (int j = range[1][0]; j <= range[1][1]; ++j)
          for (int i = range[0][0]; i <= range[0][1]; ++i) {
            const std::array<int, 3> p{i, j, k};
            const auto m = t.apply(p);
            bool ok = true;
            for (int d = 0; d < 3; ++d) ok = ok && m[uz(d)] >= 0 && m[uz(d)] < B.dim(d);
            const double tol = tolerance * shortest_edge(A, p);
            if (!ok || !((at(B, m) - at(A, p)).norm() <= tol)) {
              throw Error(fmt::format(
                  "{}: point {} does not coincide with point {} of block '{}', where the "
                  "interface's index map puts it: the interface is not point-matched",
                  what, point_text(p), point_text(m), B.name()));
            }
          }
      InterfaceMatch im;
      im.block = static_cast<int>(a);
      im.patch = static_cast<int>(pi);
      im.partner_block = patch.neighbour_block;
      im.partner_face = fb;
      im.to_partner = t;
      out.push_back(im);
    }
  }
  return out;
}

}  // namespace carena::grid
