// Point-matched block interfaces: the integer index map between the two sides of an Interface
// patch, found from the coordinates (no orientation has to be given, and none can be wrong).
// A patch on face F of block A, partner face F' of block B, maps A's point ijk to B's point
//   T(ijk) = offset + P ijk,  P a signed permutation,
// such that the points of the patch coincide with points of F', and A's outward face normal
// (index direction) maps to B's inward one: the point k planes outside A across F is the point k
// planes inside B. The map is affine, so it extends to A's halo beyond the patch's edges.
#pragma once

#include <array>
#include <vector>

#include "grid/block.hpp"

namespace carena::grid {

struct IndexTransform {
  /// Column d of P is the image of e_d: perm[d] = direction in B, sign[d] = +1 or -1.
  std::array<int, 3> perm{0, 1, 2};
  std::array<int, 3> sign{1, 1, 1};
  std::array<int, 3> offset{0, 0, 0};

  std::array<int, 3> apply(const std::array<int, 3>& ijk) const {
    std::array<int, 3> out = offset;
    for (std::size_t d = 0; d < 3; ++d) {
      out[static_cast<std::size_t>(perm[d])] += sign[d] * ijk[d];
    }
    return out;
  }
  IndexTransform inverse() const;
};

/// One side of a point-matched interface.
struct InterfaceMatch {
  int block = 0;
  int patch = 0;  ///< index into the block's patches
  int partner_block = 0;
  Face partner_face = Face::IMin;
  IndexTransform to_partner;
};

/// Matches every Interface patch of the grid to its partner face. Points coincide when they are
/// closer than `tolerance` times the shortest grid edge at the point. Throws carena::Error naming
/// the block, patch and point when a patch's partner does not exist, or a point has no
/// coincident partner point (the grid is not point-matched there).
std::vector<InterfaceMatch> match_interfaces(const Grid& grid, double tolerance = 1e-6);

/// The (i, j, k) ranges [lo, hi] of a patch's points on its block.
std::array<std::array<int, 2>, 3> patch_range(const Block& block, const Patch& patch);

}  // namespace carena::grid
