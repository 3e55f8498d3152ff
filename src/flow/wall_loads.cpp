#include "flow/wall_loads.hpp"

#include <algorithm>
#include <array>

#include "core/error.hpp"

namespace carena::flow {

forces::Loads wall_loads(const FlowSolver& solver, const grid::Block& block,
                         const WallLoadsSpec& spec) {
  return wall_loads(solver, grid::single_block_grid(block), spec);
}

forces::Loads wall_loads(const FlowSolver& solver, const grid::Grid& grid,
                         const WallLoadsSpec& spec) {
  for (const std::string& name : spec.patches) {
    bool found = false;
    for (const auto& block : grid.blocks) {
      const auto& ps = block.patches();
      const auto it =
          std::find_if(ps.begin(), ps.end(), [&](const grid::Patch& p) { return p.name == name; });
      if (it == ps.end()) continue;
      found = true;
      if (it->kind != grid::BoundaryKind::Wall)
        throw Error("forces: patch '" + name + "' of block '" + block.name() + "' is a " +
                    grid::to_string(it->kind) + " patch, not a wall");
    }
    if (!found) {
      throw Error("forces: " +
                  (grid.blocks.size() == 1 ? "block '" + grid.blocks[0].name() + "' has"
                                           : std::string("no block has")) +
                  " no patch '" + name + "'");
    }
  }
  const Geometry& geo = solver.geometry();
  const Layout& lay = geo.layout();
  const auto& u = solver.velocity();
  const auto& p = solver.pressure();
  // D_j u_c at every stored point.
  std::array<std::array<std::vector<double>, 3>, 3> du;
  for (int c = 0; c < 3; ++c)
    for (int j = 0; j < 3; ++j)
      du[static_cast<std::size_t>(c)][static_cast<std::size_t>(j)] =
          geo.difference(u[static_cast<std::size_t>(c)], j);
  const double nu = solver.settings().nu;

  forces::Loads total;
  for (int blk = 0; blk < lay.blocks(); ++blk) {
    const grid::Block& block = grid.blocks[static_cast<std::size_t>(lay.grid_block(blk))];
    for (const grid::Patch& patch : block.patches()) {
      if (patch.kind != grid::BoundaryKind::Wall) continue;
      if (!spec.patches.empty() &&
          std::find(spec.patches.begin(), spec.patches.end(), patch.name) == spec.patches.end())
        continue;
      const int d = grid::face_direction(patch.face);
      const bool max_face = grid::face_is_max(patch.face);
      const int t1 = d == 0 ? 1 : 0, t2 = d == 2 ? 1 : 2;
      const int b1 = patch.begin[0], b2 = patch.begin[1];
      // Patch ranges count points; the cells integrated are those between a patch's own points,
      // so a face split into adjacent wall patches should share the boundary point.
      const int e1 = patch.end[0] < 0 ? block.dim(t1) : std::min(patch.end[0], block.dim(t1));
      const int e2 = patch.end[1] < 0 ? block.dim(t2) : std::min(patch.end[1], block.dim(t2));
      forces::SurfaceNodes s;
      s.nu = e1 - b1;
      s.nv = e2 - b2;
      if (s.nu < 2 || s.nv < 2) continue;  // a line or a point carries no area
      for (int v = b2; v < e2; ++v) {
        for (int w = b1; w < e1; ++w) {
          std::array<int, 3> ijk{};
          ijk[static_cast<std::size_t>(d)] = max_face ? block.dim(d) - 1 : 0;
          ijk[static_cast<std::size_t>(t1)] = w;
          ijk[static_cast<std::size_t>(t2)] = v;
          s.x.push_back(solver.moved(block.point(ijk[0], ijk[1], ijk[2])));
          // The stored point (periodic planes map back to plane 0).
          const auto q = lay.stored(blk, ijk);
          s.p.push_back(spec.rho * p[q]);
          Eigen::Matrix3d grad;  // grad(c, i) = d u_c / d x_i
          for (int c = 0; c < 3; ++c)
            for (int i = 0; i < 3; ++i) {
              double g = 0.0;
              for (int j = 0; j < 3; ++j)
                g += geo.b(j, i)[q] *
                     du[static_cast<std::size_t>(c)][static_cast<std::size_t>(j)][q];
              grad(c, i) = g / geo.jacobian()[q];
            }
          s.tau.push_back(spec.rho * nu * (grad + grad.transpose()));
        }
      }
      // x_t1 x x_t2 is +J grad(xi^d) for d = 0, 2 and -J grad(xi^d) for d = 1 (J > 0: Geometry
      // rejects other grids); the fluid lies toward increasing xi^d on a min face.
      const double into_fluid = (max_face ? -1.0 : 1.0) * (d == 1 ? -1.0 : 1.0);
      total += forces::integrate(s, into_fluid > 0 ? 1 : -1, solver.moved(spec.centre));
    }
  }
  // Over the ranks (collective): each holds its own blocks' walls.
  for (Eigen::Vector3d* v :
       {&total.pressure_force, &total.viscous_force, &total.pressure_moment, &total.viscous_moment})
    for (int c = 0; c < 3; ++c) (*v)[c] = lay.sum((*v)[c]);
  total.area = lay.sum(total.area);
  return total;
}

}  // namespace carena::flow
