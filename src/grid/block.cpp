#include "grid/block.hpp"

#include "core/error.hpp"
#include "core/strings.hpp"

namespace carena::grid {

namespace {
const std::vector<std::string>& kind_names() {
  static const std::vector<std::string> names = {"wall",     "inflow",   "outflow",   "symmetry",
                                                 "farfield", "periodic", "interface", "overset"};
  return names;
}
const std::vector<std::string>& face_names() {
  static const std::vector<std::string> names = {"imin", "imax", "jmin", "jmax", "kmin", "kmax"};
  return names;
}
}  // namespace

std::string to_string(BoundaryKind kind) {
  return kind_names()[static_cast<std::size_t>(kind)];
}

std::vector<std::string> boundary_kind_names() {
  return kind_names();
}

BoundaryKind boundary_kind_from_string(const std::string& name) {
  const auto& names = kind_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<BoundaryKind>(i);
  }
  throw Error("unknown boundary kind '" + name + "'" + did_you_mean(name, names) +
              "; valid kinds: " + join(names, ", "));
}

std::string to_string(Face face) {
  return face_names()[static_cast<std::size_t>(face)];
}

Face face_from_string(const std::string& name) {
  const auto& names = face_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<Face>(i);
  }
  throw Error("unknown face '" + name + "'" + did_you_mean(name, names) +
              "; valid faces: " + join(names, ", "));
}

Block::Block(std::string name, int ni, int nj, int nk) : name_(std::move(name)), dims_{ni, nj, nk} {
  if (ni < 1 || nj < 1 || nk < 1) {
    throw Error("block '" + name_ + "': dimensions must be at least 1");
  }
  const std::size_t n =
      static_cast<std::size_t>(ni) * static_cast<std::size_t>(nj) * static_cast<std::size_t>(nk);
  x_.assign(n, 0.0);
  y_.assign(n, 0.0);
  z_.assign(n, 0.0);
}

void Block::set_face(Face face, BoundaryKind kind, std::string name) {
  Patch p;
  p.face = face;
  p.kind = kind;
  p.name = std::move(name);
  patches_.push_back(std::move(p));
}

Grid single_block_grid(const Block& block) {
  Grid g;
  g.blocks.push_back(block);
  return g;
}

std::size_t Grid::points() const {
  std::size_t n = 0;
  for (const auto& b : blocks) n += b.size();
  return n;
}

}  // namespace carena::grid
