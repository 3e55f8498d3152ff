// The cylinder of the overset flow tests: a one-cell-thick O-grid around a circle inside a
// Cartesian background, its conditions, and the settings that tow it through fluid at rest
// (tests/flow/test_overset_flow.cpp, tests/parallel/test_mpi_flow.cpp).
#pragma once

#include <string>
#include <vector>

#include "../overset/grids.hpp"
#include "flow/flow_solver.hpp"
#include "grid/block.hpp"

namespace carena::flow::test {

/// A one-cell-thick O-grid around the origin (k faces and the seam periodic), from r0 to r1,
/// its inner face `inner` (named `inner_name`), its outer face overset.
inline grid::Block thin_ogrid(const std::string& name, double r0, double r1, int ni, int nj,
                              double ratio, grid::BoundaryKind inner,
                              const std::string& inner_name) {
  grid::Block b = overset::testing::ogrid_block(name, 0, 0, r0, r1, ni, nj, 0, 0.1, 2, ratio);
  b.patches().clear();
  b.set_face(grid::Face::KMin, grid::BoundaryKind::Periodic, "thin");
  b.set_face(grid::Face::KMax, grid::BoundaryKind::Periodic, "thin");
  b.set_face(grid::Face::IMin, grid::BoundaryKind::Periodic, "seam");
  b.set_face(grid::Face::IMax, grid::BoundaryKind::Periodic, "seam");
  b.set_face(grid::Face::JMin, inner, inner_name);
  b.set_face(grid::Face::JMax, grid::BoundaryKind::Overset, "overset");
  return b;
}

/// A cylinder O-grid (r 0.5 to 1.5) in a Cartesian background, both one cell thick (their k
/// faces periodic, as the flow job makes them).
inline grid::Grid cylinder_in_background() {
  grid::Grid g;
  g.blocks.push_back(overset::testing::box_block("background", -4, 4, 41, -4, 4, 41, 0, 0.1, 2));
  grid::Block& bg = g.blocks.back();
  bg.patches().clear();
  bg.set_face(grid::Face::KMin, grid::BoundaryKind::Periodic, "thin");
  bg.set_face(grid::Face::KMax, grid::BoundaryKind::Periodic, "thin");
  for (auto f : {grid::Face::IMin, grid::Face::IMax, grid::Face::JMin, grid::Face::JMax})
    bg.set_face(f, grid::BoundaryKind::FarField, "farfield");
  g.blocks.push_back(
      thin_ogrid("cylinder", 0.5, 1.5, 49, 17, 1.1, grid::BoundaryKind::Wall, "wall"));
  return g;
}

/// The cylinder's wall and the background's far field (cylinder_in_background's patches).
inline std::vector<BoundaryCondition> cylinder_conditions() {
  BoundaryCondition wall;
  wall.patch = "wall";
  wall.kind = grid::BoundaryKind::Wall;
  BoundaryCondition far;
  far.patch = "farfield";
  far.kind = grid::BoundaryKind::FarField;
  return {wall, far};
}

/// The O-grid of cylinder_in_background towed at 1 m/s in -x through fluid at rest (Re 100).
inline FlowSettings towed_settings(int max_outer) {
  FlowSettings s;
  s.nu = 0.01;
  s.dt = 0.1;
  s.max_outer = max_outer;
  s.overset.priority = {0, 1};
  s.motion.velocity = {-1.0, 0.0, 0.0};
  s.moving_blocks = {1};
  return s;
}

/// The cylinder covered twice (WallLoadsCountABodyCoveredByTwoGridsOnce): cylinder_in_background
/// and a second O-grid of 37 points around the same wall ("second wall", r 0.5 to 1.3), its
/// conditions, and settings that rank the second above the first (priorities 0, 1, 2) in one
/// group.
struct CoveredTwice {
  grid::Grid grid;
  std::vector<BoundaryCondition> conditions;
  FlowSettings settings;
};
inline CoveredTwice cylinder_covered_twice() {
  CoveredTwice c;
  c.grid = cylinder_in_background();
  c.grid.blocks.push_back(
      thin_ogrid("second", 0.5, 1.3, 37, 13, 1.1, grid::BoundaryKind::Wall, "second wall"));
  c.conditions = cylinder_conditions();
  c.conditions.push_back(c.conditions[0]);
  c.conditions.back().patch = "second wall";
  c.settings.nu = 0.01;
  c.settings.overset.priority = {0, 1, 2};
  c.settings.overset.group = {0, 1, 1};
  return c;
}

}  // namespace carena::flow::test
