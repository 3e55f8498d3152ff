// Lagged assembly in its own thread gives the same connectivity as the direct call, from the
// positions given to start(), even when the caller moves its grids meanwhile.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "grids.hpp"
#include "overset/assembler.hpp"
#include "overset/lagged_assembler.hpp"
#include "overset/reweight.hpp"

namespace carena::overset {
namespace {

using testing::expect_same;
using testing::TwoLevel;

TEST(LaggedAssembly, SameConnectivityAsTheDirectCall) {
  TwoLevel g(2);
  const Connectivity direct0 = Assembler().assemble(g.views());
  LaggedAssembler lagged;
  lagged.start(g.views());
  EXPECT_TRUE(lagged.pending());
  EXPECT_THROW(lagged.start(g.views()), Error);
  // The caller works (here: moves the body) while the assembly runs.
  for (std::size_t p = 0; p < g.cyl.size(); ++p) g.cyl.x()[p] += 0.05;
  const Connectivity from_thread = lagged.wait();
  EXPECT_FALSE(lagged.pending());
  expect_same(g.views(), from_thread, direct0);
  // Next step: from the new positions.
  lagged.start(g.views());
  const Connectivity direct1 = Assembler().assemble(g.views());
  expect_same(g.views(), lagged.wait(), direct1);
  EXPECT_THROW(lagged.wait(), Error);
}

// The O-grid turned by `angle` about the z axis and then shifted by (dx, dy).
void move_body(TwoLevel& g, double dx, double dy, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  for (std::size_t p = 0; p < g.cyl.size(); ++p) {
    const double x = g.cyl.x()[p], y = g.cyl.y()[p];
    g.cyl.x()[p] = c * x - s * y + dx;
    g.cyl.y()[p] = s * x + c * y + dy;
  }
}

TEST(Reweight, AForecastNearThePoseGivesTheDirectAssemblyBitForBit) {
  // A body moved by the flow: the lagged connectivity is assembled for a forecast of its pose
  // (here off by 1e-6 of the O-grid's radius in position and 1e-6 rad in angle), then given
  // the weights of the pose the step has. Where the classification agrees, that is the direct
  // assembly at the pose: the same donor cells, and weights equal to the last bit (the Newton
  // inversion starts from the cell's centre in both).
  TwoLevel forecast(2), now(2);
  move_body(forecast, 0.013, 0.007, 0.02);
  move_body(now, 0.013 + 1e-6, 0.007 - 1.5e-6, 0.02 + 1e-6);
  Connectivity lagged = Assembler().assemble(forecast.views());
  const Connectivity at_forecast = lagged;
  const Connectivity direct = Assembler().assemble(now.views());
  const Reweighting w = reweight(lagged, forecast.views(), now.views());
  ASSERT_TRUE(w.accepted) << w.reason;
  // the translation (1.8e-6) and 1e-6 rad at r = 1.5, at most
  EXPECT_GT(w.shift, 1.8e-6);
  EXPECT_LT(w.shift, 3.31e-6);
  EXPECT_GT(w.smallest_edge, 0.0);
  ASSERT_EQ(lagged.receptors.size(), direct.receptors.size());
  EXPECT_EQ(w.reweighted, lagged.receptors.size());  // two groups: every receptor
  EXPECT_EQ(lagged.iblank, direct.iblank);
  std::size_t differ = 0, moved = 0;
  for (std::size_t n = 0; n < lagged.receptors.size(); ++n) {
    const Receptor &a = lagged.receptors[n], &b = direct.receptors[n];
    differ += a.block != b.block || a.point != b.point || a.donor_block != b.donor_block ||
              a.donor_cell != b.donor_cell || a.donor_points != b.donor_points ||
              a.weights != b.weights || a.uvw != b.uvw || a.x != b.x || a.clean != b.clean;
    moved += a.weights != at_forecast.receptors[n].weights ? 1 : 0;
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(moved, lagged.receptors.size());  // every weight changed with the pose
}

TEST(Reweight, AReceptorAcrossTheOGridsSeamFindsItsCellThereBitForBit) {
  // Background receptors on the x axis (y = 0) lie on the O-grid's seam (theta = 0) as built.
  // Forecast turned by +2e-4 rad and the pose by -2e-4 rad, they cross the seam, where the
  // stencil walk does not wrap: the seeded search finds their cells on the other side, as the
  // direct assembly's does, to the last bit.
  TwoLevel forecast(2), now(2);
  move_body(forecast, 0.0, 0.0, 2e-4);
  move_body(now, 0.0, 0.0, -2e-4);
  Connectivity lagged = Assembler().assemble(forecast.views());
  const Connectivity at_forecast = lagged;
  const Connectivity direct = Assembler().assemble(now.views());
  const Reweighting w = reweight(lagged, forecast.views(), now.views());
  ASSERT_TRUE(w.accepted) << w.reason;
  EXPECT_GT(w.changed_cells, 0u);
  EXPECT_EQ(lagged.iblank, direct.iblank);
  ASSERT_EQ(lagged.receptors.size(), direct.receptors.size());
  std::size_t differ = 0, across = 0;
  for (std::size_t n = 0; n < lagged.receptors.size(); ++n) {
    const Receptor &a = lagged.receptors[n], &b = direct.receptors[n];
    differ += a.donor_block != b.donor_block || a.donor_cell != b.donor_cell ||
                      a.weights != b.weights || a.uvw != b.uvw
                  ? 1
                  : 0;
    // a background receptor whose donor cell went from the O-grid's first in i (theta runs
    // clockwise from the x axis) to its last
    across += a.block == 0 && at_forecast.receptors[n].donor_cell[0] == 0 && a.donor_cell[0] == 95
                  ? 1
                  : 0;
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(across, 0u);
}

TEST(Reweight, RefusesAForecastFarFromThePose) {
  // A third of a cell off: the hole cut and the fringe layers decided at the forecast may be
  // a layer off, so the caller must assemble directly; the connectivity is left as it was.
  TwoLevel forecast(2), now(2);
  move_body(now, 0.03, 0.0, 0.0);  // the donor cells' edges: 0.1 in the background, less inside
  Connectivity lagged = Assembler().assemble(forecast.views());
  const Connectivity before = lagged;
  const Reweighting w = reweight(lagged, forecast.views(), now.views());
  EXPECT_FALSE(w.accepted);
  EXPECT_NE(w.reason.find("from the forecast"), std::string::npos) << w.reason;
  EXPECT_NEAR(w.shift, 0.03, 1e-12);
  EXPECT_EQ(lagged.iblank, before.iblank);
  ASSERT_EQ(lagged.receptors.size(), before.receptors.size());
  std::size_t changed = 0;
  for (std::size_t n = 0; n < lagged.receptors.size(); ++n) {
    const Receptor &a = lagged.receptors[n], &b = before.receptors[n];
    changed += a.weights != b.weights || a.x != b.x || a.donor_cell != b.donor_cell ? 1 : 0;
  }
  EXPECT_EQ(changed, 0u);
  // Allowed any shift, one of 1.5 background cells takes receptors next to the hole into cells
  // with fringe points (their stencils were clean).
  TwoLevel far(2);
  move_body(far, 0.15, 0.0, 0.0);
  const Reweighting v = reweight(lagged, forecast.views(), far.views(), 1e9);
  EXPECT_FALSE(v.accepted);
  EXPECT_NE(v.reason.find("moved into a donor cell with"), std::string::npos) << v.reason;
}

TEST(Reweight, ReceptorsThatCrossIntoANeighbouringCellInterpolateLinearFieldsExactly) {
  // Moves of a few hundredths of a background cell, allowed whatever their size: receptors near
  // their cells' faces cross into the neighbours (found by the search's walk). Where such a
  // neighbour holds a fringe point the forecast is refused (near the overlap's edge that is
  // common); where it is accepted, every receptor lies in its donor cell at the current
  // positions and its weights reproduce a linear field to round-off.
  TwoLevel forecast(2);
  const Connectivity at_forecast = Assembler().assemble(forecast.views());
  const auto linear = [](const Eigen::Vector3d& x) {
    return 0.3 + 1.7 * x.x() - 0.9 * x.y() + 0.4 * x.z();
  };
  int accepted = 0, crossed = 0;
  for (int m = 1; m <= 8; ++m) {
    SCOPED_TRACE("move " + std::to_string(m));
    TwoLevel now(2);
    move_body(now, 0.0007 * m, -0.0003 * m, 0.0002 * m);
    Connectivity con = at_forecast;
    const Reweighting w = reweight(con, forecast.views(), now.views(), 1e9);
    if (!w.accepted) {
      EXPECT_NE(w.reason.find("moved into a donor cell with a fringe point"), std::string::npos)
          << w.reason;
      continue;
    }
    ++accepted;
    crossed += w.changed_cells > 0 ? 1 : 0;
    const auto views = now.views();
    std::vector<std::vector<double>> field(views.size());
    for (std::size_t b = 0; b < views.size(); ++b) {
      for (std::size_t p = 0; p < views[b].size(); ++p)
        field[b].push_back(linear(views[b].point(p)));
    }
    double worst = 0.0, outside = 0.0;
    for (const Receptor& r : con.receptors) {
      worst = std::max(worst, std::abs(con.interpolate(r, field) - linear(r.x)));
      EXPECT_EQ(r.x, views[static_cast<std::size_t>(r.block)].point(r.point));
      for (int d = 0; d < 3; ++d) outside = std::max({outside, -r.uvw[d], r.uvw[d] - 1.0});
    }
    EXPECT_LT(worst, 1e-12);
    EXPECT_LT(outside, 1e-9);
  }
  EXPECT_GT(accepted, 0);
  EXPECT_GT(crossed, 0);
  std::printf("reweighting: %d of 8 moves accepted, %d of them with receptors in new cells\n",
              accepted, crossed);
}

}  // namespace
}  // namespace carena::overset
