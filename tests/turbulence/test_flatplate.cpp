// Zero-pressure-gradient flat plate at Re 5e6 per unit length with Menter SST (the NASA TMR case
// 2DZP; cases/flatplate_sst.toml) run end to end through `carena run`; Cf at x = 0.97 and the
// plate's drag coefficient come from summary.json, the CFL3D values from
// data/nasa_tmr_flatplate_sst.csv.
//
// Full form (CARENA_VALIDATE_FULL=1): the family levels 2, 1, 0 (69 x 49, 137 x 97, 273 x 193
// points, each coarser grid the finer one with every other line removed: r_G = 2). The issue's
// test: Cf(0.97) on the finest grid within 2 % of CFL3D's on the TMR's finest grid (545 x 385),
// and the three-grid study of Stern et al. (2001), analysis::grid_uncertainty, with the observed
// order and U_G reported and the convergence required to be monotonic. p_th = 2 is the momentum
// equations' order; the turbulence equations are advected at first order, as CFL3D's are by
// default, so the formal order of the whole is lower: taking 2 gives the larger (more
// conservative) U_G when the observed order falls below it.
//
// Short form (CI): level 1 (137 x 97, the TMR's medium size) alone, held to the 2 % of
// the finest-grid CFL3D value: stricter than the issue asks, since a coarser grid carries more
// discretization error (CFL3D's own 137 x 97 value is 0.97 % below its finest). The drag
// coefficient, which the issue does not ask for, is held to the same 2 % of CFL3D's finest
// (its own 137 x 97 value is 0.96 % below).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/grid_uncertainty.hpp"
#include "core/runner.hpp"
#include "io/plot.hpp"
#include "support/summary.hpp"
#include "support/validation.hpp"

namespace carena {
namespace {

namespace fs = std::filesystem;

struct Cfl3d {
  std::vector<double> cells, cd, cf;
};

/// data/nasa_tmr_flatplate_sst.csv, finest grid first.
Cfl3d read_reference() {
  std::ifstream in(fs::path(CARENA_SOURCE_DIR) / "data" / "nasa_tmr_flatplate_sst.csv");
  Cfl3d r;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'n') continue;
    std::stringstream ss(line);
    std::string a, h, cd, cf;
    std::getline(ss, a, ',');
    std::getline(ss, h, ',');
    std::getline(ss, cd, ',');
    std::getline(ss, cf, ',');
    r.cells.push_back(std::stod(a));
    r.cd.push_back(std::stod(cd));
    r.cf.push_back(std::stod(cf));
  }
  return r;
}

struct Plate {
  int level = 0;
  double cf = 0.0, cd = 0.0, cells = 0.0;
  double orphans = 0.0;
  std::vector<double> x, cf_x;  ///< the Cf distribution along the plate
  fs::path output;
};

Plate run(int level, const std::string& case_name = "flatplate_sst") {
  RunOptions o;
  o.case_file = fs::path(CARENA_SOURCE_DIR) / "cases" / (case_name + ".toml");
  const bool single = case_name == "flatplate_sst";
  o.output = fs::path(CARENA_BINARY_DIR) / "test-output" / "flatplate" /
             (single ? "level" + std::to_string(level) : case_name);
  o.overwrite = true;
  if (single) o.overrides = {"grid.plate.level=" + std::to_string(level)};
  const fs::path dir = run_case(o);
  std::ifstream in(dir / "summary.json");
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Plate p;
  p.level = level;
  p.cf = testing::summary_value(json, "cf_at_x_0.97");
  p.cd = testing::summary_value(json, "last_Cx");
  if (!single) p.orphans = testing::summary_value(json, "overset_orphans");
  p.output = dir;
  const int stride = 1 << level;
  p.cells = (224.0 + 48.0) / stride * 192.0 / stride;
  std::ifstream csv(dir / "wall_distribution.csv");
  std::string line;
  std::getline(csv, line);  // header
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    std::vector<double> v;
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    if (v.size() >= 5 && v[0] > 0.0) {
      p.x.push_back(v[0]);
      p.cf_x.push_back(v[4]);
    }
  }
  std::printf("level %d: Cf(0.97) %.5e, Cd %.5e\n", level, p.cf, p.cd);
  return p;
}

std::string row(const Plate& p, const Cfl3d& ref) {
  char buf[320];
  // CFL3D's grid of the same size (level 0 is the TMR's second finest)
  const auto m = static_cast<std::size_t>(p.level) + 1;
  std::snprintf(buf, sizeof buf, "| %d x %d | %.0f | %.5e | %.5e | %.5e | %.5e |\n",
                (224 + 48) / (1 << p.level) + 1, 192 / (1 << p.level) + 1, p.cells, p.cf,
                m < ref.cf.size() ? ref.cf[m] : std::nan(""), p.cd,
                m < ref.cd.size() ? ref.cd[m] : std::nan(""));
  return buf;
}

void report(const std::string& intro, const std::vector<Plate>& runs, const Cfl3d& ref,
            const std::string& study) {
  std::string md = "### Flat plate, Re 5e6 per unit length, SST (NASA TMR 2DZP)\n\n" + intro +
                   "\n\n| grid | cells | Cf(0.97) | CFL3D, same size | Cd | CFL3D, same size |\n"
                   "|---|---|---|---|---|---|\n";
  for (const Plate& p : runs) md += row(p, ref);
  char buf[200];
  std::snprintf(buf, sizeof buf, "| CFL3D, 545 x 385 | %.0f | %.5e | | %.5e | |\n\n", ref.cells[0],
                ref.cf[0], ref.cd[0]);
  md += buf + study + "\n![skin friction](flatplate_sst_cf.png)\n";
  const fs::path dir = testing::write_validation_section("turbulence_flatplate", md);
  if (dir.empty()) return;
  io::Panel cf;
  cf.title = "Skin friction along the plate";
  cf.xlabel = "x [m]";
  cf.ylabel = "Cf";
  for (const Plate& p : runs) {
    io::Series s;
    s.label = "level " + std::to_string(p.level);
    s.x = p.x;
    s.y = p.cf_x;
    cf.series.push_back(std::move(s));
  }
  cf.series.push_back({"CFL3D 545 x 385, x = 0.97", {0.97}, {ref.cf[0]}, "ko"});
  io::Panel conv;
  conv.title = "Cf at x = 0.97 against grid size";
  conv.xlabel = "h = sqrt(1 / cells)";
  conv.ylabel = "Cf(0.97)";
  io::Series ours{"carena", {}, {}, "o-"}, theirs{"CFL3D (TMR)", {}, {}, "s--"};
  for (const Plate& p : runs) {
    ours.x.push_back(std::sqrt(1.0 / p.cells));
    ours.y.push_back(p.cf);
  }
  for (std::size_t m = 0; m < ref.cf.size(); ++m) {
    theirs.x.push_back(std::sqrt(1.0 / ref.cells[m]));
    theirs.y.push_back(ref.cf[m]);
  }
  conv.series = {ours, theirs};
  io::plot_png(dir / "flatplate_sst_cf.png", {cf, conv}, "Flat plate, SST");
}

/// Level 1 of the single grid, run once for the tests that need it.
const Plate& medium_plate() {
  static const Plate p = run(1);
  return p;
}

TEST(FlatPlateSst, SkinFrictionAgainstCfl3dOnTheTmrGrids) {
  const Cfl3d ref = read_reference();
  ASSERT_EQ(ref.cf.size(), 5u) << "data/nasa_tmr_flatplate_sst.csv: five grids expected";
  const double cf_finest = ref.cf[0], cd_finest = ref.cd[0];
  if (!testing::full_validation()) {
    const Plate& medium = medium_plate();
    EXPECT_NEAR(medium.cf, cf_finest, 0.02 * cf_finest);
    EXPECT_NEAR(medium.cd, cd_finest, 0.02 * cd_finest);
    report(
        "Short form: the 137 x 97 grid (level 1) alone; Cf(0.97) and Cd within 2 % of CFL3D "
        "on its finest grid (justified in tests/turbulence/test_flatplate.cpp).",
        {medium}, ref, "");
    return;
  }
  const Plate fine = run(0), medium = medium_plate(), coarse = run(2);
  EXPECT_NEAR(fine.cf, cf_finest, 0.02 * cf_finest);
  const auto u = analysis::grid_uncertainty(fine.cf, medium.cf, coarse.cf, 2.0, 2.0);
  EXPECT_EQ(u.convergence, analysis::GridConvergence::Monotonic)
      << "R_G = " << u.ratio << " (" << analysis::to_string(u.convergence) << ")";
  const auto ud = analysis::grid_uncertainty(fine.cd, medium.cd, coarse.cd, 2.0, 2.0);
  char buf[900];
  std::snprintf(
      buf, sizeof buf,
      "Three-grid study (Stern et al. 2001, r_G = 2, p_th = 2):\n\n"
      "| | R_G | p_G | C_G | delta*_RE | U_G | U_G / S1 | S_C |\n"
      "|---|---|---|---|---|---|---|---|\n"
      "| Cf(0.97) | %.3f | %.2f | %.3f | %.3e | %.3e | %.2f %% | %.5e |\n"
      "| Cd | %.3f | %.2f | %.3f | %.3e | %.3e | %.2f %% | %.5e |\n\n"
      "Cf(0.97) on the finest grid is %.2f %% from CFL3D's finest value (2 %% "
      "allowed); the convergence is %s.\n",
      u.ratio, u.order, u.correction_factor, u.error_estimate, u.uncertainty,
      100.0 * u.uncertainty / fine.cf, u.corrected, ud.ratio, ud.order, ud.correction_factor,
      ud.error_estimate, ud.uncertainty, 100.0 * ud.uncertainty / fine.cd, ud.corrected,
      100.0 * (fine.cf - cf_finest) / cf_finest, analysis::to_string(u.convergence).c_str());
  std::printf("%s", buf);
  report(
      "Full form: cases/flatplate_sst.toml on levels 0, 1, 2 of its family (273 x 193, "
      "137 x 97, 69 x 49 points; y+ of the first point about 0.2, 0.4, 0.8 at x = 1).",
      {fine, medium, coarse}, ref, buf);
}

// SST on overset grids (cases/flatplate_sst_overset.toml): the wall-resolving plate grid, 0.06 m
// high and ending in an overset boundary, inside a coarse grid of the whole domain that does not
// resolve the wall. Near the wall the near grid has the single grid's level-1 points (the same
// streamwise points and wall spacing; 73 points to 0.06 m where the single grid has 97 to 1 m),
// and the fringe lies outside the boundary layer (3.5 thicknesses at the trailing edge), so
// what the overset coupling may change is the outer flow alone: Cf(0.97), the drag and the Cf
// distribution must be the single grid's to 0.2 %, a sixth of the 1.3 % that one grid level
// changes Cf(0.97) by (measured 2026-12-18: +0.015 % and +0.018 %). No orphans.
TEST(FlatPlateSst, OversetNearWallGridGivesTheSingleGridSkinFriction) {
  const Plate& single = medium_plate();
  const Plate overset = run(1, "flatplate_sst_overset");
  EXPECT_EQ(overset.orphans, 0.0);
  EXPECT_NEAR(overset.cf, single.cf, 2e-3 * single.cf);
  EXPECT_NEAR(overset.cd, single.cd, 2e-3 * single.cd);
  ASSERT_EQ(overset.x.size(), single.x.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < single.x.size(); ++i) {
    EXPECT_NEAR(overset.x[i], single.x[i], 1e-12);
    if (single.x[i] < 0.05) continue;  // the leading edge's singularity
    worst = std::max(worst, std::abs(overset.cf_x[i] / single.cf_x[i] - 1.0));
  }
  EXPECT_LT(worst, 2e-3);
  char buf[600];
  std::snprintf(buf, sizeof buf,
                "Overset (cases/flatplate_sst_overset.toml: the plate grid to 0.06 m inside a "
                "coarse grid that does not resolve the wall) against the single grid, level 1: "
                "Cf(0.97) %.5e against %.5e (%+.3f %%), Cd %.5e against %.5e (%+.3f %%), Cf "
                "along the plate (x > 0.05) within %.3f %%; 0.2 %% allowed.\n",
                overset.cf, single.cf, 100.0 * (overset.cf / single.cf - 1.0), overset.cd,
                single.cd, 100.0 * (overset.cd / single.cd - 1.0), 100.0 * worst);
  std::printf("%s", buf);
  (void)testing::write_validation_section(
      "turbulence_flatplate_overset",
      std::string("### Flat plate, SST on overset grids\n\n") + buf);
}

}  // namespace
}  // namespace carena
