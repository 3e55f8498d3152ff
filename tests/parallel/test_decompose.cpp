// Cutting a multi-block grid for the ranks (grid::split_grid) and choosing the cuts that
// balance them (parallel::balancing_cuts), unit: the pieces reproduce their block point for
// point at the recorded origins, their interfaces match, and the chosen cuts meet the balance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "grid/interfaces.hpp"
#include "grid/split.hpp"
#include "parallel/decompose.hpp"

namespace carena::parallel {
namespace {

using grid::Block;
using grid::BoundaryKind;
using grid::Face;

/// A block of n points, its point ijk at (x0 + i, j^1.1, k); every face a far field.
Block box(const std::string& name, std::array<int, 3> n, double x0) {
  Block b(name, n[0], n[1], n[2]);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) b.set_point(i, j, k, {x0 + i, std::pow(j, 1.1), 1.0 * k});
  for (int f = 0; f < 6; ++f) b.set_face(static_cast<Face>(f), BoundaryKind::FarField, "far");
  return b;
}

TEST(SplitGrid, PiecesReproduceTheirBlockAtTheirOrigins) {
  grid::Grid g;
  g.blocks.push_back(box("small", {5, 5, 3}, -10.0));
  g.blocks.push_back(box("large", {21, 9, 3}, 0.0));
  g.blocks.back().set_face(Face::KMin, BoundaryKind::Periodic, "thin");
  g.blocks.back().set_face(Face::KMax, BoundaryKind::Periodic, "thin");
  g.blocks.push_back(box("last", {4, 4, 4}, 30.0));
  std::vector<grid::BlockOrigin> origin;
  const grid::Grid cut = grid::split_grid(g, {{1, 1, 1}, {3, 2, 1}, {1, 1, 1}}, &origin);
  ASSERT_EQ(cut.blocks.size(), 8u);
  ASSERT_EQ(origin.size(), 8u);
  EXPECT_EQ(origin[0].block, 0);
  EXPECT_EQ(origin[7].block, 2);
  std::size_t large_points = 0;
  for (std::size_t b = 0; b < cut.blocks.size(); ++b) {
    const Block& piece = cut.blocks[b];
    const grid::BlockOrigin& o = origin[b];
    EXPECT_EQ(piece.dims(), o.dims);
    const Block& from = g.blocks[static_cast<std::size_t>(o.block)];
    for (int k = 0; k < piece.nk(); ++k)
      for (int j = 0; j < piece.nj(); ++j)
        for (int i = 0; i < piece.ni(); ++i)
          ASSERT_EQ(piece.point(i, j, k),
                    from.point(o.offset[0] + i, o.offset[1] + j, o.offset[2] + k));
    if (o.block == 1) large_points += piece.size();
  }
  // 3 x 2 pieces share 2 planes in i and 1 in j
  EXPECT_EQ(large_points, static_cast<std::size_t>((21 + 2) * (9 + 1) * 3));
  // the pieces' interfaces name their partners in the cut grid, point-matched
  const auto matches = grid::match_interfaces(cut);
  EXPECT_EQ(matches.size(), 2u * (2 * 2 + 3 * 1));
  for (std::size_t b = 1; b <= 6; ++b) {
    bool periodic = false;
    for (const auto& p : cut.blocks[b].patches())
      periodic = periodic || (p.kind == BoundaryKind::Periodic && p.face == Face::KMin);
    EXPECT_TRUE(periodic) << cut.blocks[b].name();
  }
}

/// The kinds of the patches on a block's face that hold face point p (i, j, k).
std::vector<BoundaryKind> kinds_at(const Block& b, Face f, const std::array<int, 3>& p) {
  std::vector<BoundaryKind> out;
  for (const auto& patch : b.patches()) {
    if (patch.face != f) continue;
    const auto r = grid::patch_range(b, patch);
    bool in = true;
    for (std::size_t d = 0; d < 3; ++d) in = in && p[d] >= r[d][0] && p[d] <= r[d][1];
    if (in && std::find(out.begin(), out.end(), patch.kind) == out.end()) out.push_back(patch.kind);
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Every face point of every piece has the patch kinds its point in the uncut block has on that
/// face (an interface where the piece's face is a cut plane), and the cut grid's interfaces
/// match point for point.
void expect_faces_kept(const grid::Grid& uncut, const grid::Grid& cut,
                       const std::vector<grid::BlockOrigin>& origin) {
  for (std::size_t b = 0; b < cut.blocks.size(); ++b) {
    const Block& piece = cut.blocks[b];
    const grid::BlockOrigin& o = origin[b];
    const Block& from = uncut.blocks[static_cast<std::size_t>(o.block)];
    for (int f = 0; f < 6; ++f) {
      const auto face = static_cast<Face>(f);
      const auto d = static_cast<std::size_t>(grid::face_direction(face));
      const int at = grid::face_is_max(face) ? piece.dim(static_cast<int>(d)) - 1 : 0;
      const bool outer =
          o.offset[d] + at == (grid::face_is_max(face) ? from.dim(static_cast<int>(d)) - 1 : 0);
      for (int k = 0; k < piece.nk(); ++k) {
        for (int j = 0; j < piece.nj(); ++j) {
          for (int i = 0; i < piece.ni(); ++i) {
            const std::array<int, 3> p{i, j, k};
            if (p[d] != at) continue;
            const std::array<int, 3> q{o.offset[0] + i, o.offset[1] + j, o.offset[2] + k};
            const auto want = outer ? kinds_at(from, face, q)
                                    : std::vector<BoundaryKind>{BoundaryKind::Interface};
            ASSERT_EQ(kinds_at(piece, face, p), want)
                << piece.name() << " face " << f << " point " << i << " " << j << " " << k;
          }
        }
      }
    }
  }
  EXPECT_NO_THROW((void)grid::match_interfaces(cut));
}

// Blocks joined by interfaces are cut with them: each piece of an interface joins the pieces of
// the partner that hold its image, whether one side is cut or both, in any direction.
TEST(SplitGrid, BlocksJoinedByInterfacesAreCutWithThem) {
  grid::Grid g = grid::split_block(box("a", {13, 9, 7}, 0.0), {2, 1, 1});
  g.blocks.push_back(box("b", {9, 5, 3}, 20.0));
  for (const auto& parts :
       std::vector<std::vector<std::array<int, 3>>>{{{1, 2, 1}, {1, 1, 1}, {1, 1, 1}},
                                                    {{1, 1, 1}, {2, 1, 3}, {2, 1, 1}},
                                                    {{3, 2, 1}, {1, 4, 3}, {1, 1, 1}},
                                                    {{2, 1, 1}, {3, 1, 1}, {1, 1, 1}}}) {
    std::vector<grid::BlockOrigin> origin;
    const grid::Grid cut = grid::split_grid(g, parts, &origin);
    std::size_t count = 0;
    for (const auto& p : parts) count += static_cast<std::size_t>(p[0] * p[1] * p[2]);
    ASSERT_EQ(cut.blocks.size(), count);
    expect_faces_kept(g, cut, origin);
  }
  // a partner the grid does not have is named
  grid::Grid bad = g;
  bad.blocks[0].patches().back().kind = BoundaryKind::Interface;
  bad.blocks[0].patches().back().neighbour_block = 7;
  try {
    (void)grid::split_grid(bad, {{2, 1, 1}, {1, 1, 1}, {1, 1, 1}});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("which the grid lacks"), std::string::npos) << e.what();
  }
  // cutting another block renumbers the joined pair's interfaces
  const grid::Grid cut = grid::split_grid(g, {{1, 1, 1}, {1, 1, 1}, {2, 1, 1}});
  EXPECT_EQ(cut.blocks.size(), 4u);
  EXPECT_EQ(grid::match_interfaces(cut).size(), 4u);
}

// An interface over part of a face: block "a" (13 x 9 x 3) joins block "b" (7 x 5 x 3) on the
// lower 5 points of its IMax face, whose upper 4 points are a wall; b's IMin face is the
// interface. Cuts that cross the patch's end on a's side, or b's side alone, keep every face
// point's kinds and match.
TEST(SplitGrid, AnInterfaceOverPartOfAFaceIsCutWithBothBlocks) {
  grid::Grid g;
  g.blocks.push_back(box("a", {13, 9, 3}, 0.0));
  g.blocks.push_back(box("b", {7, 5, 3}, 12.0));
  auto& pa = g.blocks[0].patches();
  pa.erase(std::remove_if(pa.begin(), pa.end(),
                          [](const grid::Patch& p) { return p.face == Face::IMax; }),
           pa.end());
  grid::Patch joint;
  joint.face = Face::IMax;
  joint.kind = BoundaryKind::Interface;
  joint.name = "joint";
  joint.end = {5, -1};  // j < 5, every k
  joint.neighbour_block = 1;
  joint.neighbour_face = Face::IMin;
  g.blocks[0].add_patch(joint);
  grid::Patch wall = joint;
  wall.kind = BoundaryKind::Wall;
  wall.name = "wall";
  wall.begin = {5, 0};
  wall.end = {-1, -1};
  wall.neighbour_block = -1;
  g.blocks[0].add_patch(wall);
  auto& pb = g.blocks[1].patches();
  pb.erase(std::remove_if(pb.begin(), pb.end(),
                          [](const grid::Patch& p) { return p.face == Face::IMin; }),
           pb.end());
  joint.face = Face::IMin;
  joint.end = {-1, -1};
  joint.neighbour_block = 0;
  joint.neighbour_face = Face::IMax;
  g.blocks[1].add_patch(joint);
  ASSERT_EQ(grid::match_interfaces(g).size(), 2u);
  for (const auto& parts : std::vector<std::vector<std::array<int, 3>>>{{{1, 2, 1}, {1, 1, 1}},
                                                                        {{1, 3, 1}, {1, 2, 1}},
                                                                        {{2, 4, 1}, {3, 1, 1}},
                                                                        {{1, 1, 1}, {1, 2, 1}}}) {
    std::vector<grid::BlockOrigin> origin;
    const grid::Grid cut = grid::split_grid(g, parts, &origin);
    expect_faces_kept(g, cut, origin);
  }
}

TEST(BalancingCuts, CutTheLargeBlockUntilTheRanksBalance) {
  grid::Grid g;
  g.blocks.push_back(box("background", {101, 41, 2}, 0.0));
  g.blocks.back().set_face(Face::KMin, BoundaryKind::Periodic, "thin");
  g.blocks.back().set_face(Face::KMax, BoundaryKind::Periodic, "thin");
  g.blocks.push_back(box("body", {33, 9, 2}, 0.0));
  for (const int ranks : {2, 3, 4}) {
    const auto parts = balancing_cuts(g, ranks);
    EXPECT_EQ(parts[1], (std::array<int, 3>{1, 1, 1})) << ranks;
    EXPECT_EQ(parts[0][1], 1);
    EXPECT_EQ(parts[0][2], 1);  // periodic: never cut
    EXPECT_GT(parts[0][0], 1);
    const grid::Grid cut = grid::split_grid(g, parts);
    EXPECT_LE(decompose(cut, ranks).imbalance(), 1.1) << ranks;
  }
  // blocks that balance as they are stay whole
  grid::Grid even;
  even.blocks.push_back(box("a", {21, 21, 3}, 0.0));
  even.blocks.push_back(box("b", {21, 21, 3}, 30.0));
  for (const auto& p : balancing_cuts(even, 2)) EXPECT_EQ(p, (std::array<int, 3>{1, 1, 1}));
  // blocks joined by an interface are cut like any other
  grid::Grid joined = grid::split_block(box("a", {41, 41, 3}, 0.0), {2, 1, 1});
  joined.blocks.push_back(box("b", {9, 9, 3}, 60.0));
  const auto parts = balancing_cuts(joined, 4);
  EXPECT_NE(parts[0], (std::array<int, 3>{1, 1, 1}));
  EXPECT_NE(parts[1], (std::array<int, 3>{1, 1, 1}));
  EXPECT_EQ(parts[2], (std::array<int, 3>{1, 1, 1}));
  std::vector<grid::BlockOrigin> origin;
  const grid::Grid cut = grid::split_grid(joined, parts, &origin);
  EXPECT_LE(decompose(cut, 4).imbalance(), 1.1);
  expect_faces_kept(joined, cut, origin);
  // without cut_joined (overset grids) they stay whole, even if the balance suffers
  const auto kept = balancing_cuts(joined, 4, 1.1, false);
  EXPECT_EQ(kept[0], (std::array<int, 3>{1, 1, 1}));
  EXPECT_EQ(kept[1], (std::array<int, 3>{1, 1, 1}));
}

}  // namespace
}  // namespace carena::parallel
