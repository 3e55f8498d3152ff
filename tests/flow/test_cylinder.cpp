// Circular cylinder at Re 100 (cases/cylinder_re100.toml and its towed twin
// cylinder_re100_moving.toml) run end to end through `carena run`; the shedding figures come
// from summary.json.
// Reference: Williamson (1989), J. Fluid Mech. 206, 579-627: St = 0.164 for parallel shedding
// at Re 100; the bands for two-dimensional computations: mean Cd 1.31 to 1.37, lift
// amplitude 0.30 to 0.35.
//
// Full form (CARENA_VALIDATE_FULL=1): the shipped case (129 x 97 points, dt = 0.05, t = 150)
// within the bands (St within 2 % of 0.164); grids 65 x 49 and 97 x 73 showing that St
// and Cd converge (successive changes shrink: measured ratios 0.31 and 0.34); steps 0.1 and
// 0.025 showing the step converged (below); the towed grid within 0.5 % of the fixed one; the
// far field at 60, 120 and 240 D showing the domain's effect decays (below).
// Measured (23 Dec, one core): 129 x 97 St 0.1639, Cd 1.3273, lift 0.3145, under 2 minutes
// (13 Dec, before the trapezoidal half-face flux at the wall: 0.1640, 1.3228, 0.3127).
//
// Short form (CI): 65 x 49 points (h twice the shipped grid's), t = 100, figures from t = 60
// (six cycles). Measured there: St 0.1563 (-4.7 %), Cd 1.284, lift 0.270, against 0.1639,
// 1.327, 0.314 on the shipped grid: a coarse grid sheds later, slower and weaker. The short
// bands (St within 7 % of 0.164, Cd 1.21 to 1.41, lift 0.19 to 0.39) were set on 13 Dec about
// that day's coarse-grid figures (St 0.1565, Cd 1.269, lift 0.264), about 1.5 times their
// departure from the shipped grid's wide (St 1.5 x 4.5 % = 7 %); they are tight enough to fail
// on the flaws this case caught (boundary cells fed too much inflow: Cd 1.48, St 0.175). The
// towed-grid comparison is the issue's, 0.5 %, on the coarse grid.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core/runner.hpp"
#include "support/summary.hpp"
#include "support/validation.hpp"

namespace carena {
namespace {

namespace fs = std::filesystem;

struct Shedding {
  double strouhal = 0.0, drag = 0.0, lift = 0.0;
  fs::path output;
  /// Momentum and pressure solves that stopped short of their tolerance: none, in every run
  /// (a validation figure from unconverged linear solves would not be the scheme's).
  double unconverged = 0.0;
};

std::string row(const std::string& what, const Shedding& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "| %s | %.4f | %.4f | %.4f |\n", what.c_str(), s.strouhal, s.drag,
                s.lift);
  return buf;
}

/// The report section (docs/validation.md) with the runs' figures and the force history plot of
/// the first run.
void report(const std::string& intro, const std::vector<std::pair<std::string, Shedding>>& runs) {
  std::string md = "### Circular cylinder, Re 100 (Williamson 1989)\n\n" + intro +
                   "\n\n| run | St | mean Cd | lift amplitude |\n|---|---|---|---|\n";
  for (const auto& [what, s] : runs) md += row(what, s);
  md +=
      "| required (full form) | 0.164 +- 2 % | 1.31 - 1.37 | 0.30 - 0.35 |\n\n"
      "![force coefficients](cylinder_re100_forces.png)\n";
  const fs::path dir = testing::write_validation_section("flow_cylinder", md);
  if (!dir.empty() && !runs.empty()) {
    fs::copy_file(runs.front().second.output / "forces.png", dir / "cylinder_re100_forces.png",
                  fs::copy_options::overwrite_existing);
  }
}

Shedding run(const std::string& case_name, const std::string& tag,
             std::vector<std::string> overrides) {
  RunOptions o;
  o.case_file = fs::path(CARENA_SOURCE_DIR) / "cases" / case_name;
  o.output = fs::path(CARENA_BINARY_DIR) / "test-output" / "cylinder" / tag;
  o.overwrite = true;
  o.overrides = std::move(overrides);
  const fs::path dir = run_case(o);
  std::ifstream in(dir / "summary.json");
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Shedding s{testing::summary_value(json, "strouhal"),
             testing::summary_value(json, "mean_drag_coefficient"),
             testing::summary_value(json, "lift_amplitude"), dir,
             testing::summary_value(json, "linear_solves_unconverged")};
  EXPECT_EQ(s.unconverged, 0.0) << tag;
  std::printf("%s: St %.4f, mean Cd %.4f, lift amplitude %.4f\n", tag.c_str(), s.strouhal, s.drag,
              s.lift);
  return s;
}

const std::vector<std::string> kCoarse = {"grid.ogrid.ni=65", "grid.ogrid.nj=49",
                                          "grid.ogrid.first_spacing=0.02 m"};
const std::vector<std::string> kMedium = {"grid.ogrid.ni=97", "grid.ogrid.nj=73",
                                          "grid.ogrid.first_spacing=0.01333 m"};

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(FlowCylinder, Re100SheddingAgainstWilliamson1989) {
  if (!testing::full_validation()) {
    const auto shortened = plus(kCoarse, {"flow.t_end=100", "flow.forces.average_from=60 s"});
    const Shedding fixed = run("cylinder_re100.toml", "short_fixed", shortened);
    EXPECT_NEAR(fixed.strouhal, 0.164, 0.07 * 0.164);
    EXPECT_GT(fixed.drag, 1.21);
    EXPECT_LT(fixed.drag, 1.41);
    EXPECT_GT(fixed.lift, 0.19);
    EXPECT_LT(fixed.lift, 0.39);
    const Shedding towed = run("cylinder_re100_moving.toml", "short_towed", shortened);
    EXPECT_NEAR(towed.strouhal, fixed.strouhal, 0.005 * fixed.strouhal);
    EXPECT_NEAR(towed.drag, fixed.drag, 0.005 * fixed.drag);
    report(
        "Short form: 65 x 49 points, dt = 0.05, t = 100, figures from t = 60; bands St "
        "within 7 % of 0.164, Cd 1.21-1.41, lift 0.19-0.39 (justified in "
        "tests/flow/test_cylinder.cpp); towed grid within 0.5 % of the fixed one.",
        {{"65 x 49, fixed grid", fixed}, {"65 x 49, towed grid", towed}});
    return;
  }
  const Shedding fine = run("cylinder_re100.toml", "g129_dt05", {});
  EXPECT_NEAR(fine.strouhal, 0.164, 0.02 * 0.164);
  EXPECT_GE(fine.drag, 1.31);
  EXPECT_LE(fine.drag, 1.37);
  EXPECT_GE(fine.lift, 0.30);
  EXPECT_LE(fine.lift, 0.35);
  // Grid refinement at dt = 0.05: successive changes shrink (convergence, ratio < 1).
  const Shedding coarse = run("cylinder_re100.toml", "g65_dt05", kCoarse);
  const Shedding medium = run("cylinder_re100.toml", "g97_dt05", kMedium);
  for (const auto& [name, c, m, f] :
       {std::tuple{"St", coarse.strouhal, medium.strouhal, fine.strouhal},
        std::tuple{"Cd", coarse.drag, medium.drag, fine.drag}}) {
    SCOPED_TRACE(name);
    EXPECT_LT(std::abs(f - m), std::abs(m - c));
  }
  // Time-step refinement on the shipped grid: dt = 0.1, 0.05, 0.025. The shipped step is
  // converged to well within the bands: halving it moves St and Cd by less than 0.3 %
  // (measured 0.11 % and 0.11 %), and St's change shrinks under refinement (measured 0.39 %
  // then 0.11 %). Cd moved by about 0.11 % at both halvings: at that level the step also
  // changes the Rhie-Chow coefficient (dt_rc = dt), so no shrinking is asserted for it.
  const Shedding slow =
      run("cylinder_re100.toml", "g129_dt10", {"flow.dt=0.1", "flow.forces.interval=1"});
  const Shedding quick =
      run("cylinder_re100.toml", "g129_dt025", {"flow.dt=0.025", "flow.forces.interval=4"});
  EXPECT_NEAR(quick.strouhal, fine.strouhal, 3e-3 * fine.strouhal);
  EXPECT_NEAR(quick.drag, fine.drag, 3e-3 * fine.drag);
  EXPECT_LT(std::abs(quick.strouhal - fine.strouhal), std::abs(fine.strouhal - slow.strouhal));
  const Shedding towed = run("cylinder_re100_moving.toml", "g129_towed", {});
  EXPECT_NEAR(towed.strouhal, fine.strouhal, 0.005 * fine.strouhal);
  EXPECT_NEAR(towed.drag, fine.drag, 0.005 * fine.drag);
  // The far field at 60, 120 and 240 D: rows added outside, the same first spacing and about
  // the same growth ratio (1.0544 to 1.0546, so the spacing at 4 D within 1.2 % of the shipped
  // grid's). The domain's effect must decay: successive changes shrink (measured 24 Dec, Cd
  // ratios 0.44 and 0.32, St 0.42 and 0.34; a far field that reflected would not let them).
  // And 120 D -> 240 D must move Cd and St by under 0.25 % (measured 0.12 % and 0.09 %): the
  // far-field figures serve the overset towed cylinder's comparison (docs/overset.md), whose
  // band is 1 %, so their own domain error must be a small part of it (a quarter). The shipped
  // 30 D domain is not converged: it holds Cd 1.4 % above the 480 D figure (1.3086, St 0.16235).
  const Shedding r60 =
      run("cylinder_re100.toml", "g129_r60", {"grid.ogrid.outer_radius=60 m", "grid.ogrid.nj=110"});
  const Shedding r120 = run("cylinder_re100.toml", "g129_r120",
                            {"grid.ogrid.outer_radius=120 m", "grid.ogrid.nj=123"});
  const Shedding r240 = run("cylinder_re100.toml", "g129_r240",
                            {"grid.ogrid.outer_radius=240 m", "grid.ogrid.nj=136"});
  for (const auto& [name, a, b, c, d] :
       {std::tuple{"St", fine.strouhal, r60.strouhal, r120.strouhal, r240.strouhal},
        std::tuple{"Cd", fine.drag, r60.drag, r120.drag, r240.drag}}) {
    SCOPED_TRACE(name);
    EXPECT_LT(std::abs(c - b), std::abs(b - a));
    EXPECT_LT(std::abs(d - c), std::abs(c - b));
    EXPECT_NEAR(d, c, 2.5e-3 * c);
  }
  report(
      "Full form: cases/cylinder_re100.toml (129 x 97 points, O-grid to 30 D, dt = 0.05, "
      "t = 150, figures over whole cycles from t = 90) with grid, time-step and domain "
      "refinement and the towed twin. The domain's effect decays (successive changes shrink, "
      "240 D within 0.25 % of 120 D); the shipped 30 D holds Cd about 1.4 % above the "
      "unbounded figure.",
      {{"129 x 97, dt 0.05 (shipped)", fine},
       {"97 x 73, dt 0.05", medium},
       {"65 x 49, dt 0.05", coarse},
       {"129 x 97, dt 0.1", slow},
       {"129 x 97, dt 0.025", quick},
       {"129 x 97, towed grid", towed},
       {"129 x 110, far field at 60 D", r60},
       {"129 x 123, far field at 120 D", r120},
       {"129 x 136, far field at 240 D", r240}});
}

}  // namespace
}  // namespace carena
