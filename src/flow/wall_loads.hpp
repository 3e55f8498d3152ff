// Pressure and viscous forces and moments on the wall patches of a flow solution, through
// carena::forces::integrate: at every node of a patch the pressure rho p and the viscous stress
// tau = rho nu (grad u + grad u^T), the velocity gradient from the metrics,
// d u_c / d x_i = sum_j (b^j_i / J) D_j u_c, with the solver's differences D_j (second-order
// one-sided in the wall-normal direction, central along the wall, wrapped across periodic seams).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "flow/flow_solver.hpp"
#include "forces/surface_loads.hpp"
#include "grid/block.hpp"

namespace carena::flow {

struct WallLoadsSpec {
  std::vector<std::string> patches;  ///< wall patch names; empty: every wall patch
  /// Moment reference point, where it is when the block is as built: on a moving grid it moves
  /// with the grid (a body-fixed point), for a wall on a frame with the body the frame hangs on.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double rho = 1.0;  ///< density (p and nu are kinematic)
  /// The centre is given where it is now (a body's rotation centre whose walls sit on blocks of
  /// several motions, a rudder's on a hull), instead of moving with each wall's block.
  bool centre_is_current = false;
};

/// Loads on the body (force of the fluid on the walls), summed over the chosen patches. Throws
/// carena::Error naming a patch that does not exist or is not a wall.
forces::Loads wall_loads(const FlowSolver& solver, const grid::Block& block,
                         const WallLoadsSpec& spec);
/// Every block of the solver's grid (each block's patches integrate their own cells; sub-blocks
/// of a split wall share their edge points, so every cell counts once). Collective over the
/// ranks of a distributed solver: every rank gets the total.
forces::Loads wall_loads(const FlowSolver& solver, const grid::Grid& grid,
                         const WallLoadsSpec& spec);

/// The surface distribution at one wall point: position, pressure and the wall shear stress
/// (the tangential part of the viscous traction of the fluid on the wall).
struct WallSample {
  std::string patch;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double p = 0.0;                                   ///< rho p [Pa]
  Eigen::Vector3d shear = Eigen::Vector3d::Zero();  ///< [Pa]
};

/// The samples along each chosen wall patch's first grid line: its points in the first
/// tangential direction at the first index of the second (the span's first plane of a
/// one-cell-thick grid), in index order. Collective: every rank gets every patch's samples,
/// in the order of the grid's blocks.
std::vector<WallSample> wall_samples(const FlowSolver& solver, const grid::Grid& grid,
                                     const WallLoadsSpec& spec);

}  // namespace carena::flow
