#include "grid/plate.hpp"

#include <fmt/format.h>

#include <vector>

#include "core/error.hpp"
#include "grid/extrude.hpp"

namespace carena::grid {

namespace {

/// Every `stride`-th entry of the finest grid's positions; `what` names the count for errors.
std::vector<double> coarsened(const std::vector<double>& fine, int stride, const char* what) {
  const auto cells = static_cast<int>(fine.size()) - 1;
  if (cells % stride != 0 || cells / stride < 2) {
    throw Error(
        fmt::format("plate grid: {} = {} points ({} cells) cannot be coarsened by {} "
                    "(the cells must divide by it and leave at least 2)",
                    what, fine.size(), cells, stride));
  }
  std::vector<double> out;
  for (std::size_t m = 0; m < fine.size(); m += static_cast<std::size_t>(stride))
    out.push_back(fine[m]);
  return out;
}

}  // namespace

Block generate_plate(const PlateParams& p) {
  if (!(p.upstream > 0.0) || !(p.length > 0.0) || !(p.height > 0.0)) {
    throw Error(
        fmt::format("plate grid: upstream, length and height must be positive (got {}, "
                    "{}, {})",
                    p.upstream, p.length, p.height));
  }
  if (p.level < 0 || p.level > 10)
    throw Error(fmt::format("plate grid: level {} is outside 0 to 10", p.level));
  const int stride = 1 << p.level;
  const Stretching le{StretchKind::Tanh, StretchSide::Start, p.first_x};
  // ahead of the plate: clustered toward x = 0 (the end of the segment from -upstream)
  std::vector<double> up = distribution(p.ni_upstream, p.upstream, le);
  std::vector<double> x;
  for (auto m = up.size(); m-- > 0;) x.push_back(-up[m]);
  const std::vector<double> along = distribution(p.ni_plate, p.length, le);
  x.insert(x.end(), along.begin() + 1, along.end());
  const std::vector<double> xu =
      coarsened(std::vector<double>(x.begin(), x.begin() + p.ni_upstream), stride, "ni_upstream");
  const std::vector<double> xp =
      coarsened(std::vector<double>(x.begin() + p.ni_upstream - 1, x.end()), stride, "ni_plate");
  std::vector<double> xs = xu;
  xs.insert(xs.end(), xp.begin() + 1, xp.end());
  const std::vector<double> ys = coarsened(distribution(p.nj, p.height, p.wall), stride, "nj");

  const auto ni = static_cast<int>(xs.size()), nj = static_cast<int>(ys.size());
  const auto i_le = static_cast<int>(xu.size()) - 1;
  Block plane(p.name, ni, nj, 1);
  for (int j = 0; j < nj; ++j) {
    for (int i = 0; i < ni; ++i) {
      plane.set_point(i, j, 0,
                      {xs[static_cast<std::size_t>(i)], ys[static_cast<std::size_t>(j)], 0.0});
    }
  }
  plane.set_face(Face::IMin, BoundaryKind::Inflow, "inflow");
  plane.set_face(Face::IMax, BoundaryKind::Outflow, "outflow");
  Patch sym;
  sym.face = Face::JMin;
  sym.kind = BoundaryKind::Symmetry;
  sym.name = "symmetry";
  sym.end = {i_le + 1, -1};
  plane.add_patch(sym);
  Patch wall = sym;
  wall.kind = BoundaryKind::Wall;
  wall.name = "plate";
  wall.begin = {i_le, 0};
  wall.end = {-1, -1};
  plane.add_patch(wall);
  plane.set_face(Face::JMax, BoundaryKind::FarField, "top");
  return extrude(plane, p.span, p.nk);
}

}  // namespace carena::grid
