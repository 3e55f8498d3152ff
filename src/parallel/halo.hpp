// The points of a multi-block grid stored with halo planes across their point-matched interface
// faces, and which stored point each halo point copies. Every block is stored as a box of
// (real + halo) points, i fastest, one box after another; a point's box coordinates run from
// -halo(min face) to dim - 1 + halo(max face). A point shared by several blocks (an interface
// point, or one where several blocks meet) is owned by one of them, the first in storage order;
// its other copies and every halo point that lies on it copy the owner. The unknowns of an
// implicit system are the owned points; the halo and shared copies stand for their owner's
// unknown. Halo points that lie on no block (across an edge of the interface where the domain
// ends) carry nothing.
//
// The halo of a face is found through the interface's index map (grid::match_interfaces), and a
// halo point beyond an edge of its interface (a corner of the box) through the partner block's
// own halo, so where four blocks meet at an edge each sees the diagonal one.
//
// Where the points just past an edge of an interface patch lie on their own images across it
// (the wake cut of a C-grid ends at a closed trailing edge, whose two copies coincide), the halo
// continues one line past that edge: the cut's last point then sees its diagonal neighbour on
// the other side of the trailing edge. The line itself stays two sets of points (the foil's
// wall on each side), and those halo points are marked pinched(): flow::Layout hides them from
// a step along one direction that starts at a block's own point (from the trailing edge along
// the wall normal nothing is stored, as at any wall), and shows them to diagonal steps.
//
// A direction whose two faces are Periodic patches stores its first dim - 1 planes (the last
// repeats the first) and wraps; an interface may map it only to a periodic direction of its
// partner that runs the same way (e.g. the one-cell-thick direction of two-dimensional
// blocks): the coordinates a halo takes from across the interface are the partner's stored
// points, which lie a period away from the continuation of this block's line where the two
// run in opposite senses.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "grid/block.hpp"
#include "grid/interfaces.hpp"

namespace carena::parallel {

class BlockHalos {
 public:
  /// Halo planes of `width` points across every face that holds an Interface patch.
  BlockHalos(const grid::Grid& grid, int width);

  struct Box {
    std::array<int, 3> real{0, 0, 0};  ///< the block's stored points per direction
    std::array<bool, 3> periodic{false, false, false};
    std::array<int, 3> lo{0, 0, 0};  ///< halo planes below index 0
    std::array<int, 3> hi{0, 0, 0};  ///< halo planes above index dim - 1
    std::size_t offset = 0;          ///< storage index of the box's first point
    int n(int d) const {
      const auto u = static_cast<std::size_t>(d);
      return real[u] + lo[u] + hi[u];
    }
    std::size_t size() const {
      return static_cast<std::size_t>(n(0)) * static_cast<std::size_t>(n(1)) *
             static_cast<std::size_t>(n(2));
    }
    /// p with its periodic directions wrapped into [0, real).
    std::array<int, 3> wrap(std::array<int, 3> p) const {
      for (std::size_t d = 0; d < 3; ++d) {
        if (!periodic[d]) continue;
        p[d] %= real[d];
        if (p[d] < 0) p[d] += real[d];
      }
      return p;
    }
    bool is_real(const std::array<int, 3>& p) const {
      const auto w = wrap(p);
      for (std::size_t d = 0; d < 3; ++d) {
        if (w[d] < 0 || w[d] >= real[d]) return false;
      }
      return true;
    }
    bool stored(const std::array<int, 3>& p) const {
      const auto w = wrap(p);
      for (std::size_t d = 0; d < 3; ++d) {
        if (w[d] < -lo[d] || w[d] >= real[d] + hi[d]) return false;
      }
      return true;
    }
  };

  int blocks() const { return static_cast<int>(boxes_.size()); }
  const Box& box(int b) const { return boxes_[static_cast<std::size_t>(b)]; }
  int width() const { return width_; }
  /// All stored points, every box with its halo.
  std::size_t size() const { return size_; }
  /// Storage index of block b's point p (box coordinates, periodic directions wrapped); -1
  /// where the box stores none.
  long index(int b, const std::array<int, 3>& p) const;
  /// Block and box coordinates of a stored point.
  std::pair<int, std::array<int, 3>> locate(std::size_t q) const;

  /// The owner a stored point copies; -1 for an owned point and for a point that carries nothing.
  long source(std::size_t q) const { return source_[q]; }
  bool owned(std::size_t q) const { return unknown_[q] >= 0 && source_[q] < 0; }
  /// Halo or shared point that lies on no block point (nothing to copy).
  bool empty(std::size_t q) const { return unknown_[q] < 0; }
  /// Halo point found through a pinched edge (one line past an interface's edge; see above).
  /// Only stencils that reach it diagonally, from another halo point, may use it: the real
  /// points of the pinched line itself are wall points on both sides, and a step along the
  /// face normal from them must still find nothing (flow::Layout::neighbour).
  bool pinched(std::size_t q) const { return pinched_points_[q] != 0; }
  /// The unknown a stored point stands for (its owner's), numbered over the owned points in
  /// storage order; -1 for a point that carries nothing.
  long unknown(std::size_t q) const { return unknown_[q]; }
  std::size_t unknowns() const { return unknowns_; }

  /// Sets every copy to its owner's value: the one halo exchange of the solver.
  void exchange(std::vector<double>& field) const;

  const std::vector<grid::InterfaceMatch>& interfaces() const { return matches_; }

 private:
  /// The stored point block b's p lies on (-1: none); *pinched set when a pinched edge was
  /// crossed on the way.
  long resolve(int b, const std::array<int, 3>& p, int depth, bool* pinched) const;
  long find(long q) const;
  int width_ = 0;
  std::vector<Box> boxes_;
  std::size_t size_ = 0;
  std::vector<grid::InterfaceMatch> matches_;
  std::vector<std::array<std::array<int, 2>, 3>> ranges_;  ///< per match: its patch's points
  std::vector<grid::Face> faces_;                          ///< per match: its patch's face
  /// Per match, per direction, below the patch's first point and above its last: whether the
  /// face's line of points just past that edge lies on its own image across the interface (a
  /// C-grid's closed trailing edge, where the wake cut's two sides meet). The halo continues
  /// through such a line; the line's points stay their own (not merged with their images).
  std::vector<std::array<std::array<bool, 2>, 3>> pinched_;
  mutable std::vector<long> parent_;  ///< union-find over stored points
  std::vector<long> source_, unknown_;
  std::vector<std::size_t> copies_;  ///< the stored points that copy (source >= 0)
  std::vector<char> pinched_points_;
  std::size_t unknowns_ = 0;
};

}  // namespace carena::parallel
