// The stored points of the solver: every block of the grid as a box of points, i fastest, one
// box after another. A direction whose two end faces are periodic to each other stores only its
// first n-1 planes (the last plane repeats the first, shifted by a constant translation). Blocks
// joined by point-matched interfaces also store halo planes across those faces
// (carena::parallel::BlockHalos): a halo point, and a point a block shares with another that
// owns it, hold a copy of the owner's values (exchange()); the rows of the implicit systems are
// the owned points (unknown()). Stencils reach into the halo exactly as into their own block, so
// the discretization across an interface is the one inside a block. Every index computation of
// the solver goes through this class.
#pragma once

#include <mpi.h>

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "grid/block.hpp"
#include "grid/split.hpp"

namespace carena::parallel {
class BlockHalos;
}

namespace carena::flow {

/// A stored point's block and box coordinates (halo points lie outside [0, n)).
struct Ijk {
  static constexpr std::size_t kUnknownIndex = static_cast<std::size_t>(-1);
  std::array<int, 3> v{0, 0, 0};
  int block = 0;
  /// Its storage index when known (Layout::ijk sets it), so that neighbours are one addition.
  std::size_t index = kUnknownIndex;
  int& operator[](std::size_t d) { return v[d]; }
  int operator[](std::size_t d) const { return v[d]; }
};

/// Which rank holds each block (parallel::decompose), over a communicator. The default: one
/// process holds every block.
struct Distribution {
  MPI_Comm comm = MPI_COMM_SELF;
  std::vector<int> rank_of_block;  ///< empty: every block on this rank
  /// When blocks were cut for the ranks (grid::split_grid): the grid before the cut and where
  /// each block lies in it. Overset grids are assembled on the uncut grid, so that the
  /// connectivity does not depend on the cut. Empty: the grid's blocks are the user's own.
  std::shared_ptr<const grid::Grid> uncut;
  std::vector<grid::BlockOrigin> origin;
};

class Layout {
 public:
  /// Halo planes across interfaces: enough for the metrics of the first halo plane to be those
  /// of the block across (they need coordinates two planes further) and for the widest stencil.
  static constexpr int kHalo = 3;

  Layout() = default;
  /// One block (periodic directions are those whose min and max faces are both Periodic).
  explicit Layout(const grid::Block& block);
  /// Every block of the grid, joined through its Interface patches; with a distribution, the
  /// blocks of this rank (the copies of points that other ranks own come through MPI in
  /// exchange()). Throws carena::Error for interfaces that are not point-matched.
  explicit Layout(const grid::Grid& grid, const Distribution& distribution = {});

  /// The blocks this rank holds (layout block b is grid block grid_block(b)).
  int blocks() const { return static_cast<int>(boxes_.size()); }
  int grid_block(int b) const { return box(b).grid_block; }
  /// The layout block of grid block gb (-1: another rank holds it).
  int layout_block(int gb) const {
    for (int b = 0; b < blocks(); ++b)
      if (box(b).grid_block == gb) return b;
    return -1;
  }
  const std::string& block_name(int b) const { return box(b).name; }
  /// Number of a block's own stored planes in each direction (halo planes not counted).
  int n(int b, int d) const { return box(b).n[static_cast<std::size_t>(d)]; }
  bool periodic(int b, int d) const { return box(b).periodic[static_cast<std::size_t>(d)]; }
  /// The step in storage between neighbours of block b in direction d (within its box).
  std::size_t stride(int b, int d) const { return box(b).stride[static_cast<std::size_t>(d)]; }
  /// A periodic direction with one stored plane (a one-cell-thick 2D grid): every difference
  /// across it is zero, so the stencils skip it (the terms would cancel to round-off).
  bool flat(int b, int d) const {
    const Box& x = box(b);
    const auto ud = static_cast<std::size_t>(d);
    return x.periodic[ud] && x.n[ud] == 1;
  }
  /// Translation from plane 0 to plane n in a periodic direction (zero for rotations about the
  /// block, e.g. an O-grid's seam).
  const Eigen::Vector3d& period(int b, int d) const {
    return box(b).period[static_cast<std::size_t>(d)];
  }
  /// One-block conveniences (block 0), for callers that handle a single block.
  int n(int d) const { return n(0, d); }
  bool periodic(int d) const { return periodic(0, d); }
  const Eigen::Vector3d& period(int d) const { return period(0, d); }
  std::size_t index(int i, int j, int k) const { return index(0, i, j, k); }

  /// All stored points, halos included.
  std::size_t size() const { return size_; }

  /// Storage index of block b's point (i, j, k) (box coordinates; must be stored).
  std::size_t index(int b, int i, int j, int k) const {
    const Box& x = box(b);
    return x.offset + static_cast<std::size_t>(i + x.lo[0]) +
           static_cast<std::size_t>(x.stride[1]) * static_cast<std::size_t>(j + x.lo[1]) +
           static_cast<std::size_t>(x.stride[2]) * static_cast<std::size_t>(k + x.lo[2]);
  }
  Ijk ijk(std::size_t index) const;
  /// Storage index of block b's point (i, j, k) as the grid has it: a periodic direction's last
  /// plane is its plane 0.
  std::size_t stored(int b, const std::array<int, 3>& p) const {
    Ijk q;
    q.block = b;
    for (std::size_t d = 0; d < 3; ++d) q.v[d] = wrap(box(b), d, p[d]);
    return index(b, q.v[0], q.v[1], q.v[2]);
  }

  /// The stored index of (ijk + offset * e_d), wrapping periodic directions; -1 if outside the
  /// block's box or a halo point that lies on no block.
  /// Inline: the solver's stencils call it several times per point and term.
  long neighbour(const Ijk& p, int d, int offset) const { return stepped(p, d, offset, true); }
  /// neighbour(), pinched halo points included also from the block's own points: for the
  /// metric differences, whose discrete identities (the GCL) need the same stencils everywhere.
  long neighbour_through_pinch(const Ijk& p, int d, int offset) const {
    return stepped(p, d, offset, false);
  }
  /// The two above: hide_pinched hides pinched halo points from the block's own points.
  long stepped(const Ijk& p, int d, int offset, bool hide_pinched) const {
    const Box& x = box(p.block);
    const auto ud = static_cast<std::size_t>(d);
    int v = p.v[ud] + offset;
    if (v < -x.lo[ud] || v >= x.n[ud] + x.hi[ud]) {  // periodic directions have no halo
      if (!x.periodic[ud]) return -1;
      v %= x.n[ud];
      if (v < 0) v += x.n[ud];
    }
    const long s = base(p) + static_cast<long>(v - p.v[ud]) * static_cast<long>(x.stride[ud]);
    // Only a halo point can be empty; a block without halos has none.
    if (!x.halo) return s;
    const auto us = static_cast<std::size_t>(s);
    if (unknown_[us] < 0) return -1;
    // A pinched halo point is not there for the block's own points (parallel::BlockHalos).
    if (hide_pinched && x.pinched && pinched_[us] && real_[static_cast<std::size_t>(base(p))])
      return -1;
    return s;
  }
  /// A general offset in several directions at once; -1 if outside.
  long offset(const Ijk& p, const std::array<int, 3>& off) const {
    const Box& x = box(p.block);
    long s = base(p);
    for (std::size_t d = 0; d < 3; ++d) {
      if (off[d] == 0) continue;
      int v = p.v[d] + off[d];
      if (v < -x.lo[d] || v >= x.n[d] + x.hi[d]) {
        if (!x.periodic[d]) return -1;
        v %= x.n[d];
        if (v < 0) v += x.n[d];
      }
      s += static_cast<long>(v - p.v[d]) * static_cast<long>(x.stride[d]);
    }
    if (!x.halo) return s;
    const auto us = static_cast<std::size_t>(s);
    if (unknown_[us] < 0) return -1;
    // as neighbour(): a pinched halo point is not there for a step along one direction from
    // the block's own points (a diagonal step reaches it)
    if (x.pinched && pinched_[us] && real_[static_cast<std::size_t>(base(p))]) {
      int dirs = 0;
      for (const int o : off) dirs += o != 0 ? 1 : 0;
      if (dirs == 1) return -1;
    }
    return s;
  }
  /// Whether a block's own point lies on the edge of the domain: on a face of its block with
  /// nothing stored beyond it (an interface face has its halo beyond it).
  bool on_boundary(const Ijk& p) const;
  /// How many stored points follow ijk on the side `sign` (+1/-1) in direction d, counted up to
  /// 4 (large if periodic).
  int room(const Ijk& p, int d, int sign) const;

  /// Block point index of a block's own stored point.
  std::size_t block_index(const grid::Block& block, std::size_t index) const;

  /// The layout block whose box stores point q (ijk(q).block without the rest).
  int block_of(std::size_t q) const { return block_of_[q]; }
  /// A block's own point (not a halo point).
  bool real(std::size_t q) const { return real_[q] != 0; }
  /// A halo point that lies on no block: it carries nothing, no stencil may use it.
  bool empty(std::size_t q) const { return unknown_[q] < 0; }
  /// A point whose row the implicit systems solve (not a copy of another block's point).
  bool owned(std::size_t q) const { return owned_[q] != 0; }
  /// The unknown (global row of the implicit systems) a stored point stands for: its owner's.
  /// Each rank's unknowns are contiguous, from first_unknown().
  long unknown(std::size_t q) const { return unknown_[q]; }
  /// This rank's unknowns (its owned points), and all ranks'.
  std::size_t unknowns() const { return unknowns_; }
  std::size_t global_unknowns() const { return global_unknowns_; }
  long first_unknown() const { return first_unknown_; }
  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  /// The blocks of the whole grid (on every rank).
  int grid_blocks() const { return static_cast<int>(rank_of_block_.size()); }
  /// The rank that holds grid block gb.
  int rank_of_block(int gb) const { return rank_of_block_[static_cast<std::size_t>(gb)]; }
  int ranks() const { return ranks_; }
  /// Sums, maxima and minima over the ranks (the value itself on one process).
  double sum(double v) const;
  double max(double v) const;
  long min(long v) const;
  /// Rank `root`'s text on every rank.
  void broadcast(std::string& text, int root) const;
  /// The owned points in the order of their unknowns.
  const std::vector<std::size_t>& owned_points() const { return owned_points_; }
  /// Whether some points are copies (halos or shared interface points).
  bool has_copies() const { return !copies_.empty() || !peers_.empty(); }
  /// Sets every copy to its owner's value (the halo exchange).
  void exchange(std::vector<double>& field) const;
  /// The halo exchange of values held per unknown (a linear solver's vectors): `values` holds
  /// `lanes` numbers for each of this rank's unknowns, in their order, interleaved; `halo`
  /// (lanes * size() numbers or more) receives at lanes q + c, for every stored point q that copies
  /// a point of another rank, its owner's values. Other entries of `halo` are left as they are.
  void exchange_unknowns(const double* values, std::size_t lanes, std::vector<double>& halo) const;
  /// Per stored point: 1 where another rank holds a copy of it (its value is sent in
  /// exchange()), else 0.
  std::vector<char> sent_to_other_ranks() const;

 private:
  struct Box {
    std::string name;
    int grid_block = 0;
    std::array<int, 3> n{0, 0, 0}, lo{0, 0, 0}, hi{0, 0, 0};
    std::array<std::size_t, 3> stride{1, 0, 0};
    std::array<bool, 3> periodic{false, false, false};
    bool halo = false;     ///< some halo planes (so some points may be empty)
    bool pinched = false;  ///< some halo points found through a pinched edge
    std::array<Eigen::Vector3d, 3> period{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                          Eigen::Vector3d::Zero()};
    std::size_t offset = 0;
    std::size_t size = 0;
  };
  const Box& box(int b) const { return boxes_[static_cast<std::size_t>(b)]; }
  long base(const Ijk& p) const {
    return static_cast<long>(
        p.index != Ijk::kUnknownIndex ? p.index : index(p.block, p.v[0], p.v[1], p.v[2]));
  }
  /// Coordinate v in direction d, wrapped if periodic; a value outside the box if not stored.
  static int wrap(const Box& x, std::size_t d, int v) {
    if (!x.periodic[d] || (v >= 0 && v < x.n[d])) return v;
    v %= x.n[d];
    return v < 0 ? v + x.n[d] : v;
  }
  void add_box(const grid::Block& block, const std::array<int, 3>& lo,
               const std::array<int, 3>& hi);
  /// The exchange with the other ranks, `lanes` numbers a point: send(q, out) writes those of
  /// sent point q, receive(q, in) takes those of received copy q (layout.cpp only).
  template <class Send, class Receive>
  void exchange_with_peers(std::size_t lanes, int tag, const Send& send,
                           const Receive& receive) const;
  std::vector<Box> boxes_;
  std::size_t size_ = 0;
  std::vector<char> real_, owned_, pinched_;
  std::vector<int> block_of_;  ///< the box of every stored point
  std::vector<long> unknown_, source_;
  std::vector<std::size_t> copies_, owned_points_;
  struct Peer {
    int rank = 0;
    std::vector<std::size_t> send, recv;  ///< local points sent, local copies received
  };
  std::vector<Peer> peers_;
  std::vector<int> rank_of_block_;
  std::size_t unknowns_ = 0, global_unknowns_ = 0;
  long first_unknown_ = 0;
  MPI_Comm comm_ = MPI_COMM_SELF;
  int rank_ = 0, ranks_ = 1;
  void finish();
};

}  // namespace carena::flow
