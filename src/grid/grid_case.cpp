#include "grid/grid_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "core/case.hpp"
#include "core/error.hpp"
#include "core/schema.hpp"
#include "grid/annulus.hpp"
#include "grid/box.hpp"
#include "grid/foil_grid.hpp"
#include "grid/ogrid.hpp"
#include "grid/plate.hpp"

namespace carena::grid {

namespace {

const std::vector<std::string> kStretch{"uniform", "tanh", "geometric"};
const std::vector<std::string> kSide{"start", "end", "both", "centre"};

SectionSchema& add_axis(SectionSchema& s, const std::string& a, double lo, double hi, int n) {
  return s.add(KeySpec::reals(a, {lo, hi}, "m", a + " range [min, max]").length(2))
      .add(KeySpec::integer(a == "x" ? "ni" : (a == "y" ? "nj" : "nk"), n, "points along " + a)
               .range(2, 100000))
      .add(KeySpec::string("stretch_" + a, "uniform", "point distribution along " + a)
               .choices(kStretch))
      .add(KeySpec::string("side_" + a, "start", "where the points cluster along " + a)
               .choices(kSide))
      .add(KeySpec::real("first_" + a, 0.0, "m",
                         "first spacing along " + a + " (stretched distributions)")
               .range(0.0, 1e30));
}

SectionSchema box_schema() {
  SectionSchema s("grid.box", "Cartesian box: i along x, j along y, k along z.");
  add_axis(s, "x", 0.0, 1.0, 33);
  add_axis(s, "y", 0.0, 1.0, 33);
  add_axis(s, "z", 0.0, 1.0, 2);
  s.add(KeySpec::strings("faces", {"inflow", "outflow", "wall", "farfield", "symmetry", "symmetry"},
                         "kinds of the faces imin, imax, jmin, jmax, kmin, kmax")
            .length(6));
  return s;
}

SectionSchema grid_schema() {
  return SectionSchema("grid",
                       "Grid generation: `carena run` with [case] job = \"grid\", or "
                       "`carena grid generate`.")
      .add(
          KeySpec::string("type", "box", "generator; \"overset\": the blocks of [[grid.component]]")
              .choices({"box", "ogrid", "foil", "annulus", "plate", "overset"}))
      .add(KeySpec::real("min_scaled_jacobian", 1e-6, "-",
                         "points or cells with a scaled Jacobian at or below this are "
                         "invalid")
               .range(0.0, 1.0))
      .add(KeySpec::string("file", "grid.xyz", "Plot3D file written in the output folder"))
      .add(KeySpec::string("encoding", "unformatted", "Plot3D encoding")
               .choices({"unformatted", "formatted"}))
      .add(KeySpec::string("precision", "double", "Plot3D precision").choices({"double", "single"}))
      .add(KeySpec::string("byte_order", "little", "Plot3D byte order (unformatted)")
               .choices({"little", "big"}))
      .add(KeySpec::boolean("vtk", true, "also write grid.vtm (VTK XML) for ParaView"));
}

SectionSchema ogrid_schema() {
  return SectionSchema("grid.ogrid", "O-grid around a circular cylinder (2D, one cell thick).")
      .add(KeySpec::real("radius", 0.5, "m", "cylinder radius").above(0.0))
      .add(KeySpec::real("outer_radius", 10.0, "m", "far-field radius").above(0.0))
      .add(KeySpec::integer("ni", 129, "points around (seam point counted twice)").range(5, 100000))
      .add(KeySpec::integer("nj", 65, "points from the wall to the far field").range(2, 100000))
      .add(KeySpec::real("first_spacing", 1e-3, "m", "first-cell height at the wall").above(0.0))
      .add(KeySpec::reals("center", {0.0, 0.0}, "m", "centre (x, y)").length(2))
      .add(KeySpec::real("span", 1.0, "m", "extrusion length along z").above(0.0))
      .add(KeySpec::integer("nk", 2, "points along z").range(2, 100000));
}

SectionSchema foil_schema() {
  return SectionSchema("grid.foil", "O- or C-grid around a NACA 4-digit section.")
      .add(KeySpec::string("naca", "0012", "4-digit designation"))
      .add(KeySpec::string("topology", "cgrid", "grid topology").choices({"cgrid", "ogrid"}))
      .add(KeySpec::boolean("closed_te", true,
                            "closed trailing edge (coefficient -0.1036); false: blunt"))
      .add(KeySpec::real("chord", 1.0, "m", "chord length").above(0.0))
      .add(KeySpec::real("alpha", 0.0, "deg", "angle of attack, nose up toward +y")
               .range(-30.0, 30.0))
      .add(KeySpec::integer("side_points", 97, "points per side, trailing to leading edge")
               .range(3, 100000))
      .add(KeySpec::integer("base_cells", 8, "cells across a blunt trailing edge (O-grid)")
               .range(1, 10000))
      .add(KeySpec::integer("nj", 81, "points from the wall to the far field").range(3, 100000))
      .add(KeySpec::real("first_spacing", 1e-4, "m", "first-cell height at the wall").above(0.0))
      .add(KeySpec::real("farfield", 15.0, "-", "far-field radius in chords").above(1.0))
      .add(KeySpec::integer("wake_points", 49, "C-grid: points along each side of the cut")
               .range(3, 100000))
      .add(KeySpec::real("wake_length", 15.0, "-", "C-grid: cut length in chords").above(0.0))
      .add(KeySpec::real("span", 1.0, "m", "extrusion length along z").above(0.0))
      .add(KeySpec::integer("nk", 2, "points along z").range(2, 100000));
}

SectionSchema plate_schema() {
  return SectionSchema("grid.plate",
                       "Zero-pressure-gradient flat plate (NASA TMR 2DZP): the plate on y = 0 "
                       "from x = 0 to length, a symmetry plane ahead of it; a family of grids by "
                       "level (every 2^level-th point of the finest grid)")
      .add(KeySpec::real("upstream", 1.0 / 3.0, "m", "symmetry plane ahead of the leading edge")
               .above(0.0))
      .add(KeySpec::real("length", 2.0, "m", "plate length").above(0.0))
      .add(KeySpec::real("height", 1.0, "m", "domain height").above(0.0))
      .add(KeySpec::integer("ni_upstream", 49,
                            "finest grid: points from the inflow to the leading edge")
               .range(3, 100000))
      .add(
          KeySpec::integer("ni_plate", 225, "finest grid: points along the plate").range(3, 100000))
      .add(KeySpec::integer("nj", 193, "finest grid: points from the wall to the top")
               .range(3, 100000))
      .add(KeySpec::real("first_x", 5e-4, "m",
                         "finest grid: streamwise spacing on both sides of the leading "
                         "edge")
               .above(0.0))
      .add(KeySpec::string("stretch_y", "geometric", "wall-normal distribution")
               .choices({"geometric", "tanh"}))
      .add(KeySpec::real("first_y", 2e-6, "m", "finest grid: first spacing at the wall").above(0.0))
      .add(KeySpec::integer("level", 0,
                            "coarsening: every 2^level-th point of the finest grid in "
                            "each direction")
               .range(0, 10))
      .add(KeySpec::real("span", 0.1, "m", "extrusion length along z").above(0.0))
      .add(KeySpec::integer("nk", 2, "points along z").range(2, 100000));
}

SectionSchema annulus_schema() {
  return SectionSchema("grid.annulus",
                       "Annular cylinder around an axis: a propeller coupling region.")
      .add(KeySpec::real("inner_radius", 0.1, "m", "inner (hub) radius").above(0.0))
      .add(KeySpec::real("outer_radius", 0.6, "m", "outer radius").above(0.0))
      .add(KeySpec::real("length", 0.4, "m", "axial length").above(0.0))
      .add(KeySpec::integer("ni", 65, "points around (seam counted twice)").range(5, 100000))
      .add(KeySpec::integer("nj", 33, "radial points").range(2, 100000))
      .add(KeySpec::integer("nk", 33, "axial points").range(2, 100000))
      .add(KeySpec::reals("center", {0.0, 0.0, 0.0}, "m", "centre on the axis").length(3))
      .add(KeySpec::reals("axis", {1.0, 0.0, 0.0}, "-", "axis direction").length(3))
      .add(KeySpec::string("stretch_radial", "uniform", "radial distribution").choices(kStretch))
      .add(KeySpec::string("side_radial", "start", "where radial points cluster").choices(kSide))
      .add(KeySpec::real("first_radial", 0.0, "m", "first radial spacing").range(0.0, 1e30))
      .add(KeySpec::string("stretch_axial", "uniform", "axial distribution").choices(kStretch))
      .add(KeySpec::string("side_axial", "both", "where axial points cluster").choices(kSide))
      .add(KeySpec::real("first_axial", 0.0, "m", "first axial spacing").range(0.0, 1e30))
      .add(
          KeySpec::string("inner", "wall", "kind of the inner face").choices(boundary_kind_names()))
      .add(KeySpec::string("outer", "overset", "kind of the outer face")
               .choices(boundary_kind_names()))
      .add(KeySpec::string("ends", "overset", "kind of the two end faces")
               .choices(boundary_kind_names()));
}

// One function per section: a single initializer of them all took GCC half a minute at -O3.
const bool declared = SchemaRegistry::instance().add(grid_schema()) &&
                      SchemaRegistry::instance().add(box_schema()) &&
                      SchemaRegistry::instance().add(ogrid_schema()) &&
                      SchemaRegistry::instance().add(foil_schema()) &&
                      SchemaRegistry::instance().add(plate_schema()) &&
                      SchemaRegistry::instance().add(annulus_schema());

const std::vector<std::string> kGenerators{"box", "ogrid", "foil", "annulus", "plate"};

// [[grid.component]]: one block of an overset grid system, with its generator's keys in a
// sub-section [grid.component.<type>] (the same keys as [grid.<type>]).
const bool components_declared = [] {
  auto& r = SchemaRegistry::instance();
  r.add(SectionSchema("grid.component",
                      "One block of an overset grid system ([grid] type = \"overset\"), in "
                      "order; its generator's keys go in [grid.component.<type>], as in "
                      "[grid.<type>].",
                      true)
            .add(KeySpec::string("name", "", "block name (unique; required)"))
            .add(KeySpec::string("type", "box", "generator").choices(kGenerators))
            .add(KeySpec::integer("priority", 0,
                                  "overset rank: a higher priority wins a point (background 0, "
                                  "refinement boxes 1, body grids 2, ...)")
                     .range(0, 1000))
            .add(KeySpec::integer("group", -1,
                                  "blocks that move together share a group (-1: its own)")
                     .range(-1, 100000))
            .add(KeySpec::strings("overset_patches", {},
                                  "patches of the generated block that become overset outer "
                                  "boundaries (e.g. an O-grid's \"farfield\")")));
  for (const auto& type : kGenerators) {
    const SectionSchema* base = r.find("grid." + type);
    SectionSchema copy("grid.component." + type, base->doc());
    for (const auto& k : base->keys()) copy.add(k);
    r.add(std::move(copy));
  }
  return true;
}();

Stretching stretching(const Section& s, const std::string& suffix) {
  Stretching st;
  st.kind = stretch_kind_from_string(s.string("stretch_" + suffix));
  st.side = stretch_side_from_string(s.string("side_" + suffix));
  st.first_spacing = s.real("first_" + suffix);
  if (st.kind != StretchKind::Uniform && !(st.first_spacing > 0.0)) {
    s.fail("first_" + suffix, "a stretched distribution needs a positive first spacing");
  }
  return st;
}

/// Runs a generator, reporting its errors on `key` of the section.
template <class F>
Block guarded(const Section& s, const std::string& key, F&& make) {
  try {
    return make();
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    s.fail(key, e.what());
  }
}

Block make_box(const Section& s) {
  BoxParams p;
  const char* axes[3] = {"x", "y", "z"};
  const char* counts[3] = {"ni", "nj", "nk"};
  for (std::size_t d = 0; d < 3; ++d) {
    const auto r = s.reals(axes[d]);
    if (!(r[1] > r[0])) s.fail(axes[d], "max must exceed min");
    p.axes[d].min = r[0];
    p.axes[d].max = r[1];
    p.axes[d].points = s.integer32(counts[d]);
    p.axes[d].stretching = stretching(s, axes[d]);
    if (p.axes[d].stretching.side == StretchSide::Centre && p.axes[d].points % 2 == 0) {
      s.fail(counts[d], fmt::format("clustering at the centre needs an odd number of points, "
                                    "not {}",
                                    p.axes[d].points));
    }
    try {
      distribution(p.axes[d].points, r[1] - r[0], p.axes[d].stretching);
    } catch (const Error& e) {
      s.fail(std::string("first_") + axes[d], e.what());
    }
  }
  const auto faces = s.strings("faces");
  for (std::size_t f = 0; f < 6; ++f) {
    try {
      p.faces[f] = boundary_kind_from_string(faces[f]);
    } catch (const Error& e) {
      s.fail("faces", e.what());
    }
  }
  return guarded(s, "first_x", [&] { return generate_box(p); });
}

Block make_ogrid(const Section& s) {
  OGridParams p;
  p.radius = s.real("radius");
  p.outer_radius = s.real("outer_radius");
  if (!(p.outer_radius > p.radius)) s.fail("outer_radius", "must exceed radius");
  p.ni = s.integer32("ni");
  p.nj = s.integer32("nj");
  p.first_spacing = s.real("first_spacing");
  if (!(p.first_spacing < p.outer_radius - p.radius)) {
    s.fail("first_spacing", "must be below outer_radius - radius");
  }
  const auto c = s.reals("center");
  p.center_x = c[0];
  p.center_y = c[1];
  p.span = s.real("span");
  p.nk = s.integer32("nk");
  return guarded(s, "first_spacing", [&] { return generate_ogrid(p); });
}

Block make_foil(const Section& s) {
  FoilParams p;
  p.naca = s.string("naca");
  try {
    Naca4::parse(p.naca);
  } catch (const Error& e) {
    s.fail("naca", e.what());
  }
  p.topology = foil_topology_from_string(s.string("topology"));
  p.closed_te = s.boolean("closed_te");
  if (p.topology == FoilTopology::CGrid && !p.closed_te) {
    s.fail("closed_te", "a C-grid needs a closed trailing edge (use topology = \"ogrid\")");
  }
  p.chord = s.real("chord");
  p.alpha_deg = s.real("alpha");
  p.side_points = s.integer32("side_points");
  p.base_cells = s.integer32("base_cells");
  p.nj = s.integer32("nj");
  p.first_spacing = s.real("first_spacing");
  p.farfield = s.real("farfield");
  p.wake_points = s.integer32("wake_points");
  p.wake_length = s.real("wake_length");
  p.span = s.real("span");
  p.nk = s.integer32("nk");
  if (!(p.first_spacing < 0.1 * p.chord)) s.fail("first_spacing", "must be below 0.1 chord");
  return guarded(s, "first_spacing", [&] { return generate_foil(p); });
}

Block make_annulus(const Section& s) {
  AnnulusParams p;
  p.inner_radius = s.real("inner_radius");
  p.outer_radius = s.real("outer_radius");
  if (!(p.outer_radius > p.inner_radius)) s.fail("outer_radius", "must exceed inner_radius");
  p.length = s.real("length");
  p.ni = s.integer32("ni");
  p.nj = s.integer32("nj");
  p.nk = s.integer32("nk");
  const auto c = s.reals("center");
  const auto a = s.reals("axis");
  p.center = Eigen::Vector3d(c[0], c[1], c[2]);
  p.axis = Eigen::Vector3d(a[0], a[1], a[2]);
  if (!(p.axis.norm() > 0.0)) s.fail("axis", "the axis direction must not be zero");
  p.radial = stretching(s, "radial");
  p.axial = stretching(s, "axial");
  p.inner = boundary_kind_from_string(s.string("inner"));
  p.outer = boundary_kind_from_string(s.string("outer"));
  p.ends = boundary_kind_from_string(s.string("ends"));
  return guarded(s, "first_radial", [&] { return generate_annulus(p); });
}

Block make_plate(const Section& s) {
  PlateParams p;
  p.upstream = s.real("upstream");
  p.length = s.real("length");
  p.height = s.real("height");
  p.ni_upstream = s.integer32("ni_upstream");
  p.ni_plate = s.integer32("ni_plate");
  p.nj = s.integer32("nj");
  p.first_x = s.real("first_x");
  if (!(p.first_x < p.upstream) || !(p.first_x < p.length))
    s.fail("first_x", "must be below both upstream and length");
  p.wall.kind = stretch_kind_from_string(s.string("stretch_y"));
  p.wall.first_spacing = s.real("first_y");
  if (!(p.wall.first_spacing < p.height)) s.fail("first_y", "must be below height");
  p.level = s.integer32("level");
  p.span = s.real("span");
  p.nk = s.integer32("nk");
  const int stride = 1 << p.level;
  for (const char* key : {"ni_upstream", "ni_plate", "nj"}) {
    const int cells = s.integer32(key) - 1;
    if (cells % stride != 0 || cells / stride < 2) {
      s.fail(key, fmt::format("{} cells do not coarsen to level {}: they must divide by {} and "
                              "leave at least 2",
                              cells, p.level, stride));
    }
  }
  const Stretching le{StretchKind::Tanh, StretchSide::Start, p.first_x};
  for (const auto& [n, length] : {std::pair{p.ni_upstream, p.upstream}, {p.ni_plate, p.length}}) {
    try {
      distribution(n, length, le);
    } catch (const Error& e) {
      s.fail("first_x", e.what());
    }
  }
  return guarded(s, "first_y", [&] { return generate_plate(p); });
}

}  // namespace

GridSpec read_grid_spec(Case& config) {
  Section g = config.section("grid");
  GridSpec spec;
  spec.type = g.string("type");
  spec.quality.min_scaled_jacobian = g.real("min_scaled_jacobian");
  if (spec.type == "overset") {
    const auto components = config.list("grid.component");
    if (components.size() < 2) {
      g.fail("type", fmt::format("an overset grid system needs two or more [[grid.component]] "
                                 "sections; the case has {}",
                                 components.size()));
    }
    std::vector<std::string> names;
    for (const Section& c : components) {
      const std::string name = c.string("name");
      if (name.empty()) c.fail("name", "every [[grid.component]] needs a name");
      if (std::find(names.begin(), names.end(), name) != names.end())
        c.fail("name", "'" + name + "' names another component already");
      names.push_back(name);
      spec.priority.push_back(c.integer32("priority"));
      const int group = c.integer32("group");
      // a component of its own: a group no user can give (they are >= 0)
      spec.group.push_back(group >= 0 ? group : -2 - static_cast<int>(spec.group.size()));
    }
  }
  return spec;
}

namespace {
Block make_block(const std::string& type, const Section& s) {
  if (type == "box") return make_box(s);
  if (type == "ogrid") return make_ogrid(s);
  if (type == "foil") return make_foil(s);
  if (type == "annulus") return make_annulus(s);
  return make_plate(s);
}
}  // namespace

Grid generate_grid(Case& config) {
  const GridSpec spec = read_grid_spec(config);
  Grid grid;
  if (spec.type != "overset") {
    grid.blocks.push_back(make_block(spec.type, config.section("grid." + spec.type)));
    return grid;
  }
  for (const Section& c : config.list("grid.component")) {
    const std::string type = c.string("type");
    Block b = make_block(type, c.sub(type));
    b.set_name(c.string("name"));
    for (const std::string& patch : c.strings("overset_patches")) {
      bool found = false;
      for (auto& p : b.patches()) {
        if (p.name != patch) continue;
        p.kind = BoundaryKind::Overset;
        found = true;
      }
      if (!found) {
        std::string have;
        for (const auto& p : b.patches()) have += (have.empty() ? "" : ", ") + p.name;
        c.fail("overset_patches",
               fmt::format("the {} block has no patch '{}' (its patches: {})", type, patch, have));
      }
    }
    grid.blocks.push_back(std::move(b));
  }
  return grid;
}

}  // namespace carena::grid
