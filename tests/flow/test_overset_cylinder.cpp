// Circular cylinder at Re 100 on overset grids (issue 7), end to end through `carena run`:
// the body O-grid in a Cartesian background (cases/overset_cylinder_re100.toml) and the same
// with a wake refinement box between them (three nested levels,
// cases/overset_cylinder_re100_nested.toml), against the single O-grid of issue 3
// (cases/cylinder_re100.toml) run here as well.
//
// Full form (CARENA_VALIDATE_FULL=1): the shipped cases, t = 150, figures from t = 90. Required
// (issue 7): St and mean Cd of the two-level case within 1 % of the single O-grid's; the
// three-level case within 1 % of the two-level one; no orphans. Measured (23 Dec, one core):
// single 129 x 97 St 0.1639, Cd 1.3273; two levels St 0.1629, Cd 1.3189 (-0.6 %, -0.6 %);
// three levels St 0.1640, Cd 1.3255 (+0.7 %, +0.5 % against two).
//
// Short form (CI): the single O-grid, two levels and three (CARENA_OVERSET_NESTED_SHORT=0 leaves
// the three out). Every grid with half the points in each direction (the single O-grid's
// short form, 65 x 49), t = 100, figures from t = 60. Measured (23 Dec): single St 0.1563,
// Cd 1.2840; two levels St 0.1556, Cd 1.2778 (-0.45 %, -0.49 %); three levels (24 Dec) St
// 0.15819, Cd 1.29861, 0 orphans (+1.66 %, +1.63 % against two: the coarse wake box, h = 0.3,
// resolves the near wake better than the coarse background there, h = 0.4 and more; 18 Dec,
// before the trapezoidal half-face flux at the wall, +1.7 %, +1.7 %). Bands: two levels within
// 1 % of the single O-grid (the band, met on the coarse grids too), three within 2.5 %
// of two (the measured departure times 1.5; the 1 % holds on the full grids, +0.7 %,
// +0.5 %, and is asserted there); a broken coupling moves St by tens of percent or stops the
// shedding.
//
// Mass imbalance of the fringes (interpolation does not conserve mass): measured 2.2e-3 (two)
// and 1.1e-2 (three, 24 Dec; 1.2e-2 on 18 Dec) of the through-flow on the short grids, 8.4e-4
// and 3.4e-3 on the shipped ones; it falls at second order with h. Bounds: 2e-2 short (1.8
// times the largest measured), 5e-3 full (1.5 times).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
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
  if (json.find("\"strouhal\"") != std::string::npos) {  // a run that shed
    r.strouhal = testing::summary_value(json, "strouhal");
    r.drag = testing::summary_value(json, "mean_drag_coefficient");
    r.lift = testing::summary_value(json, "lift_amplitude");
  }
  if (json.find("\"overset_orphans\"") != std::string::npos) {
    r.orphans = testing::summary_value(json, "overset_orphans");
    r.receptors = testing::summary_value(json, "overset_receptors");
    r.imbalance = testing::summary_value(json, "fringe_imbalance_max");
  }
  r.output = dir;
  std::printf(
      "%s: St %.4f, mean Cd %.4f, lift amplitude %.4f, %.0f receptors, %.0f orphans, "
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
  std::snprintf(buf, sizeof buf,
                "| %s | %.4f (%+.2f %%) | %.4f (%+.2f %%) | %.4f | %.0f | %.2e |\n", what.c_str(),
                r.strouhal, 100.0 * (r.strouhal / ref.strouhal - 1.0), r.drag,
                100.0 * (r.drag / ref.drag - 1.0), r.lift, r.orphans, r.imbalance);
  return buf;
}

void report(const std::string& intro, const Result& single, const Result& two,
            const Result& three) {
  std::string md =
      "### Overset cylinder, Re 100 (issue 7)\n\n" + intro +
      "\n\n| grids | St (vs single) | mean Cd (vs single) | lift amplitude | orphans | "
      "fringe imbalance |\n|---|---|---|---|---|---|\n";
  md += row("single O-grid", single, single);
  md += row("O-grid in background", two, single);
  md += row("O-grid in wake box in background", three, single);
  md += "\n![force coefficients, two levels](overset_cylinder_forces.png)\n";
  const fs::path dir = testing::write_validation_section("overset_cylinder", md);
  if (!dir.empty()) {
    fs::copy_file(two.output / "forces.png", dir / "overset_cylinder_forces.png",
                  fs::copy_options::overwrite_existing);
  }
}

TEST(OversetCylinder, Re100MatchesTheSingleOGrid) {
  if (!testing::full_validation()) {
    const Result single =
        run(shipped("cylinder_re100.toml"), "short_single",
            {"grid.ogrid.ni=65", "grid.ogrid.nj=49", "grid.ogrid.first_spacing=0.02 m",
             "flow.t_end=100", "flow.forces.average_from=60 s"});
    const Result two = run(test_case("overset_cylinder_short.toml"), "short_two", {});
    EXPECT_EQ(two.orphans, 0.0);
    EXPECT_GT(two.receptors, 0.0);
    EXPECT_LT(two.imbalance, 2e-2);
    EXPECT_NEAR(two.strouhal, single.strouhal, 0.01 * single.strouhal);
    EXPECT_NEAR(two.drag, single.drag, 0.01 * single.drag);
    // three levels (tests/flow/cases/overset_cylinder_nested_short.toml, about a minute; CI
    // runs it; CARENA_OVERSET_NESTED_SHORT=0 leaves it out)
    Result three = two;
    if (const char* v = std::getenv("CARENA_OVERSET_NESTED_SHORT"); !v || std::string(v) != "0") {
      three = run(test_case("overset_cylinder_nested_short.toml"), "short_three", {});
      EXPECT_EQ(three.orphans, 0.0);
      EXPECT_LT(three.imbalance, 2e-2);
      EXPECT_NEAR(three.strouhal, two.strouhal, 0.025 * two.strouhal);
      EXPECT_NEAR(three.drag, two.drag, 0.025 * two.drag);
    }
    report(
        "Short form: every grid with half the points of the shipped cases in each direction, "
        "t = 100, figures from t = 60; bands: two levels within 1 % of the single O-grid, "
        "three within 2.5 % of two (with CARENA_OVERSET_NESTED_SHORT=0 the three-level row "
        "repeats the two-level one) (justified in tests/flow/test_overset_cylinder.cpp).",
        single, two, three);
    return;
  }
  const Result single = run(shipped("cylinder_re100.toml"), "single", {});
  const Result two = run(shipped("overset_cylinder_re100.toml"), "two", {});
  const Result three = run(shipped("overset_cylinder_re100_nested.toml"), "three", {});
  for (const Result* r : {&two, &three}) {
    EXPECT_EQ(r->orphans, 0.0);
    EXPECT_GT(r->receptors, 0.0);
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

/// Mean Cx over the averaging window and the ripple of Cx over the run's last 5 s (twice the
/// largest departure from the straight line fitted to it: the drag still falls there).
struct StartUp {
  double drag = 0.0, ripple = 0.0, uncovered = 0.0;
  fs::path output;
};

/// (t, coefficient) from a run's forces.csv: step, t, 12 force and moment columns, Cx, Cy, Cz
/// (`column` 14, 15, 16).
std::vector<std::pair<double, double>> coefficient_history(const fs::path& output, int column) {
  std::ifstream f(output / "forces.csv");
  std::string line;
  std::getline(f, line);
  std::vector<std::pair<double, double>> out;
  while (std::getline(f, line)) {
    std::vector<double> v;
    std::size_t at = 0;
    while (at <= line.size()) {
      const std::size_t comma = std::min(line.find(',', at), line.size());
      v.push_back(std::stod(line.substr(at, comma - at)));
      at = comma + 1;
    }
    out.emplace_back(v[1], v[static_cast<std::size_t>(column)]);
  }
  return out;
}

StartUp start_up(const fs::path& case_file, const std::string& tag) {
  const Result r = run(case_file, tag, {});
  std::ifstream in(r.output / "summary.json");
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  StartUp s;
  s.drag = testing::summary_value(json, "mean_Cx");
  s.uncovered = testing::summary_value(json, "overset_uncovered_points");
  s.output = r.output;
  const auto cx = coefficient_history(r.output, 14);
  double n = 0.0, st = 0.0, sc = 0.0, stt = 0.0, stc = 0.0;
  const double from = cx.back().first - 5.0;
  for (const auto& [t, c] : cx) {
    if (t < from) continue;
    n += 1.0;
    st += t;
    sc += c;
    stt += t * t;
    stc += t * c;
  }
  const double slope = (n * stc - st * sc) / (n * stt - st * st);
  const double level = (sc - slope * st) / n;
  for (const auto& [t, c] : cx)
    if (t >= from) s.ripple = std::max(s.ripple, 2.0 * std::abs(c - level - slope * t));
  std::printf("%s: mean Cx %.5f, Cx ripple over the last 5 s %.4f, %.0f points uncovered\n",
              tag.c_str(), s.drag, s.ripple, s.uncovered);
  return s;
}

// The body O-grid towed at 1 m/s through fluid at rest, assembled again every step, against the
// same cylinder fixed in a stream on the same background (tests/flow/cases/
// overset_cylinder_towed*.toml, overset_cylinder_start*.toml): an impulsive start before the
// wake sheds (t = 10 short, 30 full), mean Cx from t = 3 (short) or 10 (full). Seen from the
// body the two are the same flow. Required: mean Cx within 0.5 % (the moving-grid band of
// issue 3). Measured: short (23 Dec) towed 1.27732, fixed 1.27767 (-0.027 %); full (18 Dec,
// before the trapezoidal half-face flux at the wall) 1.12870, 1.12915 (-0.040 %). The towed drag
// ripples as the body crosses the background's cells (0.16 % of Cx about its trend on the full
// grids; on the short run the trend's curvature dominates). With the background's upstream boundary
// 5 D ahead of the body at the end (a 35 m long background), the towed drag fell 3 % below the
// fixed one: the path needs room.
TEST(OversetCylinder, TowedBodyGridMatchesTheFixedOne) {
  const bool full = testing::full_validation();
  const std::string suffix = full ? "" : "_short";
  const StartUp towed =
      start_up(test_case("overset_cylinder_towed" + suffix + ".toml"), "towed" + suffix);
  const StartUp fixed =
      start_up(test_case("overset_cylinder_start" + suffix + ".toml"), "start" + suffix);
  EXPECT_NEAR(towed.drag, fixed.drag, 0.005 * fixed.drag);
  EXPECT_GT(towed.uncovered, 0.0);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "### Overset cylinder towed through fluid at rest (issue 7)\n\n"
                "%s form: the body O-grid towed at 1 m/s through a background at rest, assembled "
                "again every step, against the cylinder fixed in a stream on the same background; "
                "impulsive start to t = %s, mean Cx from t = %s. Required: within 0.5 %%.\n\n"
                "| run | mean Cx | Cx ripple, last 5 s | points uncovered |\n"
                "|---|---|---|---|\n| towed | %.5f (%+.3f %%) | %.4f | %.0f |\n"
                "| fixed | %.5f | %.4f | - |\n",
                full ? "Full" : "Short", full ? "30" : "10", full ? "10" : "3", towed.drag,
                100.0 * (towed.drag / fixed.drag - 1.0), towed.ripple, towed.uncovered, fixed.drag,
                fixed.ripple);
  testing::write_validation_section("overset_cylinder_towed", buf);
}

// The shedding cylinder's O-grid towed at 1 m/s through fluid at rest for 150 D
// (cases/overset_cylinder_towed_re100.toml, assembled every step, lagged), against the single
// O-grid of issue 3 (cases/cylinder_re100.toml, the same cells) with its far field moved out to
// 480 D from the axis (rows added outside; its domain study in test_cylinder.cpp). Full form
// only: the towed run takes about 40 minutes on one core.
//
// Why the unconfined single O-grid: a fixed body's far field imposes the undisturbed stream where
// it flows in and p = 0 where it flows out, which neglects the body's own far-field disturbance
// (in 2D it decays as 1/r). The 30 D O-grid's Cd is 1.4 % above its limit (30, 60, 120, 240,
// 480 D: 1.3273, 1.3157, 1.3106, 1.3090, 1.3086), and a fixed body's Cartesian background moves
// by up to 1.7 % with where its inflow and side faces sit (docs/overset.md, the far field; that
// condition the likely cause, not shown).
// The towed body's far field is at rest and imposes no velocity (p = 0 everywhere), 105 to 165 D
// from the body; its sides at 30 D or 120 D moved Cd by 0.015 %. Like is compared with like when
// the single O-grid's far field is converged too. Required (issue 7): St and mean Cd within 1 %.
// Measured (23 and 24 Dec, one core): towed St 0.16284, Cd 1.31152 (0 orphans); single O-grid at
// 480 D St 0.16235, Cd 1.30865: +0.30 %, +0.22 %. (Against the 30 D O-grid: -0.6 %, -1.2 %.)
TEST(OversetCylinder, TowedSheddingMatchesTheUnconfinedSingleOGrid) {
  if (!testing::full_validation()) {
    GTEST_SKIP() << "full form only (CARENA_VALIDATE_FULL=1): the towed run takes 40 minutes";
  }
  const Result single = run(shipped("cylinder_re100.toml"), "single_480D",
                            {"grid.ogrid.outer_radius=480 m", "grid.ogrid.nj=149"});
  const Result towed = run(shipped("overset_cylinder_towed_re100.toml"), "towed_shedding", {});
  EXPECT_EQ(towed.orphans, 0.0);
  EXPECT_GT(towed.receptors, 0.0);
  EXPECT_NEAR(towed.strouhal, single.strouhal, 0.01 * single.strouhal);
  EXPECT_NEAR(towed.drag, single.drag, 0.01 * single.drag);
  char buf[768];
  std::snprintf(buf, sizeof buf,
                "### Overset cylinder towed through fluid at rest, shedding (issue 7)\n\n"
                "Full form: cases/overset_cylinder_towed_re100.toml (the body O-grid towed 150 D, "
                "assembled every step) against the single O-grid of cases/cylinder_re100.toml "
                "with its far field at 480 D (the towed body's far field imposes no velocity and "
                "lies 105 to 165 D away; docs/overset.md). Required: within 1 %%.\n\n"
                "| run | St | mean Cd | lift amplitude | orphans |\n|---|---|---|---|---|\n"
                "| single O-grid, 480 D | %.5f | %.5f | %.4f | - |\n"
                "| towed | %.5f (%+.2f %%) | %.5f (%+.2f %%) | %.4f | %.0f |\n",
                single.strouhal, single.drag, single.lift, towed.strouhal,
                100.0 * (towed.strouhal / single.strouhal - 1.0), towed.drag,
                100.0 * (towed.drag / single.drag - 1.0), towed.lift, towed.orphans);
  testing::write_validation_section("overset_cylinder_towed_shedding", buf);
}

/// rms of the second difference of Cy from step to step after t = `from`,
/// c(k+1) - 2 c(k) + c(k-1): it cancels a smooth trend to O(dt^2) but keeps an iteration error
/// that alternates from step to step (4 times its amplitude).
double side_force_jitter(const fs::path& output, double from) {
  const auto cy = coefficient_history(output, 15);
  double sum = 0.0, n = 0.0;
  for (std::size_t k = 1; k + 1 < cy.size(); ++k) {
    if (cy[k - 1].first < from) continue;
    const double d2 = cy[k + 1].second - 2.0 * cy[k].second + cy[k - 1].second;
    sum += d2 * d2;
    n += 1.0;
  }
  return n > 0.0 ? std::sqrt(sum / n) : 0.0;
}

// The conservative correction of the fringe fluxes (flow.overset.conservative) on the fixed
// cylinder's impulsive start of the towed comparison (overset_cylinder_start*.toml, before the
// wake sheds), against the same run without it. Required (issue 7): the net mass flux through
// the inner fringes below 1e-6 of their through-flow at every step. In a conservative run that
// figure is zero by construction (each region's faces take the flux that cancels their sum), so
// its check guards the bookkeeping only (a region without faces); what the correction removes
// is the imbalance before it. Measured (24 Dec, short form): 8.1e-20 with it; 1.2e-3 without
// it; mean Cx 1.27822 against 1.27767 (+0.043 %), at 2.80 outer iterations a step against 2.54.
// The closed faces' fluxes lag the coupling by an outer iteration; unrelaxed
// (fringe_relaxation = 1) they carried an alternating mode that the momentum residual does not
// show, and the side force jittered from step to step (its amplitude 8e-4 was read as St 5.66):
// rms second difference of Cy 7.6e-4 unrelaxed, 1.7e-7 relaxed by 0.5, 1.3e-8 uncorrected.
// Full form (24 Dec, t = 0..30 on the towed case's background): imbalance 3.9e-20 with it,
// 3.3e-4 without; mean Cx 1.13302 against 1.13223 (+0.070 %) at 2.78 outer iterations a step
// against 2.23 (5.37 unrelaxed); jitter 7.8e-5 unrelaxed, 7.4e-8 relaxed, 3.0e-8 uncorrected.
// Bands: the uncorrected imbalance above 1e-4 (there is something to correct, and the report
// sees it); mean Cx within 0.25 % of the uncorrected run's (the correction moves the fringe
// fluxes by at most the uncorrected imbalance, 1.2e-3 of the through-flow: twice that); the
// jitter below 1e-5 relaxed (60 and 135 times the measured), and the unrelaxed one above 100
// times the relaxed one (4400 and 1050 measured): that assert records the defect the
// relaxation removes, in a setting that is not the default, so that the relaxation is what
// the test sees (a cure of the mode by other means would have to lower it).
TEST(OversetCylinder, ConservativeCorrectionBalancesTheFringesAndKeepsTheDrag) {
  const std::string suffix = testing::full_validation() ? "" : "_short";
  const fs::path file = test_case("overset_cylinder_start" + suffix + ".toml");
  const Result plain = run(file, "plain" + suffix, {});
  const Result corrected = run(file, "conservative" + suffix, {"flow.overset.conservative=true"});
  const Result unrelaxed =
      run(file, "conservative_unrelaxed" + suffix,
          {"flow.overset.conservative=true", "flow.overset.fringe_relaxation=1"});
  const auto value = [](const Result& r, const std::string& key) {
    std::ifstream in(r.output / "summary.json");
    const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return testing::summary_value(json, key);
  };
  const double uncorrected = value(corrected, "fringe_imbalance_uncorrected_max");
  const double drag = value(corrected, "mean_Cx"), plain_drag = value(plain, "mean_Cx");
  const double outer = value(corrected, "mean_outer_iterations");
  const double outer_plain = value(plain, "mean_outer_iterations");
  const double outer_unrelaxed = value(unrelaxed, "mean_outer_iterations");
  const double from = 3.0;  // past the impulsive start's first transient
  const double jitter = side_force_jitter(corrected.output, from);
  const double jitter_plain = side_force_jitter(plain.output, from);
  const double jitter_unrelaxed = side_force_jitter(unrelaxed.output, from);
  std::printf("side-force jitter: conservative %.2e, unrelaxed %.2e, plain %.2e\n", jitter,
              jitter_unrelaxed, jitter_plain);
  EXPECT_EQ(corrected.orphans, 0.0);
  EXPECT_LT(corrected.imbalance, 1e-6);
  EXPECT_LT(unrelaxed.imbalance, 1e-6);
  EXPECT_GT(uncorrected, 1e-4);
  EXPECT_GT(plain.imbalance, 1e-4);
  EXPECT_NEAR(drag, plain_drag, 0.0025 * plain_drag);
  EXPECT_LT(jitter, 1e-5);
  EXPECT_GT(jitter_unrelaxed, 100.0 * jitter);
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "### Conservative fringe correction, overset cylinder (issue 7)\n\n"
                "%s form: the fixed cylinder's impulsive start on the towed case's background, "
                "with and without `flow.overset.conservative` (relaxed by the default "
                "`fringe_relaxation` 0.5, and unrelaxed). Required: the net mass flux through "
                "the inner fringes below 1e-6 of their through-flow.\n\n"
                "| run | fringe imbalance, max over the steps | before the correction | mean Cx | "
                "outer iterations a step | rms second difference of Cy after t = 3 |\n"
                "|---|---|---|---|---|---|\n"
                "| conservative | %.2e | %.2e | %.5f (%+.3f %%) | %.2f | %.1e |\n"
                "| conservative, unrelaxed | %.2e | - | - | %.2f | %.1e |\n"
                "| plain | %.2e | - | %.5f | %.2f | %.1e |\n",
                suffix.empty() ? "Full" : "Short", corrected.imbalance, uncorrected, drag,
                100.0 * (drag / plain_drag - 1.0), outer, jitter, unrelaxed.imbalance,
                outer_unrelaxed, jitter_unrelaxed, plain.imbalance, plain_drag, outer_plain,
                jitter_plain);
  testing::write_validation_section("overset_cylinder_conservative", buf);
}

}  // namespace
}  // namespace carena
