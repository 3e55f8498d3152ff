#include "turbulence/wall_distance.hpp"

#include <mpi.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "overset/triangle_tree.hpp"

namespace carena::turbulence {

namespace {
std::size_t uz(long v) {
  return static_cast<std::size_t>(v);
}
}  // namespace

WallDistance::WallDistance(const flow::Geometry& geometry, const flow::BoundaryMap& boundaries)
    : geo_(geometry), bcs_(boundaries) {
  const flow::Layout& lay = geo_.layout();
  wall_.assign(lay.size(), 0.0);
  for (const auto& bp : bcs_.points()) {
    if (bcs_.conditions()[static_cast<std::size_t>(bp.condition)].kind == grid::BoundaryKind::Wall)
      wall_[bp.node] = 1.0;
  }
  lay.exchange(wall_);  // copies of other blocks' and ranks' wall points
  update();
}

std::vector<double> WallDistance::local_triangles(std::string& problem) const {
  const flow::Layout& lay = geo_.layout();
  std::vector<double> out;
  const auto put = [&out](const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c) {
    for (const Eigen::Vector3d* v : {&a, &b, &c}) out.insert(out.end(), {v->x(), v->y(), v->z()});
  };
  for (std::size_t q = 0; q < lay.size(); ++q) {
    // each wall quad once: from the rank and block that own its first corner
    if (!lay.owned(q) || !lay.real(q) || wall_[q] == 0.0) continue;
    const flow::Ijk p = lay.ijk(q);
    for (int d = 0; d < 3; ++d) {
      if (lay.flat(p.block, d)) continue;
      // on a face of the block with nothing stored beyond it
      const bool low = p[static_cast<std::size_t>(d)] == 0 && lay.neighbour(p, d, -1) < 0;
      const bool high =
          p[static_cast<std::size_t>(d)] == lay.n(p.block, d) - 1 && lay.neighbour(p, d, 1) < 0;
      if (!low && !high) continue;
      const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
      // a corner one step along t1 and/or t2; crossing a periodic seam (a flat direction's
      // step always crosses it) adds the period's translation, where the grid is now
      const auto corner = [&](int s1, int s2, Eigen::Vector3d& x) {
        std::array<int, 3> off{0, 0, 0};
        Eigen::Vector3d shift = Eigen::Vector3d::Zero();
        for (const auto& [t, s] : {std::pair{t1, s1}, std::pair{t2, s2}}) {
          if (s == 0) continue;
          off[static_cast<std::size_t>(t)] = s;
          if (!lay.periodic(p.block, t) || p[static_cast<std::size_t>(t)] + s < lay.n(p.block, t))
            continue;
          shift += geo_.rotation() * lay.period(p.block, t);
          if (lay.flat(p.block, t) && !(lay.period(p.block, t).norm() > 0.0) && problem.empty()) {
            problem = "wall distance: block '" + lay.block_name(p.block) +
                      "' has a flat direction without a translation (a wedge); the wall "
                      "distance needs the wall's extent across it";
          }
        }
        const long c = lay.offset(p, off);
        if (c < 0 || wall_[uz(c)] == 0.0) return false;
        x = geo_.point(uz(c)) + shift;
        return true;
      };
      Eigen::Vector3d a = geo_.point(q), b, c, e;
      if (!corner(1, 0, b) || !corner(0, 1, c) || !corner(1, 1, e)) continue;
      put(a, b, e);
      put(a, e, c);
    }
  }
  return out;
}

void WallDistance::update() {
  const flow::Layout& lay = geo_.layout();
  std::string problem;
  std::vector<double> all = local_triangles(problem);
  // every rank throws, so that none waits in the gathers below
  if (lay.max(problem.empty() ? 0.0 : 1.0) > 0.0) {
    throw Error(problem.empty() ? "wall distance: a block of another rank has a flat direction "
                                  "without a translation (a wedge)"
                                : problem);
  }
  if (lay.ranks() > 1) {  // every rank's triangles on every rank
    const std::vector<double> mine = std::move(all);
    const int n = static_cast<int>(mine.size());
    std::vector<int> counts(static_cast<std::size_t>(lay.ranks())), at(counts.size(), 0);
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, lay.comm());
    int total = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) {
      at[r] = total;
      total += counts[r];
    }
    all.assign(static_cast<std::size_t>(total), 0.0);
    MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), at.data(), MPI_DOUBLE,
                   lay.comm());
  }
  triangles_ = all.size() / 9;
  distance_.assign(lay.size(), std::numeric_limits<double>::infinity());
  if (triangles_ == 0) return;
  std::vector<Eigen::Vector3d> vertices(3 * triangles_);
  std::vector<std::array<int, 3>> tris(triangles_);
  for (std::size_t v = 0; v < vertices.size(); ++v)
    vertices[v] = Eigen::Vector3d(all[3 * v], all[3 * v + 1], all[3 * v + 2]);
  for (std::size_t t = 0; t < triangles_; ++t) {
    const int v0 = static_cast<int>(3 * t);
    tris[t] = {v0, v0 + 1, v0 + 2};
  }
  const overset::TriangleTree tree(std::move(vertices), std::move(tris));
  for (std::size_t q = 0; q < lay.size(); ++q) {
    if (lay.empty(q)) continue;
    distance_[q] = std::sqrt(tree.closest(geo_.point(q)).dist2);
  }
}

}  // namespace carena::turbulence
