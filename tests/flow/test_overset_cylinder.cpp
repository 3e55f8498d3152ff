// Circular cylinder at Re 100 on overset grids (issue 7), end to end through `carena run`:
// the body O-grid in a Cartesian background (cases/overset_cylinder_re100.toml) and the same
// with a wake refinement box between them (three nested levels,
// cases/overset_cylinder_re100_nested.toml), against the single O-grid of issue 3
// (cases/cylinder_re100.toml) run here as well.
//
// Full form (CARENA_VALIDATE_FULL=1): the shipped cases, t = 150, figures from t = 90. Required
// (issue 7): St and mean Cd of the two-level case within 1 % of the single O-grid's; the
// three-level case within 1 % of the two-level one; no orphans. Measured (18 Dec, one core):
// single 129 x 97 St 0.1640, Cd 1.3228; two levels St 0.1629, Cd 1.3143 (-0.7 %, -0.6 %);
// three levels St 0.1640, Cd 1.3207 (+0.7 %, +0.5 % against two).
//
// Short form (CI): every grid with half the points in each direction (the single O-grid's
// short form, 65 x 49), t = 100, figures from t = 60. Measured (18 Dec): single St 0.1565,
// Cd 1.2680; two levels St 0.1558, Cd 1.2625 (-0.45 %, -0.43 %); three levels St 0.1585,
// Cd 1.2835 (+1.7 %, +1.7 % against two: the coarse wake box, h = 0.3, resolves the near wake
// better than the coarse background there). Bands: two levels within 1 % of the single O-grid
// (the band, met on the coarse grids too), three within 2.5 % of two (the measured
// departure times 1.5); a broken coupling moves St by tens of percent or stops the shedding.
//
// Mass imbalance of the fringes (interpolation does not conserve mass): measured 2.2e-3 (two)
// and 1.2e-2 (three) of the through-flow on the short grids, 8.5e-4 and 3.3e-3 on the shipped
// ones; it falls at second order with h. Bounds: 1.5 times the measured, 2e-2 short, 5e-3 full.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "core/runner.hpp"
#include "support/summary.hpp"
#include "support/validation.hpp"

namespace carena {
namespace {

namespace fs = std::filesystem;

struct Result {
  double strouhal = 0.0, drag = 0.0, lift = 0.0, orphans = 0.0, receptors = 0.0, imbalance = 0.0;
  fs::path output;
};

Result run(const fs::path& case_file, const std::string& tag, std::vector<std::string> overrides) {
  RunOptions o;
  o.case_file = case_file;
  o.output = fs::path(CARENA_BINARY_DIR) / "test-output" / "overset_cylinder" / tag;
  o.overwrite = true;
  o.overrides = std::move(overrides);
  const fs::path dir = run_case(o);
  std::ifstream in(dir / "summary.json");
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Result r;
  r.strouhal = testing::summary_value(json, "strouhal");
  r.drag = testing::summary_value(json, "mean_drag_coefficient");
  r.lift = testing::summary_value(json, "lift_amplitude");
  if (json.find("\"overset_orphans\"") != std::string::npos) {
    r.orphans = testing::summary_value(json, "overset_orphans");
    r.receptors = testing::summary_value(json, "overset_receptors");
    r.imbalance = testing::summary_value(json, "fringe_imbalance_max");
  }
  r.output = dir;
  std::printf("%s: St %.4f, mean Cd %.4f, lift amplitude %.4f, %.0f receptors, %.0f orphans, "
              "fringe imbalance %.2e\n",
              tag.c_str(), r.strouhal, r.drag, r.lift, r.receptors, r.orphans, r.imbalance);
  return r;
}

fs::path shipped(const std::string& name) {
  return fs::path(CARENA_SOURCE_DIR) / "cases" / name;
}
fs::path test_case(const std::string& name) {
  return fs::path(CARENA_SOURCE_DIR) / "tests" / "flow" / "cases" / name;
}

std::string row(const std::string& what, const Result& r, const Result& ref) {
  char buf[320];
  std::snprintf(buf, sizeof buf, "| %s | %.4f (%+.2f %%) | %.4f (%+.2f %%) | %.4f | %.0f | %.2e |\n",
                what.c_str(), r.strouhal, 100.0 * (r.strouhal / ref.strouhal - 1.0), r.drag,
                100.0 * (r.drag / ref.drag - 1.0), r.lift, r.orphans, r.imbalance);
  return buf;
}

void report(const std::string& intro, const Result& single, const Result& two,
            const Result& three) {
  std::string md = "### Overset cylinder, Re 100 (issue 7)\n\n" + intro +
                   "\n\n| grids | St (vs single) | mean Cd (vs single) | lift amplitude | orphans | "
                   "fringe imbalance |\n|---|---|---|---|---|---|\n";
  md += row("single O-grid", single, single);
  md += row("O-grid in background", two, single);
  md += row("O-grid in wake box in background", three, single);
  md += "\n![force coefficients, two levels](overset_cylinder_forces.png)\n";
  const fs::path dir = testing::write_validation_section("overset_cylinder", md);
  if (!dir.empty())
    fs::copy_file(two.output / "forces.png", dir / "overset_cylinder_forces.png",
                  fs::copy_options::overwrite_existing);
}

TEST(OversetCylinder, Re100MatchesTheSingleOGrid) {
  if (!testing::full_validation()) {
    const Result single =
        run(shipped("cylinder_re100.toml"), "short_single",
            {"grid.ogrid.ni=65", "grid.ogrid.nj=49", "grid.ogrid.first_spacing=0.02 m",
             "flow.t_end=100", "flow.forces.average_from=60 s"});
    const Result two = run(test_case("overset_cylinder_short.toml"), "short_two", {});
    const Result three = run(test_case("overset_cylinder_nested_short.toml"), "short_three", {});
    for (const Result* r : {&two, &three}) {
      EXPECT_EQ(r->orphans, 0.0);
      EXPECT_GT(r->receptors, 0.0);
      EXPECT_LT(r->imbalance, 2e-2);
    }
    EXPECT_NEAR(two.strouhal, single.strouhal, 0.01 * single.strouhal);
    EXPECT_NEAR(two.drag, single.drag, 0.01 * single.drag);
    EXPECT_NEAR(three.strouhal, two.strouhal, 0.025 * two.strouhal);
    EXPECT_NEAR(three.drag, two.drag, 0.025 * two.drag);
    report(
        "Short form: every grid with half the points of the shipped cases in each direction, "
        "t = 100, figures from t = 60; bands: two levels within 1 % of the single O-grid, "
        "three within 2.5 % of two (justified in tests/flow/test_overset_cylinder.cpp).",
        single, two, three);
    return;
  }
  const Result single = run(shipped("cylinder_re100.toml"), "single", {});
  const Result two = run(shipped("overset_cylinder_re100.toml"), "two", {});
  const Result three = run(shipped("overset_cylinder_re100_nested.toml"), "three", {});
  for (const Result* r : {&two, &three}) {
    EXPECT_EQ(r->orphans, 0.0);
    EXPECT_LT(r->imbalance, 5e-3);
  }
  EXPECT_NEAR(two.strouhal, single.strouhal, 0.01 * single.strouhal);
  EXPECT_NEAR(two.drag, single.drag, 0.01 * single.drag);
  EXPECT_NEAR(three.strouhal, two.strouhal, 0.01 * two.strouhal);
  EXPECT_NEAR(three.drag, two.drag, 0.01 * two.drag);
  report(
      "Full form: the shipped cases (single O-grid 129 x 97 to 30 D; O-grid 129 x 61 to 4 D in a "
      "121 x 121 background of 60 D x 60 D; the same with a 135 x 67 wake box), dt = 0.05, "
      "t = 150, figures from t = 90. Required: two levels within 1 % of the single O-grid in St "
      "and Cd, three levels within 1 % of two, no orphans.",
      single, two, three);
}

}  // namespace
}  // namespace carena
