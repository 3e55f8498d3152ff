#include "flow/boundary.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace carena::flow {

namespace {
int priority(grid::BoundaryKind k) {
  switch (k) {
    case grid::BoundaryKind::Wall: return 5;
    case grid::BoundaryKind::Inflow: return 4;
    case grid::BoundaryKind::FarField: return 3;
    case grid::BoundaryKind::Symmetry: return 2;
    case grid::BoundaryKind::Outflow: return 1;
    default: return 0;
  }
}
}  // namespace

PressureCondition default_pressure_condition(grid::BoundaryKind kind) {
  return kind == grid::BoundaryKind::FarField ? PressureCondition::Freestream
                                              : PressureCondition::Neumann;
}

namespace {
std::string point_text(const Layout& lay, const Ijk& p) {
  return "block '" + lay.block_name(p.block) + "' point (" + std::to_string(p[0]) + ", " +
         std::to_string(p[1]) + ", " + std::to_string(p[2]) + ")";
}
}  // namespace

BoundaryMap::BoundaryMap(
    const grid::Block& block, const Geometry& geometry, std::vector<BoundaryCondition> conditions,
    const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& grid_velocity)
    : BoundaryMap(grid::single_block_grid(block), geometry, std::move(conditions), grid_velocity) {}

namespace {
/// The stored index of every point of a patch on layout block blk (none where the patch's face
/// direction is periodic).
template <class F>
void for_each_patch_point(const Layout& lay, int blk, const grid::Patch& patch, F&& f) {
  const int d = grid::face_direction(patch.face);
  if (lay.periodic(blk, d)) return;
  const int t1 = (d + 1) % 3 < (d + 2) % 3 ? (d + 1) % 3 : (d + 2) % 3;
  const int t2 = 3 - d - t1;
  const int e1 = patch.end[0] < 0 ? lay.n(blk, t1) : std::min(patch.end[0], lay.n(blk, t1));
  const int e2 = patch.end[1] < 0 ? lay.n(blk, t2) : std::min(patch.end[1], lay.n(blk, t2));
  for (int b = patch.begin[1]; b < e2; ++b) {
    for (int a = patch.begin[0]; a < e1; ++a) {
      std::array<int, 3> p{};
      p[static_cast<std::size_t>(d)] = grid::face_is_max(patch.face) ? lay.n(blk, d) - 1 : 0;
      p[static_cast<std::size_t>(t1)] = a;
      p[static_cast<std::size_t>(t2)] = b;
      f(lay.index(blk, p[0], p[1], p[2]));
    }
  }
}
}  // namespace

BoundaryMap::BoundaryMap(
    const grid::Grid& grid, const Geometry& geometry, std::vector<BoundaryCondition> conditions,
    const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& grid_velocity)
    : conditions_(std::move(conditions)) {
  const Layout& lay = geometry.layout();
  point_of_.assign(lay.size(), -1);
  std::vector<int> best(lay.size(), -1);
  // Points of overset outer boundaries: receptors (forced, whatever the assembly finds), which
  // take no condition, also where another patch's face meets them (an outflow edge).
  std::vector<char> overset_face(lay.size(), 0);
  for (int blk = 0; blk < lay.blocks(); ++blk) {
    const grid::Block& block = grid.blocks[static_cast<std::size_t>(lay.grid_block(blk))];
    for (const auto& patch : block.patches()) {
      if (patch.kind != grid::BoundaryKind::Overset) continue;
      for_each_patch_point(lay, blk, patch, [&](std::size_t q) { overset_face[q] = 1; });
    }
  }
  for (int blk = 0; blk < lay.blocks(); ++blk) {
    const grid::Block& block = grid.blocks[static_cast<std::size_t>(lay.grid_block(blk))];
    for (const auto& patch : block.patches()) {
      if (patch.kind == grid::BoundaryKind::Periodic || patch.kind == grid::BoundaryKind::Interface)
        continue;
      if (patch.kind == grid::BoundaryKind::Overset) continue;
      int cond = -1;
      for (std::size_t c = 0; c < conditions_.size(); ++c) {
        if (conditions_[c].patch == patch.name) cond = static_cast<int>(c);
      }
      if (cond < 0) {
        throw Error("block '" + block.name() + "': patch '" + patch.name + "' on face " +
                    grid::to_string(patch.face) + " has no flow boundary condition");
      }
      const auto& bc = conditions_[static_cast<std::size_t>(cond)];
      const int d = grid::face_direction(patch.face);
      const bool hi = grid::face_is_max(patch.face);
      for_each_patch_point(lay, blk, patch, [&](std::size_t q) {
        if (!lay.owned(q)) return;         // another block's point: its owner's condition holds
        if (overset_face[q] != 0) return;  // a receptor
        const int pr = priority(bc.kind);
        if (pr <= best[q]) return;
        best[q] = pr;
        BoundaryPoint bp;
        bp.node = q;
        bp.condition = cond;
        bp.direction = d;
        bp.inward = hi ? -1 : 1;
        Eigen::Vector3d nrm(geometry.b(d, 0)[q], geometry.b(d, 1)[q], geometry.b(d, 2)[q]);
        bp.normal = -static_cast<double>(bp.inward) * nrm.normalized();
        if (bc.kind == grid::BoundaryKind::Outflow) {
          bp.extrapolated = true;
        } else if (bc.kind == grid::BoundaryKind::FarField) {
          Eigen::Vector3d u_inf =
              bc.velocity ? bc.velocity(geometry.point(q), 0.0) : Eigen::Vector3d::Zero();
          if (grid_velocity) u_inf -= grid_velocity(geometry.point(q));
          bp.extrapolated = !(u_inf.dot(bp.normal) < 0.0);
        }
        bp.pressure = bc.pressure_condition;
        if (bp.pressure == PressureCondition::Freestream)
          bp.pressure = bp.extrapolated ? PressureCondition::Dirichlet : PressureCondition::Neumann;
        if (point_of_[q] >= 0) {
          points_[static_cast<std::size_t>(point_of_[q])] = bp;
        } else {
          point_of_[q] = static_cast<long>(points_.size());
          points_.push_back(bp);
        }
      });
    }
  }
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (!lay.owned(q)) continue;
    const auto p = lay.ijk(q);
    if (lay.on_boundary(p) && point_of_[q] < 0 && overset_face[q] == 0) {
      throw Error(point_text(lay, p) + ": a boundary point on no patch with a flow condition");
    }
  }
  if (lay.has_copies()) {
    // A copy next to an interior point stands for its owner, which must be interior too: the
    // face between them is then an interior face.
    // (owners on this rank; a copy of another rank's point is not checked)
    std::vector<std::size_t> owner(lay.unknowns(), 0);
    for (std::size_t q = 0; q < lay.size(); ++q) {
      if (lay.owned(q)) owner[static_cast<std::size_t>(lay.unknown(q) - lay.first_unknown())] = q;
    }
    for (std::size_t q = 0; q < lay.size(); ++q) {
      if (!lay.owned(q) || point_of_[q] >= 0) continue;
      const auto p = lay.ijk(q);
      for (int d = 0; d < 3; ++d) {
        for (int s = -1; s <= 1; s += 2) {
          const long m = lay.neighbour(p, d, s);
          if (m < 0 || lay.owned(static_cast<std::size_t>(m))) continue;
          const long u = lay.unknown(static_cast<std::size_t>(m)) - lay.first_unknown();
          if (u < 0 || u >= static_cast<long>(lay.unknowns())) continue;
          const std::size_t o = owner[static_cast<std::size_t>(u)];
          if (point_of_[o] < 0) continue;
          throw Error(point_text(lay, p) +
                      ": an interior point whose neighbour across an interface is the boundary "
                      "point " +
                      point_text(lay, lay.ijk(o)) +
                      " (an interface that ends inside a face is not supported)");
        }
      }
    }
  }
  for (const auto& bp : points_) {
    const auto& bc = conditions_[static_cast<std::size_t>(bp.condition)];
    if (bc.kind == grid::BoundaryKind::Symmetry && bp.normal.cwiseAbs().maxCoeff() < 0.999) {
      throw Error("symmetry patch '" + bc.patch +
                  "' is not normal to a coordinate axis (only such planes are supported)");
    }
  }
}

std::array<double, 2> velocity_response(const BoundaryCondition& bc, const BoundaryPoint& bp,
                                        const Geometry& geometry, double g0_over_dt) {
  if (!bp.extrapolated) return {0.0, 0.0};
  const Layout& lay = geometry.layout();
  const bool three = lay.neighbour(lay.ijk(bp.node), bp.direction, 2 * bp.inward) >= 0;
  if (bc.kind == grid::BoundaryKind::Outflow && bc.convective) {
    const auto n1 =
        static_cast<std::size_t>(lay.neighbour(lay.ijk(bp.node), bp.direction, bp.inward));
    const double c = bc.convective_speed / (geometry.point(n1) - geometry.point(bp.node)).norm();
    if (!three) return {c / (g0_over_dt + c), 0.0};
    const double d = g0_over_dt + 1.5 * c;
    return {2.0 * c / d, -0.5 * c / d};
  }
  return extrapolation_weights(bc, bp, geometry);
}

std::array<double, 2> extrapolation_weights(const BoundaryCondition& bc, const BoundaryPoint& bp,
                                            const Geometry& geometry) {
  if (!bp.extrapolated) return {0.0, 0.0};
  const Layout& lay = geometry.layout();
  if (lay.neighbour(lay.ijk(bp.node), bp.direction, 2 * bp.inward) < 0) return {1.0, 0.0};
  if (bc.kind == grid::BoundaryKind::Outflow) return {2.0, -1.0};
  return {4.0 / 3.0, -1.0 / 3.0};
}

bool BoundaryMap::pressure_fixed() const {
  for (const auto& bp : points_) {
    if (bp.pressure == PressureCondition::Dirichlet) {
      return true;
    }
  }
  return false;
}

}  // namespace carena::flow
