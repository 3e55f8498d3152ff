// Grid sections of the case file: generation from TOML, and bad values reported with the
// file, line and key.
#include <gtest/gtest.h>

#include "core/case.hpp"
#include "core/error.hpp"
#include "grid/grid_case.hpp"
#include "grid/quality.hpp"

namespace carena::grid {
namespace {

Grid from_text(const std::string& text) {
  Case c = Case::from_string("[case]\njob = \"grid\"\n" + text, "test.toml");
  return generate_grid(c);
}

TEST(GridCase, OGridFromToml) {
  const Grid g =
      from_text("[grid]\ntype = \"ogrid\"\n[grid.ogrid]\nni = 33\nnj = 17\nfirst_spacing = 0.01\n");
  ASSERT_EQ(g.blocks.size(), 1u);
  EXPECT_EQ(g.blocks[0].dims(), (std::array<int, 3>{33, 17, 2}));
  EXPECT_TRUE(quality_report(g).valid());
}

TEST(GridCase, BoxFacesAndStretching) {
  const Grid g = from_text(
      "[grid]\ntype = \"box\"\n[grid.box]\nx = [0.0, 2.0]\nni = 9\nstretch_x = \"tanh\"\n"
      "side_x = \"both\"\nfirst_x = 0.05\nfaces = [\"wall\", \"wall\", \"symmetry\", "
      "\"symmetry\", \"periodic\", \"periodic\"]\n");
  const auto& b = g.blocks[0];
  EXPECT_NEAR(b.point(1, 0, 0).x(), 0.05, 1e-12);
  EXPECT_EQ(b.patches()[0].kind, BoundaryKind::Wall);
  EXPECT_EQ(b.patches()[5].kind, BoundaryKind::Periodic);
}

TEST(GridCase, FoilAndAnnulusFromToml) {
  const Grid f = from_text(
      "[grid]\ntype = \"foil\"\n[grid.foil]\nnaca = \"2412\"\nside_points = 33\nnj = 33\n"
      "wake_points = 17\n");
  EXPECT_EQ(f.blocks[0].ni(), 2 * 16 + 2 * 32 + 1);
  EXPECT_TRUE(quality_report(f).valid());
  const Grid a = from_text("[grid]\ntype = \"annulus\"\n[grid.annulus]\nni = 17\nnj = 5\nnk = 5\n");
  EXPECT_TRUE(quality_report(a).valid());
}

std::string error_of(const std::string& text) {
  try {
    from_text(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GridCase, BadValuesNameFileLineAndKey) {
  // Stretched without a first spacing: line 6 of the text (after the two [case] lines).
  std::string e = error_of("[grid]\ntype = \"box\"\n[grid.box]\nstretch_y = \"geometric\"\n");
  EXPECT_NE(e.find("test.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("grid.box.first_y"), std::string::npos) << e;
  e = error_of("[grid]\ntype = \"foil\"\n[grid.foil]\nnaca = \"00x2\"\n");
  EXPECT_NE(e.find("test.toml:6"), std::string::npos) << e;
  EXPECT_NE(e.find("grid.foil.naca"), std::string::npos) << e;
  e = error_of("[grid]\ntype = \"foil\"\n[grid.foil]\ntopology = \"cgrid\"\nclosed_te = false\n");
  EXPECT_NE(e.find("grid.foil.closed_te"), std::string::npos) << e;
  e = error_of(
      "[grid]\ntype = \"box\"\n[grid.box]\nfaces = [\"wal\", \"wall\", \"wall\", "
      "\"wall\", \"wall\", \"wall\"]\n");
  EXPECT_NE(e.find("did you mean 'wall'"), std::string::npos) << e;
  e = error_of("[grid]\ntype = \"ogrid\"\n[grid.ogrid]\nradius = 2.0\nouter_radius = 1.0\n");
  EXPECT_NE(e.find("grid.ogrid.outer_radius"), std::string::npos) << e;
  // Unknown keys and types are caught by the schema itself.
  EXPECT_THROW(from_text("[grid]\ntype = \"ogrid\"\n[grid.ogrid]\nradious = 1.0\n"), InputError);
  EXPECT_THROW(from_text("[grid]\ntype = \"sphere\"\n"), InputError);
}

const char* kOverset =
    "[grid]\ntype = \"overset\"\n"
    "[[grid.component]]\nname = \"background\"\ntype = \"box\"\n"
    "[grid.component.box]\nx = [-4.0, 4.0]\nni = 41\nstretch_x = \"geometric\"\n"
    "side_x = \"centre\"\nfirst_x = 0.1\ny = [-4.0, 4.0]\nnj = 33\nz = [0.0, 0.1]\n"
    "[[grid.component]]\nname = \"body\"\ntype = \"ogrid\"\npriority = 2\n"
    "overset_patches = [\"farfield\"]\n"
    "[grid.component.ogrid]\nouter_radius = 1.5\nni = 33\nnj = 9\nfirst_spacing = 0.02\n"
    "span = 0.1\n";

TEST(GridCase, OversetComponentsInOrderWithTheirRanks) {
  const Grid g = from_text(kOverset);
  ASSERT_EQ(g.blocks.size(), 2u);
  EXPECT_EQ(g.blocks[0].name(), "background");
  EXPECT_EQ(g.blocks[1].name(), "body");
  // the O-grid's far field became an overset boundary, its wall stayed
  std::size_t overset = 0, walls = 0;
  for (const auto& p : g.blocks[1].patches()) {
    overset += p.kind == BoundaryKind::Overset;
    walls += p.kind == BoundaryKind::Wall;
  }
  EXPECT_EQ(overset, 1u);
  EXPECT_EQ(walls, 1u);
  // clustered at the centre: the two middle cells have the first spacing, the ends are coarser
  const auto& b = g.blocks[0];
  EXPECT_NEAR(b.point(20, 0, 0).x(), 0.0, 1e-12);
  EXPECT_NEAR(b.point(21, 0, 0).x() - b.point(20, 0, 0).x(), 0.1, 1e-12);
  EXPECT_NEAR(b.point(20, 0, 0).x() - b.point(19, 0, 0).x(), 0.1, 1e-12);
  EXPECT_GT(b.point(40, 0, 0).x() - b.point(39, 0, 0).x(), 0.2);
  Case c = Case::from_string(std::string("[case]\njob = \"grid\"\n") + kOverset, "test.toml");
  const GridSpec spec = read_grid_spec(c);
  EXPECT_EQ(spec.priority, (std::vector<int>{0, 2}));
  EXPECT_NE(spec.group[0], spec.group[1]);
}

TEST(GridCase, OversetComponentErrorsNameTheKey) {
  std::string text = kOverset;
  std::string e = error_of(text.substr(0, text.find("[[grid.component]]\nname = \"body\"")));
  EXPECT_NE(e.find("two or more [[grid.component]]"), std::string::npos) << e;
  std::string dup = text;
  dup.replace(dup.find("\"body\""), 6, "\"background\"");
  e = error_of(dup);
  EXPECT_NE(e.find("grid.component.name"), std::string::npos) << e;
  EXPECT_NE(e.find("names another component"), std::string::npos) << e;
  std::string patch = text;
  patch.replace(patch.find("[\"farfield\"]"), 12, "[\"outer\"]");
  e = error_of(patch);
  EXPECT_NE(e.find("grid.component.overset_patches"), std::string::npos) << e;
  EXPECT_NE(e.find("cylinder, farfield"), std::string::npos) << e;
  std::string even = text;
  even.replace(even.find("ni = 41"), 7, "ni = 40");
  e = error_of(even);
  EXPECT_NE(e.find("odd number of points"), std::string::npos) << e;
}

}  // namespace
}  // namespace carena::grid
