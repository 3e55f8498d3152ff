// Lid-driven cavity validation against Ghia, Ghia & Shin (1982), J. Comput. Phys. 48, 387-411:
// the shipped cases (cases/cavity_re100.toml, cavity_re1000.toml) marched to a steady state,
// centreline u and v compared at every tabulated point.
// Short form (CI): Re 100 on 65 x 65 points, held to the issue's own band, 0.01 U_lid (measured
// 0.0073 in u, 0.0052 in v; 0.0054 and 0.0063 on the shipped 129 x 129). Before the wall faces
// of the continuity cells carried the flux half a cell inward of the lid (see
// FlowMms.WallBoundedWithMovingLidSpaceOrder) the cavity converged at first order: 0.0135 on
// 65 x 65, and 0.028 / 0.030 at Re 1000 on 129 x 129, outside its band.
// Full form (CARENA_VALIDATE_FULL=1): the cases as shipped, 129 x 129, 0.01 (Re 100) and
// 0.02 (Re 1000, measured 0.0080 in u, 0.0120 in v) as issue 3 asks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/case.hpp"
#include "flow/cavity_check.hpp"
#include "flow/flow_config.hpp"
#include "flow/flow_solver.hpp"
#include "grid/split.hpp"

namespace carena::flow {
namespace {

bool full() {
  const char* v = std::getenv("CARENA_VALIDATE_FULL");
  return v && std::strcmp(v, "1") == 0;
}

CavityCheckResult run_case(const std::string& file, const std::vector<std::string>& overrides) {
  Case config = Case::from_file(std::string(CARENA_SOURCE_DIR) + "/cases/" + file, overrides);
  FlowCaseSpec spec = read_flow_config(config);
  FlowSolver solver(grid::split_block(make_box(spec.box), spec.split), spec.boundaries,
                    spec.settings);
  solver.set_initial({}, {}, 0.0);
  const long steps = std::lround(spec.t_end / spec.settings.dt);
  for (long s = 0; s < steps; ++s) {
    const auto before = solver.velocity();
    solver.step();
    double change = 0.0;
    for (std::size_t c = 0; c < 3; ++c) {
      for (std::size_t q = 0; q < before[c].size(); ++q) {
        change = std::max(change, std::abs(solver.velocity()[c][q] - before[c][q]));
      }
    }
    if (change / spec.settings.dt < spec.steady_tolerance) break;
  }
  auto r = check_cavity(solver, spec.cavity);
  std::printf("%s: steps %ld, t = %.2f, max |u - Ghia| = %.4f, max |v - Ghia| = %.4f\n",
              file.c_str(), solver.steps(), solver.time(), r.u_error, r.v_error);
  return r;
}

TEST(FlowCavity, Re100AgainstGhia1982) {
  if (full()) {
    const auto r = run_case("cavity_re100.toml", {});
    EXPECT_LE(r.u_error, 0.01);
    EXPECT_LE(r.v_error, 0.01);
  } else {
    const auto r = run_case("cavity_re100.toml", {"flow.grid.points=[65, 65, 2]"});
    EXPECT_LE(r.u_error, 0.01);
    EXPECT_LE(r.v_error, 0.01);
  }
}

// Issue 3: the cavity on 4 blocks matches the 1-block run to 1e-8 (here on one process; over 2
// ranks: tests/parallel). The two runs take the same steps to the same steady state; with the
// shipped solver tolerances (rtol 1e-8, intermediate pressure solves to 1e-3) they differ where
// the solvers stop, 1.7e-8 on 129 x 129, so the comparison runs the linear solvers to 1e-12:
// what it checks is that the discretization across the interfaces is the one inside a block.
// Short form 33 x 33, full form 129 x 129.
TEST(FlowCavity, Re100OnFourBlocksMatchesOneBlock) {
  const std::string points =
      full() ? "flow.grid.points=[129, 129, 2]" : "flow.grid.points=[33, 33, 2]";
  const std::vector<std::string> tight{points, "flow.momentum_solver.rtol=1e-12",
                                       "flow.pressure_solver.rtol=1e-12",
                                       "flow.pressure_solver.rtol_intermediate=0"};
  auto split = tight;
  split.push_back("flow.grid.split=[2, 2, 1]");
  const auto one = run_case("cavity_re100.toml", tight);
  const auto four = run_case("cavity_re100.toml", split);
  ASSERT_EQ(one.u.size(), four.u.size());
  ASSERT_EQ(one.v.size(), four.v.size());
  double d = 0.0;
  for (std::size_t i = 0; i < one.u.size(); ++i) d = std::max(d, std::abs(one.u[i] - four.u[i]));
  for (std::size_t i = 0; i < one.v.size(); ++i) d = std::max(d, std::abs(one.v[i] - four.v[i]));
  std::printf("4 blocks against 1: max centreline difference %.3e\n", d);
  EXPECT_LE(d, 1e-8);
}

TEST(FlowCavity, Re1000AgainstGhia1982) {
  if (!full()) GTEST_SKIP() << "full form only (CARENA_VALIDATE_FULL=1)";
  const auto r = run_case("cavity_re1000.toml", {});
  EXPECT_LE(r.u_error, 0.02);
  EXPECT_LE(r.v_error, 0.02);
}

}  // namespace
}  // namespace carena::flow
