// Point-matched interfaces and the halos built on them (unit). Grids of unit spacing, so the
// halo points' coordinates after an exchange must be the exact continuation of each block's
// own grid lines (origin + index map), whatever the partner's orientation.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "core/error.hpp"
#include "grid/foil_grid.hpp"
#include "grid/interfaces.hpp"
#include "parallel/halo.hpp"

namespace carena::parallel {
namespace {

using grid::Block;
using grid::BoundaryKind;
using grid::Face;
using Map = std::function<Eigen::Vector3d(const std::array<int, 3>&)>;

/// A block of dims n whose point ijk sits at map(ijk); every face a wall.
Block make_block(const std::string& name, std::array<int, 3> n, const Map& map) {
  Block b(name, n[0], n[1], n[2]);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) b.set_point(i, j, k, map({i, j, k}));
  for (int f = 0; f < 6; ++f) b.set_face(static_cast<Face>(f), BoundaryKind::Wall, "wall");
  return b;
}

void connect(Block& b, Face face, int partner, Face partner_face) {
  auto& patches = b.patches();
  patches.erase(std::remove_if(patches.begin(), patches.end(),
                               [&](const grid::Patch& p) { return p.face == face; }),
                patches.end());
  grid::Patch p;
  p.face = face;
  p.kind = BoundaryKind::Interface;
  p.name = "to_" + std::to_string(partner);
  p.neighbour_block = partner;
  p.neighbour_face = partner_face;
  b.add_patch(p);
}

/// Exchanges the coordinates and checks every point that carries a value against its block's
/// own map continued into the halo; returns how many halo points carry one.
std::size_t expect_continuation(const grid::Grid& grid, const BlockHalos& h,
                                const std::vector<Map>& maps) {
  std::array<std::vector<double>, 3> x;
  for (auto& c : x) c.assign(h.size(), 0.0);
  for (std::size_t q = 0; q < h.size(); ++q) {
    const auto [b, p] = h.locate(q);
    if (!h.box(b).is_real(p)) continue;
    const auto v = grid.blocks[static_cast<std::size_t>(b)].point(p[0], p[1], p[2]);
    for (std::size_t c = 0; c < 3; ++c) x[c][q] = v[static_cast<long>(c)];
  }
  for (auto& c : x) h.exchange(c);
  std::size_t halo = 0;
  for (std::size_t q = 0; q < h.size(); ++q) {
    if (h.empty(q)) continue;
    const auto [b, p] = h.locate(q);
    if (!h.box(b).is_real(p)) ++halo;
    const Eigen::Vector3d want = maps[static_cast<std::size_t>(b)](p);
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_DOUBLE_EQ(x[c][q], want[static_cast<long>(c)])
          << "block " << b << " point (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
    }
    EXPECT_EQ(h.unknown(q), h.unknown(h.owned(q) ? q : static_cast<std::size_t>(h.source(q))));
  }
  return halo;
}

TEST(Interfaces, TwoBlocksSideBySide) {
  const Map ma = [](const std::array<int, 3>& p) { return Eigen::Vector3d(p[0], p[1], p[2]); };
  const Map mb = [](const std::array<int, 3>& p) { return Eigen::Vector3d(4 + p[0], p[1], p[2]); };
  grid::Grid g;
  g.blocks.push_back(make_block("a", {5, 4, 3}, ma));
  g.blocks.push_back(make_block("b", {4, 4, 3}, mb));
  connect(g.blocks[0], Face::IMax, 1, Face::IMin);
  connect(g.blocks[1], Face::IMin, 0, Face::IMax);
  const auto m = grid::match_interfaces(g);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].to_partner.apply({4, 2, 1}), (std::array<int, 3>{0, 2, 1}));
  EXPECT_EQ(m[0].to_partner.apply({6, 2, 1}), (std::array<int, 3>{2, 2, 1}));  // across
  EXPECT_EQ(m[1].to_partner.apply({-1, 0, 0}), (std::array<int, 3>{3, 0, 0}));
  const BlockHalos h(g, 2);
  EXPECT_EQ(h.box(0).hi[0], 2);
  EXPECT_EQ(h.box(0).lo[0], 0);
  EXPECT_EQ(h.box(1).lo[0], 2);
  // 8 distinct planes of 4 x 3 points: the shared plane is solved once, by block a.
  EXPECT_EQ(h.unknowns(), 8u * 4u * 3u);
  const auto shared_b = static_cast<std::size_t>(h.index(1, {0, 1, 1}));
  const auto shared_a = static_cast<std::size_t>(h.index(0, {4, 1, 1}));
  EXPECT_TRUE(h.owned(shared_a));
  EXPECT_FALSE(h.owned(shared_b));
  EXPECT_EQ(h.source(shared_b), static_cast<long>(shared_a));
  EXPECT_EQ(expect_continuation(g, h, {ma, mb}), 2u * 2u * 4u * 3u);
}

// Block b's i runs along -y and its j along +x: a's i max face meets b's j min face.
TEST(Interfaces, PermutedAndReversedPartner) {
  const Map ma = [](const std::array<int, 3>& p) { return Eigen::Vector3d(p[0], p[1], p[2]); };
  const Map mb = [](const std::array<int, 3>& p) {
    return Eigen::Vector3d(4 + p[1], 3 - p[0], p[2]);
  };
  grid::Grid g;
  g.blocks.push_back(make_block("a", {5, 4, 3}, ma));
  g.blocks.push_back(make_block("b", {4, 4, 3}, mb));
  connect(g.blocks[0], Face::IMax, 1, Face::JMin);
  connect(g.blocks[1], Face::JMin, 0, Face::IMax);
  const auto m = grid::match_interfaces(g);
  ASSERT_EQ(m.size(), 2u);
  const auto& t = m[0].to_partner;
  EXPECT_EQ(t.perm, (std::array<int, 3>{1, 0, 2}));
  EXPECT_EQ(t.sign, (std::array<int, 3>{1, -1, 1}));
  EXPECT_EQ(t.apply({4, 0, 2}), (std::array<int, 3>{3, 0, 2}));
  // The inverse is the other side's map.
  EXPECT_EQ(t.inverse().apply(t.apply({6, 1, 2})), (std::array<int, 3>{6, 1, 2}));
  EXPECT_EQ(m[1].to_partner.apply({3, -2, 2}), (std::array<int, 3>{2, 0, 2}));
  const BlockHalos h(g, 2);
  EXPECT_EQ(h.box(1).lo[1], 2);
  EXPECT_EQ(h.unknowns(), 8u * 4u * 3u);
  EXPECT_EQ(expect_continuation(g, h, {ma, mb}), 2u * 2u * 4u * 3u);
}

// Four blocks meeting at one edge: each sees the diagonal one in the corner of its halo, and the
// edge's points are solved once.
TEST(Interfaces, FourBlocksMeetingAtAnEdge) {
  std::vector<Map> maps;
  grid::Grid g;
  for (int b = 0; b < 4; ++b) {
    const int ox = 4 * (b % 2), oy = 4 * (b / 2);
    maps.emplace_back([ox, oy](const std::array<int, 3>& p) {
      return Eigen::Vector3d(ox + p[0], oy + p[1], p[2]);
    });
    g.blocks.push_back(make_block("b" + std::to_string(b), {5, 5, 2}, maps.back()));
  }
  connect(g.blocks[0], Face::IMax, 1, Face::IMin);
  connect(g.blocks[1], Face::IMin, 0, Face::IMax);
  connect(g.blocks[2], Face::IMax, 3, Face::IMin);
  connect(g.blocks[3], Face::IMin, 2, Face::IMax);
  connect(g.blocks[0], Face::JMax, 2, Face::JMin);
  connect(g.blocks[2], Face::JMin, 0, Face::JMax);
  connect(g.blocks[1], Face::JMax, 3, Face::JMin);
  connect(g.blocks[3], Face::JMin, 1, Face::JMax);
  const BlockHalos h(g, 2);
  EXPECT_EQ(h.unknowns(), 9u * 9u * 2u);
  const auto corner = static_cast<std::size_t>(h.index(0, {6, 6, 1}));
  ASSERT_FALSE(h.empty(corner));
  EXPECT_EQ(h.locate(static_cast<std::size_t>(h.source(corner))).first, 3);
  // Every halo point of every block lies on some block here: 4 boxes of 7 x 7 x 2 less 5 x 5 x 2.
  EXPECT_EQ(expect_continuation(g, h, maps), 4u * (49u - 25u) * 2u);
}

TEST(Interfaces, NotPointMatchedIsAnErrorNamingThePoint) {
  const Map ma = [](const std::array<int, 3>& p) { return Eigen::Vector3d(p[0], p[1], p[2]); };
  const Map mb = [](const std::array<int, 3>& p) {
    return Eigen::Vector3d(4 + p[0], 0.5 * p[1], p[2]);  // half the spacing along the face
  };
  grid::Grid g;
  g.blocks.push_back(make_block("a", {5, 4, 3}, ma));
  g.blocks.push_back(make_block("b", {4, 7, 3}, mb));
  connect(g.blocks[0], Face::IMax, 1, Face::IMin);
  try {
    grid::match_interfaces(g);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("block 'a'"), std::string::npos) << what;
    EXPECT_NE(what.find("not point-matched"), std::string::npos) << what;
  }
  connect(g.blocks[0], Face::IMax, 5, Face::IMin);
  EXPECT_THROW(grid::match_interfaces(g), Error);
}

// The C-grid's wake cut is an interface of the block with itself (i reversed): the halo below
// the cut holds the points above it, the halo below the foil nothing.
TEST(Interfaces, CGridWakeCutWithItself) {
  grid::FoilParams fp;
  fp.side_points = 17;
  fp.nj = 9;
  fp.wake_points = 7;
  grid::Grid g;
  g.blocks.push_back(grid::generate_foil(fp));
  const Block& b = g.blocks[0];
  const auto m = grid::match_interfaces(g);
  ASSERT_EQ(m.size(), 2u);
  const int ni = b.ni();
  EXPECT_EQ(m[0].to_partner.apply({0, 0, 1}), (std::array<int, 3>{ni - 1, 0, 1}));
  EXPECT_EQ(m[0].to_partner.apply({2, -1, 0}), (std::array<int, 3>{ni - 3, 1, 0}));
  const BlockHalos h(g, 2);
  EXPECT_EQ(h.box(0).lo[1], 2);
  const auto below_cut = static_cast<std::size_t>(h.index(0, {1, -2, 0}));
  ASSERT_FALSE(h.empty(below_cut));
  EXPECT_EQ(h.locate(static_cast<std::size_t>(h.source(below_cut))).second,
            (std::array<int, 3>{ni - 2, 2, 0}));
  EXPECT_TRUE(h.empty(static_cast<std::size_t>(h.index(0, {ni / 2, -1, 0}))));
  // Below the trailing edge (the cut's two sides meet there: closed_te), the halo continues
  // the cut: the line leaving the trailing edge on the upper side, which the cut's last point
  // needs as its diagonal neighbour; the trailing edge's two copies stay two points.
  const int nw = fp.wake_points - 1;
  for (int j = -2; j < 0; ++j) {
    const auto q = static_cast<std::size_t>(h.index(0, {nw, j, 0}));
    ASSERT_FALSE(h.empty(q)) << j;
    EXPECT_EQ(h.locate(static_cast<std::size_t>(h.source(q))).second,
              (std::array<int, 3>{ni - 1 - nw, -j, 0}));
    const auto r = static_cast<std::size_t>(h.index(0, {ni - 1 - nw, j, 0}));
    ASSERT_FALSE(h.empty(r)) << j;
    EXPECT_EQ(h.locate(static_cast<std::size_t>(h.source(r))).second,
              (std::array<int, 3>{nw, -j, 0}));
  }
  EXPECT_TRUE(h.pinched(static_cast<std::size_t>(h.index(0, {nw, -1, 0}))));
  EXPECT_FALSE(h.pinched(static_cast<std::size_t>(h.index(0, {nw - 1, -1, 0}))));
  EXPECT_TRUE(h.owned(static_cast<std::size_t>(h.index(0, {nw, 0, 0}))));
  EXPECT_TRUE(h.owned(static_cast<std::size_t>(h.index(0, {ni - 1 - nw, 0, 0}))));
  // below the foil beside the trailing edge: nothing (not the fluid above the foil)
  for (int i = nw + 1; i < nw + 3; ++i) {
    for (int j = -2; j < 0; ++j) {
      EXPECT_TRUE(h.empty(static_cast<std::size_t>(h.index(0, {i, j, 0}))))
          << "(" << i << ", " << j << ")";
      EXPECT_TRUE(h.empty(static_cast<std::size_t>(h.index(0, {ni - 1 - i, j, 0}))));
    }
  }
  // The cut's two sides are solved once.
  const std::size_t cut = static_cast<std::size_t>(fp.wake_points - 1) * 2u;
  EXPECT_EQ(h.unknowns(), b.size() - cut);
}

// Both blocks periodic in j, b's j (and k) running the other way: a line of a's halo would take
// b's stored points from the other side of b's seam. Refused with a message naming the blocks
// and the direction.
TEST(BlockHalos, PeriodicDirectionsJoinedInOppositeSensesAreAnError) {
  const Map ma = [](const std::array<int, 3>& p) { return Eigen::Vector3d(p[0], p[1], p[2]); };
  const Map mb = [](const std::array<int, 3>& p) {
    return Eigen::Vector3d(4 + p[0], 3 - p[1], 2 - p[2]);
  };
  grid::Grid g;
  g.blocks.push_back(make_block("a", {5, 4, 3}, ma));
  g.blocks.push_back(make_block("b", {4, 4, 3}, mb));
  const auto periodic_j = [](Block& b) {
    auto& patches = b.patches();
    patches.erase(std::remove_if(patches.begin(), patches.end(),
                                 [](const grid::Patch& p) {
                                   return p.face == Face::JMin || p.face == Face::JMax;
                                 }),
                  patches.end());
    b.set_face(Face::JMin, BoundaryKind::Periodic);
    b.set_face(Face::JMax, BoundaryKind::Periodic);
  };
  for (auto& b : g.blocks) periodic_j(b);
  connect(g.blocks[0], Face::IMax, 1, Face::IMin);
  connect(g.blocks[1], Face::IMin, 0, Face::IMax);
  try {
    const BlockHalos h(g, 2);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("block 'a'"), std::string::npos) << what;
    EXPECT_NE(what.find("periodic direction j runs the opposite way in block 'b'"),
              std::string::npos)
        << what;
  }
  // b a translate of a: its periodic j runs as a's, and the halos build.
  g.blocks[1] = make_block("b", {4, 4, 3}, [](const std::array<int, 3>& p) {
    return Eigen::Vector3d(4 + p[0], p[1], p[2]);
  });
  periodic_j(g.blocks[1]);
  connect(g.blocks[1], Face::IMin, 0, Face::IMax);
  EXPECT_NO_THROW(BlockHalos(g, 2));
}

TEST(BlockHalos, ExchangeOfAFieldOfAnotherSizeIsAnError) {
  grid::Grid g;
  g.blocks.push_back(make_block("a", {3, 3, 3}, [](const std::array<int, 3>& p) {
    return Eigen::Vector3d(p[0], p[1], p[2]);
  }));
  const BlockHalos h(g, 2);
  EXPECT_EQ(h.size(), 27u);
  EXPECT_EQ(h.unknowns(), 27u);
  std::vector<double> f(26);
  EXPECT_THROW(h.exchange(f), Error);
}

}  // namespace
}  // namespace carena::parallel
