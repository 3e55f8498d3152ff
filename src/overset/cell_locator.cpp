#include "overset/cell_locator.hpp"

#include <algorithm>
#include <cmath>

#include "overset/trilinear.hpp"

namespace carena::overset {

namespace {
Eigen::Vector3d centre(const CellPoints& x) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : x) c += p;
  return c / 8.0;
}
}  // namespace

std::array<bool, 3> seams(const BlockView& block, const Eigen::AlignedBox3d& bounds) {
  // An O-grid's first and last planes in i at the same points: their cells are neighbours
  // across the seam.
  const std::array<int, 3> nc{block.dims[0] - 1, block.dims[1] - 1, block.dims[2] - 1};
  const double same = 1e-12 * bounds.diagonal().norm();
  std::array<bool, 3> seam{false, false, false};
  for (std::size_t d = 0; d < 3; ++d) {
    if (nc[d] < 2) continue;
    bool coincide = true;
    const std::size_t ta = d == 0 ? 1 : 0, tb = d == 2 ? 1 : 2;
    for (int b = 0; b < block.dims[tb] && coincide; ++b) {
      for (int a = 0; a < block.dims[ta] && coincide; ++a) {
        std::array<int, 3> lo{}, hi{};
        lo[d] = 0;
        hi[d] = nc[d];
        lo[ta] = hi[ta] = a;
        lo[tb] = hi[tb] = b;
        coincide = (block.point(block.index(lo[0], lo[1], lo[2])) -
                    block.point(block.index(hi[0], hi[1], hi[2])))
                       .norm() <= same;
      }
    }
    seam[d] = coincide;
  }
  return seam;
}

CellLocator::CellLocator(const BlockView& block, int stride) : block_(block) {
  const std::size_t n = block_.size();
  for (std::size_t p = 0; p < n; ++p) bounds_.extend(block_.point(p));
  const double pad = 1e-10 * bounds_.diagonal().norm();
  bounds_.min().array() -= pad;
  bounds_.max().array() += pad;
  const std::array<int, 3> nc{block_.dims[0] - 1, block_.dims[1] - 1, block_.dims[2] - 1};
  seam_ = seams(block_, bounds_);
  std::array<int, 3> s{};
  for (std::size_t d = 0; d < 3; ++d) s[d] = std::max(1, std::min(stride, nc[d] / 2));
  // Seed centres, then the rejection radius: a point inside cell c lies within the cell's
  // circumradius of its centre, and that centre lies within |centre(c) - centre(seed(c))| of
  // the seed that represents c.
  std::vector<Eigen::Vector3d> centres;
  for (int k = 0; k < nc[2]; k += s[2]) {
    for (int j = 0; j < nc[1]; j += s[1]) {
      for (int i = 0; i < nc[0]; i += s[0]) {
        const std::size_t c = block_.cell_index(i, j, k);
        seed_cells_.push_back(static_cast<std::int64_t>(c));
        centres.push_back(centre(block_.cell_points(c)));
      }
    }
  }
  for (int k = 0; k < nc[2]; ++k) {
    for (int j = 0; j < nc[1]; ++j) {
      for (int i = 0; i < nc[0]; ++i) {
        const auto x = block_.cell_points(block_.cell_index(i, j, k));
        const Eigen::Vector3d c = centre(x);
        double r = 0.0;
        for (const auto& q : x) r = std::max(r, (q - c).norm());
        const Eigen::Vector3d cs =
            centre(block_.cell_points(block_.cell_index(i - i % s[0], j - j % s[1], k - k % s[2])));
        reject_radius_ = std::max(reject_radius_, r + (c - cs).norm());
      }
    }
  }
  seeds_ = std::make_unique<PointTree>(std::move(centres));
}

bool CellLocator::walk(const Eigen::Vector3d& p, std::int64_t start, CellHit& hit) const {
  return walk_to_cell(block_, seam_, p, start, hit);
}

bool walk_to_cell(const BlockView& block, const std::array<bool, 3>& seam, const Eigen::Vector3d& p,
                  std::int64_t start, CellHit& hit) {
  const std::array<int, 3> nc{block.dims[0] - 1, block.dims[1] - 1, block.dims[2] - 1};
  std::array<int, 3> c = block.cell_ijk(static_cast<std::size_t>(start));
  const int max_steps = 24 + 2 * (nc[0] + nc[1] + nc[2]) / 8;
  std::int64_t previous = -1;
  for (int step = 0; step < max_steps; ++step) {
    const std::size_t cell = block.cell_index(c[0], c[1], c[2]);
    const CellPoints x = block.cell_points(cell);
    Eigen::AlignedBox3d box;
    for (const auto& q : x) box.extend(q);
    const double margin = 0.1 * box.diagonal().norm();
    box.min().array() -= margin;
    box.max().array() += margin;
    Inversion inv;
    if (box.contains(p)) {
      inv = invert_trilinear(x, p);
    } else {
      // Far from this cell: one linearised step gives the direction (Newton is not needed).
      const Eigen::Vector3d half(0.5, 0.5, 0.5);
      inv.uvw = half + trilinear_jacobian(x, half).partialPivLu().solve(p - trilinear_map(x, half));
      if (!inv.uvw.allFinite()) return false;
    }
    if (inv.converged && inside_unit_cube(inv.uvw, kCellInsideEps)) {
      hit = settle(block, seam, p, c, inv.uvw);
      return true;
    }
    bool moved = false;
    std::array<int, 3> next = c;
    for (std::size_t d = 0; d < 3; ++d) {
      const double u = inv.uvw[static_cast<Eigen::Index>(d)];
      int delta = 0;
      if (u > 1.0 + kCellInsideEps) delta = std::max(1, static_cast<int>(std::floor(u)));
      if (u < -kCellInsideEps) delta = std::min(-1, static_cast<int>(std::ceil(u)) - 1);
      delta = std::clamp(delta, -8, 8);
      next[d] = std::clamp(c[d] + delta, 0, nc[d] - 1);
      moved = moved || next[d] != c[d];
    }
    if (!moved) return false;  // the point lies beyond the block's boundary
    const auto next_cell = static_cast<std::int64_t>(block.cell_index(next[0], next[1], next[2]));
    if (next_cell == previous) {
      // Two cells sending the point to each other: it sits on their shared face, within the
      // Newton tolerance. The lower of the two takes it if it is inside by the looser
      // tolerance (whichever way the walk came), else this one.
      constexpr double kLoose = 1e-6;
      if (next_cell < static_cast<std::int64_t>(cell)) {
        const Inversion lower =
            invert_trilinear(block.cell_points(static_cast<std::size_t>(next_cell)), p);
        if (lower.converged && inside_unit_cube(lower.uvw, kLoose)) {
          hit = settle(block, seam, p, next, lower.uvw.cwiseMax(0.0).cwiseMin(1.0), kLoose);
          return true;
        }
      }
      if (inv.converged && inside_unit_cube(inv.uvw, kLoose)) {
        hit = settle(block, seam, p, c, inv.uvw.cwiseMax(0.0).cwiseMin(1.0), kLoose);
        return true;
      }
      return false;
    }
    previous = static_cast<std::int64_t>(cell);
    c = next;
  }
  return false;
}

CellHit settle(const BlockView& block, const std::array<bool, 3>& seam, const Eigen::Vector3d& p,
               std::array<int, 3> c, Eigen::Vector3d uvw, double eps) {
  // A point on a face that two cells share (within the inside tolerance) belongs to the lower
  // one in each direction (across a seam, the last cell), so that the donor cell and its
  // weights depend on the point alone, not on where the walk came from (a warm start, the
  // previous point): the lagged and the direct assembly, and a restarted run, then agree bit
  // for bit.
  for (std::size_t d = 0; d < 3; ++d) {
    if (uvw[static_cast<Eigen::Index>(d)] > eps) continue;
    if (c[d] == 0 && !seam[d]) continue;
    std::array<int, 3> lower = c;
    lower[d] = c[d] == 0 ? block.dims[d] - 2 : c[d] - 1;
    const Inversion inv =
        invert_trilinear(block.cell_points(block.cell_index(lower[0], lower[1], lower[2])), p);
    if (inv.converged && inside_unit_cube(inv.uvw, eps)) {
      c = lower;
      uvw = inv.uvw;
    }
  }
  CellHit hit;
  hit.cell = static_cast<std::int64_t>(block.cell_index(c[0], c[1], c[2]));
  hit.uvw = uvw;
  return hit;
}

bool CellLocator::find(const Eigen::Vector3d& p, std::int64_t hint, CellHit& hit) const {
  if (!bounds_.contains(p)) return false;
  if (hint >= 0 && walk(p, hint, hit)) return true;
  constexpr std::size_t kStarts = 6;
  std::array<std::size_t, kStarts> idx{};
  std::array<double, kStarts> d2{};
  const std::size_t found = seeds_->nearest(p, kStarts, idx.data(), d2.data());
  if (found == 0 || d2[0] > reject_radius_ * reject_radius_) return false;
  for (std::size_t s = 0; s < found; ++s) {
    if (walk(p, seed_cells_[idx[s]], hit)) return true;
  }
  return false;
}

}  // namespace carena::overset
