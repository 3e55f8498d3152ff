#include "flow/flow_config.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/case.hpp"
#include "core/schema.hpp"

namespace carena::flow {

namespace {
const bool declared = [] {
  auto& r = SchemaRegistry::instance();
  r.add(SectionSchema("flow", "Incompressible Navier-Stokes run (docs/numerics.md)")
            .add(KeySpec::real("nu", 0.01, "m^2/s", "kinematic viscosity").above(0.0))
            .add(KeySpec::real("dt", 0.01, "s",
                               "time step; with cfl > 0 the first and the largest step")
                     .above(0.0))
            .add(KeySpec::real("cfl", 0.0, "-",
                               "target Courant number dt sum_j |U^j| / J of the variable "
                               "step (0: fixed dt); steps grow by 20 % at most")
                     .range(0.0, 100.0))
            .add(KeySpec::real("t_end", 1.0, "s", "simulated end time").above(0.0))
            .add(KeySpec::string("convection", "upwind2",
                                 "convection scheme: second-order upwind or fourth-order "
                                 "upwind-biased")
                     .choices({"upwind2", "upwind4"}))
            .add(KeySpec::integer("max_outer", 10, "non-linear iterations per step at most")
                     .range(1, 1000))
            .add(KeySpec::integer("pressure_correctors", 1,
                                  "pressure corrections per outer iteration; above 1 PISO-type "
                                  "(Issa 1986): each later one first moves the velocity by the "
                                  "momentum rows' neighbour terms of the last")
                     .range(1, 10))
            .add(KeySpec::real("outer_tolerance", 1e-3, "-",
                               "momentum residual drop that ends the outer iterations (relative "
                               "to the residual of the last step's fields)")
                     .above(0.0))
            .add(KeySpec::boolean("extrapolate", true,
                                  "start the outer iterations from the linear extrapolation of "
                                  "the last two time levels (velocity and pressure)"))
            .add(KeySpec::real("rhie_chow_dt", 0.0, "s",
                               "time scale of the momentum-interpolation coefficient "
                               "a = rhie_chow_dt / 1.5, fixed for the run (0: dt, the largest "
                               "step)")
                     .range(0.0, 1e12))
            .add(KeySpec::real("velocity_limit", 1e4, "m/s",
                               "a speed above this means divergence: the run stops naming the "
                               "step, block and point")
                     .above(0.0))
            .add(KeySpec::integer("output_interval", 0, "steps between VTK outputs (0: end only)")
                     .range(0, 1e9))
            .add(KeySpec::real("steady_tolerance", 0.0, "m/s^2",
                               "stop when max |du|/dt falls below this (0: run to t_end)")
                     .range(0.0, 1e30)));
  r.add(SectionSchema("flow.grid", "Grid of the flow run: a box, or the [grid] generator's")
            .add(KeySpec::string("source", "box",
                                 "box: the keys below; generator: the grid that [grid] and its "
                                 "sub-section describe")
                     .choices({"box", "generator"}))
            .add(KeySpec::integers("points", {33, 33, 2}, "points in i, j, k").length(3))
            .add(KeySpec::reals("lower", {0.0, 0.0, 0.0}, "m", "lower corner").length(3))
            .add(KeySpec::reals("upper", {1.0, 1.0, 0.1}, "m", "upper corner").length(3))
            .add(KeySpec::reals("clustering", {0.0, 0.0}, "-",
                                "tanh clustering toward both ends in x and y (0: uniform)")
                     .length(2)
                     .range(0.0, 5.0))
            .add(KeySpec::boolean("thin", true,
                                  "periodic k faces: one cell thick, 2D flow (box, or a "
                                  "generated block with 2 points in k)"))
            .add(KeySpec::integers("split", {1, 1, 1},
                                   "sub-blocks in i, j, k: the block is cut into blocks joined "
                                   "by point-matched interfaces (the same answer, to the linear "
                                   "solvers' tolerance)")
                     .length(3)));
  r.add(SectionSchema("flow.boundary",
                      "Condition on a grid patch (box faces: imin, imax, jmin, jmax, kmin, kmax)",
                      true)
            .add(KeySpec::string("patch", "", "patch name").required())
            .add(KeySpec::string("kind", "wall", "condition")
                     .choices({"wall", "inflow", "outflow", "symmetry", "farfield"}))
            .add(KeySpec::reals("velocity", {0.0, 0.0, 0.0}, "m/s",
                                "wall, inflow or far-field velocity")
                     .length(3))
            .add(KeySpec::string("pressure", "default",
                                 "pressure condition: default (far field: freestream; others: "
                                 "neumann), neumann (zero normal gradient), dirichlet "
                                 "(pressure_value), freestream (pressure_value where the "
                                 "velocity is extrapolated, zero gradient where it is imposed)")
                     .choices({"default", "neumann", "dirichlet", "freestream"}))
            .add(KeySpec::real("pressure_value", 0.0, "m^2/s^2", "Dirichlet kinematic pressure"))
            .add(KeySpec::boolean("convective", false, "outflow: convective condition"))
            .add(KeySpec::real("convective_speed", 1.0, "m/s", "outflow: convection speed")
                     .above(0.0)));
  r.add(SectionSchema("flow.motion",
                      "Prescribed rigid motion of the whole grid, or of some of its blocks: "
                      "x(t) = c + V t + R(omega t) (x0 - c); walls move with it, far-field and "
                      "inflow velocities are the fluid's in the inertial frame")
            .add(KeySpec::strings("blocks", {},
                                  "the blocks that move (empty: every block); blocks moving "
                                  "relative to others need overset grids, which are assembled "
                                  "again every step"))
            .add(KeySpec::reals("velocity", {0.0, 0.0, 0.0}, "m/s", "translation velocity V")
                     .length(3))
            .add(KeySpec::reals("angular_velocity", {0.0, 0.0, 0.0}, "rad/s",
                                "angular velocity omega")
                     .length(3))
            .add(KeySpec::reals("centre", {0.0, 0.0, 0.0}, "m",
                                "rotation centre c at t = 0 (it moves with V)")
                     .length(3)));
  r.add(SectionSchema("flow.checkpoint",
                      "HDF5 checkpoints in <output>/checkpoints (atomic; `carena run --resume` "
                      "continues from the newest readable one)")
            .add(KeySpec::integer("interval", 0,
                                  "steps between checkpoints, and one at the end (0: none)")
                     .range(0, 1e9))
            .add(KeySpec::integer("keep_last", 3, "checkpoints kept (older ones are removed)")
                     .range(1, 1000)));
  r.add(SectionSchema("flow.initial",
                      "Initial field: a uniform velocity plus an optional Lamb-Oseen vortex "
                      "(axis along z), e.g. to break a wake's symmetry")
            .add(KeySpec::reals("velocity", {0.0, 0.0, 0.0}, "m/s", "uniform initial velocity")
                     .length(3))
            .add(KeySpec::real("vortex_circulation", 0.0, "m^2/s",
                               "circulation Gamma of the vortex, counter-clockwise about +z (0: "
                               "none)"))
            .add(KeySpec::reals("vortex_centre", {0.0, 0.0}, "m", "vortex axis (x, y)").length(2))
            .add(KeySpec::real("vortex_core", 0.5, "m",
                               "core radius rc: u_theta = Gamma/(2 pi r) (1 - exp(-r^2/rc^2))")
                     .above(0.0)));
  for (const char* name :
       {"flow.momentum_solver", "flow.pressure_solver", "flow.turbulence_solver"}) {
    const bool p = std::string(name) == "flow.pressure_solver";
    SectionSchema section(name, std::string(name) == "flow.turbulence_solver"
                                    ? "PETSc KSP settings of the turbulence equations"
                                    : "PETSc KSP settings of a linear system");
    section.add(KeySpec::string("ksp", p ? "gmres" : "bcgs", "PETSc Krylov method"))
        .add(KeySpec::string("pc", p ? "hypre" : "bjacobi", "PETSc preconditioner"))
        .add(KeySpec::string("hypre", "boomeramg", "hypre preconditioner when pc = hypre"))
        .add(KeySpec::real("rtol", 1e-8, "-",
                           p ? "relative tolerance of the last outer iteration of a step"
                             : "relative tolerance")
                 .above(0.0))
        .add(KeySpec::integer("max_iterations", 200, "iterations at most").range(1, 100000));
    if (p) {
      section
          .add(KeySpec::string("amg_coarsening", "HMIS",
                               "BoomerAMG coarsening (\"\": PETSc's default, Falgout)")
                   .choices({"", "CLJP", "Ruge-Stueben", "modifiedRuge-Stueben", "Falgout", "PMIS",
                             "HMIS"}))
          .add(KeySpec::string("amg_interpolation", "ext+i",
                               "BoomerAMG interpolation (\"\": PETSc's default, classical)")
                   .choices({"", "classical", "direct", "multipass", "multipass-wts", "ext+i",
                             "ext+i-cc", "standard", "standard-wts", "FF", "FF1"}))
          .add(KeySpec::integer("amg_max_interpolation", -1,
                                "BoomerAMG interpolation entries per row at most (P_max; 0: no "
                                "limit; -1: 4 on grids without overset patches, 0 with them)")
                   .range(-1, 100))
          .add(KeySpec::integer("amg_aggressive_levels", -1,
                                "BoomerAMG levels of aggressive coarsening from the finest "
                                "(agg_nl; 0: none; -1: 1 on 3D grids without overset patches, "
                                "0 on 2D grids and with overset patches): on 3D grids one level "
                                "holds the operator "
                                "complexity near 1.5 to 1.8 where it grows with the grid "
                                "without (3.2 to 4.6 at PETSc's defaults); overset "
                                "interpolation rows can break GMRES down with it")
                   .range(-1, 25))
          .add(KeySpec::integer("amg_aggressive_paths", 2,
                                "paths of strong connections that make a link strong on the "
                                "aggressive levels (agg_num_paths)")
                   .range(1, 10))
          .add(KeySpec::string("amg_smoother", "auto",
                               "BoomerAMG hybrid Gauss-Seidel: one-way (forward on the way "
                               "down, backward on the way up: a symmetric V-cycle), "
                               "symmetric (forward and backward both ways: PETSc's default, "
                               "twice the smoothing work; it converges where overset "
                               "interpolation rows stall the one-way V-cycle) or auto "
                               "(one-way on grids without overset patches, symmetric with them)")
                   .choices({"auto", "one-way", "symmetric"}))
          .add(KeySpec::string("amg_relaxation_order", "auto",
                               "order of the smoother's points: lexicographic (storage order: "
                               "one pass over the matrix a sweep), cf (coarse points, then fine "
                               "ones: PETSc's default, two passes over interleaved rows) or auto "
                               "(lexicographic on 3D grids without overset patches, cf on 2D "
                               "grids and with overset patches)")
                   .choices({"auto", "lexicographic", "cf"}));
      section.add(KeySpec::real("rtol_intermediate", 1e-3, "-",
                                "relative tolerance of the outer iterations before the last (their "
                                "correction is superseded; 0: rtol for every one)")
                      .range(0.0, 1.0));
    }
    if (std::string(name) == "flow.momentum_solver") {
      section
          .add(KeySpec::boolean("lag_preconditioner", true,
                                "with a fixed viscosity (no turbulence model), a step's outer "
                                "iterations after the first keep the first one's "
                                "preconditioner (its ILU factors) instead of factoring each "
                                "new matrix; a solve with kept factors that does not meet "
                                "rtol within 2n + 5 iterations (n: the most a solve took "
                                "with factors of its own matrix) is solved again with new "
                                "ones"))
          .add(KeySpec::boolean("fused", true,
                                "where the three velocity components share one matrix (no "
                                "symmetry patch) and ksp, pc are bcgs, bjacobi (over several "
                                "ranks: no overset patches), "
                                "solve them together: BiCGStab/ILU(0) for all three in one pass "
                                "over the matrix and its factors (false: three PETSc KSP "
                                "solves; PETSc options for momentum_x_, _y_ or _z_ also select "
                                "those)"));
    }
    r.add(std::move(section));
  }
  r.add(SectionSchema("flow.turbulence",
                      "Turbulence model (docs/turbulence.md): its transport equations join the "
                      "outer iterations, its eddy viscosity the momentum equations. Inflows and "
                      "far fields carry the free-stream turbulence, walls are resolved (first "
                      "point at y+ about 1)")
            .add(KeySpec::string(
                "model", "none",
                "none (laminar) or a registered model: sst (Menter 2003), ddes (DDES on SST)"))
            .add(KeySpec::real("intensity", 1e-3, "-",
                               "free-stream turbulence intensity sqrt(2k/3) / |U_inf|")
                     .above(0.0))
            .add(KeySpec::real("viscosity_ratio", 0.1, "-", "free-stream nu_t / nu").above(0.0))
            .add(KeySpec::string("convection", "upwind1",
                                 "convection of the model's equations: upwind1 (first order, "
                                 "monotone), upwind2 or upwind4 (as [flow] convection)")
                     .choices({"upwind1", "upwind2", "upwind4"}))
            .add(KeySpec::reals("freestream_velocity", {}, "m/s",
                                "U_inf (empty: the velocity of the first inflow or far-field "
                                "[[flow.boundary]])")));
  r.add(SectionSchema("flow.overset",
                      "Overset grids (docs/overset.md), used when the grid has overset patches "
                      "([grid] type = \"overset\"): carena's domain connectivity and the "
                      "interpolation rows in the flow's matrices")
            .add(KeySpec::integer("fringe_depth", 2,
                                  "receptor layers at outer boundaries and holes (2 for the "
                                  "solver's stencils, 3 with upwind4 convection)")
                     .range(2, 8))
            .add(KeySpec::integer("wall_layers", 4,
                                  "index layers next to a block's walls that an equal-priority "
                                  "grid cannot take over")
                     .range(0, 100))
            .add(KeySpec::boolean(
                "conservative", false,
                "mass-conserving inner fringes: their faces carry the "
                "interpolated flux with one correction per enclosed region (body) that makes "
                "the net flux zero (closed to the pressure correction); "
                "more outer iterations than the implicit coupling: docs/overset.md"))
            .add(KeySpec::real("fringe_relaxation", 0.5, "-",
                               "conservative coupling: the fraction of their change the closed "
                               "fringe faces' fluxes take from one outer iteration to the next "
                               "(1: none); the fixed point of the outer iterations does not "
                               "depend on it, and their lag is one of the outer residuals")
                     .range(0.05, 1.0))
            .add(KeySpec::boolean("lagged", true,
                                  "bodies moving relative to each other: assemble the next "
                                  "step's connectivity in its own thread during this step, "
                                  "from the positions the motion gives at t + dt (the same "
                                  "connectivity as a direct assembly; a step of another dt "
                                  "assembles directly); for a body moved by the flow, at a "
                                  "forecast of its pose, reweighted at the true one "
                                  "(docs/overset.md)"))
            .add(KeySpec::boolean("write_connectivity", true,
                                  "write overset/receptors.csv and overset/orphans.csv")));
  r.add(SectionSchema("flow.cavity_check",
                      "Centreline velocities against Ghia, Ghia & Shin (1982), J. Comput. Phys. "
                      "48, 387-411")
            .add(KeySpec::boolean("enabled", false, "compare and report in summary.json"))
            .add(KeySpec::string("reference", "../data/ghia1982_cavity.csv",
                                 "table of Ghia et al. (path relative to the case file)"))
            .add(KeySpec::integer("re", 100, "Reynolds number column").range(100, 5000))
            .add(KeySpec::real("lid_velocity", 1.0, "m/s", "lid velocity").above(0.0))
            .add(KeySpec::real("tolerance", 0.01, "-",
                               "pass band as a fraction of the lid "
                               "velocity")
                     .above(0.0)));
  r.add(
      SectionSchema("flow.forces",
                    "Pressure and viscous forces and moments on wall patches, as time histories "
                    "(forces.csv, forces.png), and the wall distribution of Cp and Cf at the end "
                    "(wall_distribution.csv, .png)")
          .add(KeySpec::boolean("enabled", false, "integrate and write the histories"))
          .add(KeySpec::strings("patches", {}, "wall patch names (empty: every wall patch)"))
          .add(KeySpec::reals("centre", {0.0, 0.0, 0.0}, "m", "moment reference point").length(3))
          .add(KeySpec::real("rho", 1.0, "kg/m^3",
                             "density (the solver's pressure and viscosity are kinematic)")
                   .above(0.0))
          .add(KeySpec::integer("interval", 1, "steps between evaluations").range(1, 1000000))
          .add(KeySpec::real("reference_area", 0.0, "m^2",
                             "area of the force coefficients C = F / (rho V^2 A / 2) (0: none)")
                   .range(0.0, 1e12))
          .add(KeySpec::real("reference_velocity", 1.0, "m/s", "velocity of the force coefficients")
                   .above(0.0))
          .add(KeySpec::real("reference_length", 1.0, "m",
                             "length of the Strouhal number St = f L / V")
                   .above(0.0))
          .add(KeySpec::real("average_from", 0.0, "s",
                             "start of the window over which means, Strouhal number and lift "
                             "amplitude are taken (0: the second half of the run)")
                   .range(0.0, 1e30))
          .add(KeySpec::reals("cf_stations", {}, "m",
                              "x of the stations whose skin friction Cf = tau_w / (rho V^2 / 2) "
                              "goes to summary.json as cf_at_x_<x> (interpolated along the "
                              "wall distribution, wall_distribution.csv)"))
          .add(KeySpec::reals("drag_direction", {0.0, 0.0, 0.0}, "-",
                              "direction of the drag, the free stream's (an airfoil at an "
                              "angle of attack: [cos a, sin a, 0]); with lift_direction, the "
                              "coefficients Cd and Cl go to summary.json as last_ and mean_ "
                              "(zero: none)")
                   .length(3))
          .add(KeySpec::reals("lift_direction", {0.0, 0.0, 0.0}, "-",
                              "direction of the lift, normal to drag_direction ([-sin a, cos a, "
                              "0]; zero: none)")
                   .length(3)));
  return true;
}();

LinearSolverSettings solver_settings(const Section& s) {
  LinearSolverSettings out;
  out.ksp = s.string("ksp");
  out.pc = s.string("pc");
  out.hypre = s.string("hypre");
  out.rtol = s.real("rtol");
  if (s.schema().find("rtol_intermediate")) out.rtol_intermediate = s.real("rtol_intermediate");
  if (s.schema().find("lag_preconditioner"))
    out.lag_preconditioner = s.boolean("lag_preconditioner");
  if (s.schema().find("fused")) out.fused = s.boolean("fused");
  if (s.schema().find("amg_coarsening")) {
    out.amg_coarsening = s.string("amg_coarsening");
    out.amg_interpolation = s.string("amg_interpolation");
    out.amg_max_interpolation = s.integer32("amg_max_interpolation");
    out.amg_aggressive_levels = s.integer32("amg_aggressive_levels");
    out.amg_aggressive_paths = s.integer32("amg_aggressive_paths");
    out.amg_smoother = s.string("amg_smoother");
    out.amg_relaxation_order = s.string("amg_relaxation_order");
  }
  out.max_iterations = s.integer32("max_iterations");
  return out;
}
}  // namespace

Eigen::Vector3d InitialSpec::at(const Eigen::Vector3d& x) const {
  Eigen::Vector3d v = velocity;
  if (circulation != 0.0) {
    const double dx = x.x() - vortex_centre.x(), dy = x.y() - vortex_centre.y();
    const double r2 = dx * dx + dy * dy;
    // u_theta / r, finite at the axis (the limit Gamma / (2 pi rc^2))
    const double f =
        r2 > 1e-24 * vortex_core * vortex_core
            ? circulation / (2.0 * M_PI * r2) * -std::expm1(-r2 / (vortex_core * vortex_core))
            : circulation / (2.0 * M_PI * vortex_core * vortex_core);
    v.x() -= f * dy;
    v.y() += f * dx;
  }
  return v;
}

FlowCaseSpec read_flow_config(Case& config) {
  FlowCaseSpec spec;
  Section f = config.section("flow");
  spec.settings.nu = f.real("nu");
  spec.settings.dt = f.real("dt");
  spec.settings.cfl = f.real("cfl");
  spec.settings.scheme = f.string("convection") == "upwind4"
                             ? ConvectionScheme::FourthOrderUpwindBiased
                             : ConvectionScheme::SecondOrderUpwind;
  spec.settings.max_outer = f.integer32("max_outer");
  spec.settings.outer_tolerance = f.real("outer_tolerance");
  spec.settings.pressure_correctors = f.integer32("pressure_correctors");
  spec.settings.extrapolate = f.boolean("extrapolate");
  spec.settings.velocity_limit = f.real("velocity_limit");
  spec.settings.rhie_chow_dt = f.real("rhie_chow_dt");
  spec.t_end = f.real("t_end");
  spec.output_interval = f.integer32("output_interval");
  spec.steady_tolerance = f.real("steady_tolerance");
  spec.settings.momentum = solver_settings(config.section("flow.momentum_solver"));
  spec.settings.pressure = solver_settings(config.section("flow.pressure_solver"));
  {
    Section o = config.section("flow.overset");
    spec.settings.overset.assembly.fringe_depth = o.integer32("fringe_depth");
    spec.settings.overset.assembly.wall_layers = o.integer32("wall_layers");
    spec.settings.overset.conservative = o.boolean("conservative");
    spec.settings.overset.fringe_relaxation = o.real("fringe_relaxation");
    if (o.given("fringe_relaxation") && !spec.settings.overset.conservative) {
      o.fail("fringe_relaxation",
             "relaxes the conservative coupling's closed faces and has no effect without it: set "
             "conservative = true, or remove the key");
    }
    spec.settings.overset.lagged = o.boolean("lagged");
    spec.write_connectivity = o.boolean("write_connectivity");
    if (spec.settings.overset.conservative && spec.settings.pressure_correctors > 1) {
      config.section("flow").fail(
          "pressure_correctors",
          "takes 1 with [flow.overset] conservative = true (the closed faces are relaxed once an "
          "outer iteration)");
    }
  }

  Section g = config.section("flow.grid");
  const auto pts = g.integers("points");
  const auto lo = g.reals("lower"), hi = g.reals("upper"), cl = g.reals("clustering");
  for (std::size_t d = 0; d < 3; ++d) {
    spec.box.points[d] = static_cast<int>(pts[d]);
    if (pts[d] < 2) g.fail("points", "every direction needs at least 2 points");
    spec.box.lower[d] = lo[d];
    spec.box.upper[d] = hi[d];
    if (!(hi[d] > lo[d])) g.fail("upper", "must exceed lower in every direction");
  }
  spec.box.clustering = {cl[0], cl[1]};
  spec.box.thin = g.boolean("thin");
  spec.from_generator = g.string("source") == "generator";
  const auto split = g.integers("split");
  for (std::size_t d = 0; d < 3; ++d) {
    if (split[d] < 1) g.fail("split", "every direction needs at least 1 part");
    spec.split[d] = static_cast<int>(split[d]);
  }

  for (const Section& b : config.list("flow.boundary")) {
    BoundaryCondition bc;
    bc.patch = b.string("patch");
    bc.kind = grid::boundary_kind_from_string(b.string("kind"));
    const auto v = b.reals("velocity");
    const Eigen::Vector3d vel(v[0], v[1], v[2]);
    bc.velocity = [vel](const Eigen::Vector3d&, double) { return Eigen::Vector3d(vel); };
    const double pv = b.real("pressure_value");
    bc.pressure = [pv](const Eigen::Vector3d&, double) { return pv; };
    const std::string pc = b.string("pressure");
    bc.pressure_condition = pc == "default"      ? default_pressure_condition(bc.kind)
                            : pc == "dirichlet"  ? PressureCondition::Dirichlet
                            : pc == "freestream" ? PressureCondition::Freestream
                                                 : PressureCondition::Neumann;
    bc.convective = b.boolean("convective");
    bc.convective_speed = b.real("convective_speed");
    spec.boundaries.push_back(std::move(bc));
  }
  if (spec.boundaries.empty()) {
    f.fail("nu", "the case has no [[flow.boundary]] sections");
  }
  Section tu = config.section("flow.turbulence");
  spec.turbulence.model = tu.string("model");
  if (spec.turbulence.model != "none") {
    if (!TurbulenceRegistry::instance().contains(spec.turbulence.model)) {
      tu.fail("model",
              TurbulenceRegistry::instance().unknown_message(spec.turbulence.model) + ", none");
    }
    spec.turbulence.intensity = tu.real("intensity");
    spec.turbulence.viscosity_ratio = tu.real("viscosity_ratio");
    const std::string tc = tu.string("convection");
    spec.turbulence.scheme = tc == "upwind1"   ? ConvectionScheme::FirstOrderUpwind
                             : tc == "upwind2" ? ConvectionScheme::SecondOrderUpwind
                                               : ConvectionScheme::FourthOrderUpwindBiased;
    const auto fv = tu.reals("freestream_velocity");
    if (fv.empty()) {
      const std::vector<Section> boundaries = config.list("flow.boundary");
      const Section* from = nullptr;
      for (const Section& b : boundaries) {
        const std::string kind = b.string("kind");
        if (!from && (kind == "inflow" || kind == "farfield")) from = &b;
      }
      if (!from) {
        tu.fail("freestream_velocity",
                "no [[flow.boundary]] of kind inflow or farfield to take it from: give it");
      }
      const auto v = from->reals("velocity");
      spec.turbulence.freestream = {v[0], v[1], v[2]};
    } else if (fv.size() != 3) {
      tu.fail("freestream_velocity", fmt::format("expected 3 components, got {}", fv.size()));
    } else {
      spec.turbulence.freestream = {fv[0], fv[1], fv[2]};
    }
    if (!(spec.turbulence.freestream.norm() > 0.0)) {
      tu.fail("freestream_velocity",
              "the free-stream speed must be positive (it scales the free-stream turbulence)");
    }
    spec.turbulence.solver = solver_settings(config.section("flow.turbulence_solver"));
  }
  Section mo = config.section("flow.motion");
  const auto mv = mo.reals("velocity"), mw = mo.reals("angular_velocity"), mc = mo.reals("centre");
  spec.settings.motion.velocity = {mv[0], mv[1], mv[2]};
  spec.settings.motion.angular_velocity = {mw[0], mw[1], mw[2]};
  spec.settings.motion.centre = {mc[0], mc[1], mc[2]};
  spec.moving_blocks = mo.strings("blocks");
  Section ck = config.section("flow.checkpoint");
  spec.checkpoint_interval = ck.integer32("interval");
  spec.checkpoint_keep = ck.integer32("keep_last");
  Section in = config.section("flow.initial");
  const auto iv = in.reals("velocity");
  spec.initial.velocity = {iv[0], iv[1], iv[2]};
  spec.initial.circulation = in.real("vortex_circulation");
  const auto vc = in.reals("vortex_centre");
  spec.initial.vortex_centre = {vc[0], vc[1], 0.0};
  spec.initial.vortex_core = in.real("vortex_core");
  Section c = config.section("flow.cavity_check");
  spec.cavity.enabled = c.boolean("enabled");
  spec.cavity.reference = c.path("reference");
  spec.cavity.re = c.integer32("re");
  spec.cavity.lid_velocity = c.real("lid_velocity");
  spec.cavity.tolerance = c.real("tolerance");
  Section fo = config.section("flow.forces");
  spec.forces.enabled = fo.boolean("enabled");
  spec.forces.loads.patches = fo.strings("patches");
  const auto ce = fo.reals("centre");
  spec.forces.loads.centre = {ce[0], ce[1], ce[2]};
  spec.forces.loads.rho = fo.real("rho");
  spec.forces.interval = fo.integer32("interval");
  spec.forces.reference_area = fo.real("reference_area");
  spec.forces.reference_velocity = fo.real("reference_velocity");
  spec.forces.reference_length = fo.real("reference_length");
  spec.forces.average_from = fo.real("average_from");
  spec.forces.cf_stations = fo.reals("cf_stations");
  const auto axis = [&](const char* key) {
    const auto v = fo.reals(key);
    return Eigen::Vector3d(v[0], v[1], v[2]);
  };
  const Eigen::Vector3d drag = axis("drag_direction"), lift = axis("lift_direction");
  if ((drag.norm() > 0.0) != (lift.norm() > 0.0)) {
    fo.fail(drag.norm() > 0.0 ? "lift_direction" : "drag_direction",
            "drag_direction and lift_direction go together: give both or neither");
  }
  if (drag.norm() > 0.0) {
    if (std::abs(drag.normalized().dot(lift.normalized())) > 1e-6) {
      fo.fail("lift_direction", fmt::format("must be normal to drag_direction (their unit "
                                            "vectors' dot product is {:.3g})",
                                            drag.normalized().dot(lift.normalized())));
    }
    spec.forces.drag_direction = drag.normalized();
    spec.forces.lift_direction = lift.normalized();
  }
  if (spec.forces.average_from >= spec.t_end)
    fo.fail("average_from", fmt::format("must be before flow.t_end = {} s", spec.t_end));
  if (spec.forces.enabled) {
    for (const std::string& name : spec.forces.loads.patches) {
      bool wall = false;
      for (const BoundaryCondition& bc : spec.boundaries)
        wall = wall || (bc.patch == name && bc.kind == grid::BoundaryKind::Wall);
      if (!wall)
        fo.fail("patches", "'" + name + "' is not a patch with a [[flow.boundary]] of kind wall");
    }
  }
  return spec;
}

}  // namespace carena::flow
