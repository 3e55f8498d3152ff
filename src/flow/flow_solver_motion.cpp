// The motions of FlowSolver's blocks (docs/overset.md, "Bodies moved by the flow" and "Frames
// on bodies"): which motion moves each block, the checks on what they carry, and the grid
// placed where they have it at a time, with its velocity.
#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/error.hpp"
#include "flow/flow_solver.hpp"

namespace carena::flow {

void FlowSolver::set_motions(std::size_t grid_blocks) {
  const auto n = static_cast<int>(grid_blocks);
  motions_.assign(1, settings_.motion);
  block_motion_.assign(grid_blocks, -1);
  const auto check = [n](int b) {
    if (b < 0 || b >= n)
      throw Error(fmt::format("flow: moving block {} is not a block of the grid", b));
  };
  if (settings_.motion.moving()) {
    if (settings_.moving_blocks.empty()) block_motion_.assign(grid_blocks, 0);
    for (const int b : settings_.moving_blocks) {
      check(b);
      block_motion_[static_cast<std::size_t>(b)] = 0;
    }
  }
  for (const FlowSettings::BlockMotion& more : settings_.more_motions) {
    if (settings_.motion.moving() && settings_.moving_blocks.empty()) {
      throw Error(
          "flow: [flow.motion] moves every block, so no other motion can move some of them "
          "(name its blocks in [flow.motion] blocks)");
    }
    motions_.push_back(more.motion);
    const int k = static_cast<int>(motions_.size()) - 1;
    for (const int b : more.blocks) {
      check(b);
      if (block_motion_[static_cast<std::size_t>(b)] >= 0)
        throw Error(fmt::format("flow: grid block {} is moved by two motions", b));
      if (more.motion.moving()) block_motion_[static_cast<std::size_t>(b)] = k;
    }
  }
}

void FlowSolver::place_grid(double t) {
  if (xdot_[0].empty()) return;
  const std::size_t n = geo_.layout().size();
  std::vector<RigidPose> poses;
  for (std::size_t k = 0; k < motions_.size(); ++k) {
    const GridMotion& m = motions_[k];
    poses.push_back(m.moving() ? m.pose(t) : RigidPose{});
    if (!m.moving()) continue;
    // the whole grid with this motion, or this motion's points
    geo_.place(poses[k].rotation, m.centre, poses[k].origin,
               moving_.empty() ? nullptr : &motion_points_[k]);
  }
  const Layout& lay = geo_.layout();
  for (std::size_t q = 0; q < n; ++q) {
    const int k = motion_of(lay.grid_block(lay.ijk(q).block));
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    if (k >= 0) {
      const RigidPose& p = poses[static_cast<std::size_t>(k)];
      v = p.velocity + p.angular_velocity.cross(geo_.point(q) - p.origin);
    }
    for (std::size_t c = 0; c < 3; ++c) xdot_[c][q] = v[static_cast<int>(c)];
  }
}

void FlowSolver::check_motions(bool whole_grid) {
  for (std::size_t k = 0; k < motions_.size(); ++k) {
    const GridMotion& m = motions_[k];
    const auto moved_by = [&](int gb) { return motion_of(gb) == static_cast<int>(k); };
    if (m.driver && whole_grid) {
      // A computed motion of the grid as a whole: its far fields would need classifying
      // again every step as the velocity changes.
      for (const auto& bc : bcs_.conditions()) {
        if (bc.kind == grid::BoundaryKind::FarField) {
          throw Error(
              "flow: a computed motion (a body moved by the flow, or a frame) carries "
              "every block, far field '" +
              bc.patch +
              "' included, whose inflow and outflow parts would change with its "
              "velocity; give it its own overset grid inside a resting background");
        }
      }
    }
    // A symmetry plane carried by a motion that may rotate would turn with it (the first
    // prescribed motion is checked for the whole grid below).
    if (has_symmetry_ && (k > 0 || m.driver)) {
      for (const BoundaryPoint& bp : bcs_.points()) {
        const auto& bc = bcs_.conditions()[static_cast<std::size_t>(bp.condition)];
        if (bc.kind == grid::BoundaryKind::Symmetry && !m.keeps_normal(bp.normal) &&
            moved_by(geo_.layout().grid_block(geo_.layout().ijk(bp.node).block))) {
          throw Error("flow: symmetry plane '" + bc.patch +
                      "' moves with a motion that may rotate, and would turn with it (symmetry "
                      "planes must stay normal to a coordinate axis)");
        }
      }
    }
  }
}

}  // namespace carena::flow
