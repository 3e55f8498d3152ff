// A structured curvilinear block: (ni, nj, nk) points stored i-fastest, with an optional iblank
// field and boundary patches on its six faces.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace carena::grid {

/// Boundary kinds are a closed set: each maps to one matrix treatment in the solvers.
enum class BoundaryKind { Wall, Inflow, Outflow, Symmetry, FarField, Periodic, Interface, Overset };

std::string to_string(BoundaryKind kind);
/// Parses "wall", "inflow", ...; throws carena::Error listing the valid names.
BoundaryKind boundary_kind_from_string(const std::string& name);
std::vector<std::string> boundary_kind_names();

enum class Face { IMin, IMax, JMin, JMax, KMin, KMax };

std::string to_string(Face face);
Face face_from_string(const std::string& name);
/// 0 for i, 1 for j, 2 for k.
inline int face_direction(Face f) {
  return static_cast<int>(f) / 2;
}
inline bool face_is_max(Face f) {
  return static_cast<int>(f) % 2 == 1;
}

/// A boundary patch: a rectangle of points on one face. The two tangential index ranges are
/// half-open [begin, end) in the face's remaining directions in (i, j, k) order; end = -1 means
/// to the last point.
struct Patch {
  Face face = Face::IMin;
  BoundaryKind kind = BoundaryKind::Wall;
  std::string name;
  std::array<int, 2> begin{0, 0};
  std::array<int, 2> end{-1, -1};
  /// Interface and periodic patches: the partner block and face (point-matched).
  int neighbour_block = -1;
  Face neighbour_face = Face::IMin;
};

class Block {
 public:
  Block() = default;
  Block(std::string name, int ni, int nj, int nk);

  const std::string& name() const { return name_; }
  void set_name(std::string name) { name_ = std::move(name); }
  int ni() const { return dims_[0]; }
  int nj() const { return dims_[1]; }
  int nk() const { return dims_[2]; }
  int dim(int direction) const { return dims_[static_cast<std::size_t>(direction)]; }
  const std::array<int, 3>& dims() const { return dims_; }
  std::size_t size() const { return x_.size(); }

  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(dims_[0]) *
               (static_cast<std::size_t>(j) +
                static_cast<std::size_t>(dims_[1]) * static_cast<std::size_t>(k));
  }
  Eigen::Vector3d point(int i, int j, int k) const {
    const std::size_t n = index(i, j, k);
    return {x_[n], y_[n], z_[n]};
  }
  void set_point(int i, int j, int k, const Eigen::Vector3d& p) {
    const std::size_t n = index(i, j, k);
    x_[n] = p.x();
    y_[n] = p.y();
    z_[n] = p.z();
  }

  std::vector<double>& x() { return x_; }
  std::vector<double>& y() { return y_; }
  std::vector<double>& z() { return z_; }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& z() const { return z_; }
  /// Coordinate `d` (0 = x, 1 = y, 2 = z).
  std::vector<double>& coord(int d) { return d == 0 ? x_ : (d == 1 ? y_ : z_); }
  const std::vector<double>& coord(int d) const { return d == 0 ? x_ : (d == 1 ? y_ : z_); }

  /// iblank: 1 active, 0 hole, -1 fringe. Empty means every point active.
  std::vector<int>& iblank() { return iblank_; }
  const std::vector<int>& iblank() const { return iblank_; }
  bool has_iblank() const { return !iblank_.empty(); }

  std::vector<Patch>& patches() { return patches_; }
  const std::vector<Patch>& patches() const { return patches_; }
  void add_patch(Patch patch) { patches_.push_back(std::move(patch)); }
  /// Tags a whole face.
  void set_face(Face face, BoundaryKind kind, std::string name = "");

 private:
  std::string name_;
  std::array<int, 3> dims_{0, 0, 0};
  std::vector<double> x_, y_, z_;
  std::vector<int> iblank_;
  std::vector<Patch> patches_;
};

/// A multi-block grid.
struct Grid {
  std::vector<Block> blocks;
  std::size_t points() const;
};

/// The grid of one block.
Grid single_block_grid(const Block& block);

}  // namespace carena::grid
