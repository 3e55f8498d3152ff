// The unknowns of one structured block: points are numbered i-fastest; a direction whose two end
// faces are periodic to each other stores only its first n-1 planes (the last plane repeats the
// first, shifted by a constant translation). Every index computation of the solver goes through
// this class, so a later MPI decomposition (sub-blocks with halos) changes only here.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>

#include "grid/block.hpp"

namespace carena::flow {

class Layout {
 public:
  Layout() = default;
  /// Periodic directions are those whose min and max faces are both Periodic patches.
  explicit Layout(const grid::Block& block);

  /// Number of stored planes in each direction.
  int n(int d) const { return n_[static_cast<std::size_t>(d)]; }
  bool periodic(int d) const { return periodic_[static_cast<std::size_t>(d)]; }
  std::size_t size() const { return size_; }

  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(n_[0]) *
               (static_cast<std::size_t>(j) +
                static_cast<std::size_t>(n_[1]) * static_cast<std::size_t>(k));
  }
  std::array<int, 3> ijk(std::size_t index) const;

  /// The stored index of (ijk + offset * e_d), wrapping periodic directions; -1 if outside.
  /// Inline: the solver's stencils call it several times per point and term.
  long neighbour(const std::array<int, 3>& ijk, int d, int offset) const {
    const auto ud = static_cast<std::size_t>(d);
    const int v = wrap(ud, ijk[ud] + offset);
    if (v < 0) return -1;
    std::array<int, 3> q = ijk;
    q[ud] = v;
    return static_cast<long>(index(q[0], q[1], q[2]));
  }
  /// A general offset in several directions at once; -1 if outside.
  long offset(const std::array<int, 3>& ijk, const std::array<int, 3>& off) const {
    std::array<int, 3> q{};
    for (std::size_t d = 0; d < 3; ++d) {
      q[d] = wrap(d, ijk[d] + off[d]);
      if (q[d] < 0) return -1;
    }
    return static_cast<long>(index(q[0], q[1], q[2]));
  }
  /// Whether a point lies on a non-periodic block face.
  bool on_boundary(const std::array<int, 3>& ijk) const;
  /// How many points exist on the side `sign` (+1/-1) of ijk in direction d (large if periodic).
  int room(const std::array<int, 3>& ijk, int d, int sign) const;

  /// Block point index of a stored point.
  std::size_t block_index(const grid::Block& block, std::size_t index) const;
  /// Translation from plane 0 to plane n in a periodic direction (zero for rotations about the
  /// block, e.g. an O-grid's seam).
  const Eigen::Vector3d& period(int d) const { return period_[static_cast<std::size_t>(d)]; }

 private:
  /// Plane v in direction d, wrapped if periodic; -1 outside a non-periodic direction.
  int wrap(std::size_t d, int v) const {
    if (v >= 0 && v < n_[d]) return v;
    if (!periodic_[d]) return -1;
    v %= n_[d];
    return v < 0 ? v + n_[d] : v;
  }
  std::array<int, 3> n_{0, 0, 0};
  std::array<bool, 3> periodic_{false, false, false};
  std::array<Eigen::Vector3d, 3> period_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                         Eigen::Vector3d::Zero()};
  std::size_t size_ = 0;
};

}  // namespace carena::flow
