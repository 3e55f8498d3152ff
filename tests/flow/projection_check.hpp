// One pressure correction without outer iterations, checked against what it must leave: used on
// one process (test_solver_unit.cpp) and over MPI ranks (tests/parallel/test_mpi_flow.cpp).
#pragma once

#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "flow/boundary.hpp"
#include "flow/geometry.hpp"
#include "flow/layout.hpp"
#include "flow/projection.hpp"
#include "grid/block.hpp"
#include "mms_solution.hpp"

namespace carena::flow::test {

/// The skewed cube of n^3 points with its i-max face a second patch "p" (the rest "mms").
inline grid::Block skewed_cube_with_outlet(int n) {
  grid::Block b = skewed_cube(n);
  std::erase_if(b.patches(), [](const grid::Patch& x) { return x.face == grid::Face::IMax; });
  b.set_face(grid::Face::IMax, grid::BoundaryKind::Inflow, "p");
  return b;
}

/// The manufactured velocity imposed on "mms" (the exact n . grad p there: Neumann) and, with
/// `dirichlet_outlet`, the velocity and the exact pressure on "p"; without it "p" is as "mms".
inline std::vector<BoundaryCondition> projection_conditions(const Manufactured& m,
                                                            bool dirichlet_outlet) {
  BoundaryCondition mms;
  mms.patch = "mms";
  mms.kind = grid::BoundaryKind::Inflow;
  mms.velocity = [m](const Eigen::Vector3d& x, double t) { return m.velocity(x, t); };
  BoundaryCondition p = mms;
  p.patch = "p";
  if (dirichlet_outlet) {
    p.pressure = [m](const Eigen::Vector3d& x, double t) { return m.pressure(x, t); };
    p.pressure_condition = PressureCondition::Dirichlet;
  }
  return {mms, p};
}

/// How far one pressure correction of m's velocity at t = 0.3 (p = 0 before) solved with the
/// boundary points' rows taken out of the p' system (Projection::eliminate_boundary_rows) lands
/// from the one solved with them in: the largest difference in velocity and in p over every
/// rank's owned points, relative to the largest change the correction makes (velocity, p).
/// Linear solves to 1e-13.
inline std::array<double, 2> eliminated_against_full_system(const Geometry& geo,
                                                            const BoundaryMap& bcs) {
  const Manufactured m;
  const Layout& lay = geo.layout();
  const double t = 0.3, a = 0.01;
  LinearSolverSettings ls;
  ls.rtol = 1e-13;
  std::array<std::vector<double>, 3> u0;
  for (auto& c : u0) c.resize(lay.size());
  for (std::size_t q = 0; q < lay.size(); ++q) {
    const Eigen::Vector3d v = m.velocity(geo.point(q), t);
    for (std::size_t c = 0; c < 3; ++c) u0[c][q] = v[static_cast<int>(c)];
  }
  std::array<std::array<std::vector<double>, 3>, 2> u{u0, u0};
  std::array<std::vector<double>, 2> p;
  for (int full = 0; full < 2; ++full) {
    const auto k = static_cast<std::size_t>(full);
    p[k].assign(lay.size(), 0.0);
    Projection proj(geo, bcs, ls, false, full == 1);
    proj.project(u[k], p[k], a, t, 1.5 / a);
  }
  std::array<double, 4> d{0.0, 0.0, 0.0, 0.0};  // differences, changes: velocity, p
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (!lay.owned(q)) continue;
    for (std::size_t c = 0; c < 3; ++c) {
      d[0] = std::max(d[0], std::abs(u[0][c][q] - u[1][c][q]));
      d[2] = std::max(d[2], std::abs(u[1][c][q] - u0[c][q]));
    }
    d[1] = std::max(d[1], std::abs(p[0][q] - p[1][q]));
    d[3] = std::max(d[3], std::abs(p[1][q]));
  }
  MPI_Allreduce(MPI_IN_PLACE, d.data(), 4, MPI_DOUBLE, MPI_MAX, lay.comm());
  return {d[0] / d[2], d[1] / d[3]};
}

}  // namespace carena::flow::test
