// Multi-block test grids: a block of a grid turned a quarter in index space, so that its
// interfaces join blocks of different orientations.
#pragma once

#include <cmath>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "flow/box_grid.hpp"
#include "flow/flow_solver.hpp"
#include "grid/block.hpp"

namespace carena::flow::test {

/// A point's coordinates rounded to 1e-8, to match the points of two grids of one domain.
using Key = std::tuple<long, long, long>;
inline Key key(const Eigen::Vector3d& x) {
  return {std::lround(x.x() * 1e8), std::lround(x.y() * 1e8), std::lround(x.z() * 1e8)};
}

/// The lid-driven cavity on the unit square, n x n points one cell thick (periodic k): walls
/// "wall", the lid "lid" (y = 1).
inline grid::Block cavity_box(int n) {
  BoxSpec spec;
  spec.points = {n, n, 2};
  grid::Block box = make_box(spec);
  box.set_name("cavity");
  box.patches().clear();
  box.set_face(grid::Face::IMin, grid::BoundaryKind::Wall, "wall");
  box.set_face(grid::Face::IMax, grid::BoundaryKind::Wall, "wall");
  box.set_face(grid::Face::JMin, grid::BoundaryKind::Wall, "wall");
  box.set_face(grid::Face::JMax, grid::BoundaryKind::Wall, "lid");
  box.set_face(grid::Face::KMin, grid::BoundaryKind::Periodic, "pz");
  box.set_face(grid::Face::KMax, grid::BoundaryKind::Periodic, "pz");
  return box;
}

/// Its walls at rest and the lid moving at 1 m/s along x.
inline std::vector<BoundaryCondition> cavity_conditions() {
  BoundaryCondition wall;
  wall.patch = "wall";
  BoundaryCondition lid;
  lid.patch = "lid";
  lid.velocity = [](const Eigen::Vector3d&, double) { return Eigen::Vector3d(1.0, 0.0, 0.0); };
  return {wall, lid};
}

/// Settings whose linear and outer iterations converge far below what a comparison of two
/// discretizations asks (1e-9 and less): six outer iterations, solvers to 1e-13.
inline FlowSettings tight_settings(double nu, double dt) {
  FlowSettings s;
  s.nu = nu;
  s.dt = dt;
  s.max_outer = 6;
  s.outer_tolerance = 1e-12;
  s.momentum.rtol = 1e-13;
  s.pressure.rtol = 1e-13;
  s.momentum.atol = 1e-16;
  s.pressure.atol = 1e-16;
  return s;
}

/// Block b of the grid re-indexed as b'(i', j', k) = b(j', nj - 1 - i', k) (the same points, a
/// right-handed quarter turn about k), or with `back` the other way, b'(i', j', k) =
/// b(ni - 1 - j', i', k) (b's j runs on as i', its i backwards as j'); its patches (whole faces
/// only) and its partners' interface faces follow.
inline grid::Grid turn_block(const grid::Grid& grid, int b, bool back = false) {
  using grid::Face;
  const auto turned = [back](Face f) {
    switch (f) {
      case Face::IMin: return back ? Face::JMax : Face::JMin;
      case Face::IMax: return back ? Face::JMin : Face::JMax;
      case Face::JMin: return back ? Face::IMin : Face::IMax;
      case Face::JMax: return back ? Face::IMax : Face::IMin;
      default: return f;
    }
  };
  grid::Grid out = grid;
  const grid::Block& src = grid.blocks[static_cast<std::size_t>(b)];
  grid::Block t(src.name(), src.nj(), src.ni(), src.nk());
  for (int k = 0; k < t.nk(); ++k)
    for (int j = 0; j < t.nj(); ++j)
      for (int i = 0; i < t.ni(); ++i)
        t.set_point(i, j, k,
                    back ? src.point(src.ni() - 1 - j, i, k) : src.point(j, src.nj() - 1 - i, k));
  for (grid::Patch p : src.patches()) {
    if (p.begin != std::array<int, 2>{0, 0} || p.end != std::array<int, 2>{-1, -1})
      throw std::runtime_error("turn_block: whole-face patches only");
    p.face = turned(p.face);
    if (p.kind == grid::BoundaryKind::Interface && p.neighbour_block == b)
      p.neighbour_face = turned(p.neighbour_face);
    t.add_patch(p);
  }
  out.blocks[static_cast<std::size_t>(b)] = t;
  for (std::size_t o = 0; o < out.blocks.size(); ++o) {
    if (static_cast<int>(o) == b) continue;
    for (auto& p : out.blocks[o].patches()) {
      if (p.kind == grid::BoundaryKind::Interface && p.neighbour_block == b)
        p.neighbour_face = turned(p.neighbour_face);
    }
  }
  return out;
}

}  // namespace carena::flow::test
