// The [flow.body] section: a rigid body moved by the flow's loads on its walls (BodyCoupling).
#include "flow/body_config.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "core/case.hpp"
#include "core/schema.hpp"
#include "flow/frame_motion.hpp"
#include "motion/ship_config.hpp"

namespace carena::flow {

namespace {
const std::vector<double> zeros6{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};

const bool declared = SchemaRegistry::instance().add(
    SectionSchema("flow.body",
                  "A rigid body moved by the flow (6-DOF equations of motion, src/motion): the "
                  "loads on its wall patches, linear springs and an external load move the "
                  "blocks of [flow.motion] blocks (docs/overset.md, \"Bodies moved by the "
                  "flow\"). Axes are the grid's; eta is the rotation centre's displacement "
                  "from where the grid was built and z-y-x Euler angles")
        .add(KeySpec::boolean("enabled", false, "move the blocks by the body's equations"))
        .add(KeySpec::string("name", "body", "name in bodies.csv and summary.json"))
        .add(KeySpec::strings("patches", {},
                              "wall patches whose pressure and viscous loads act on the body "
                              "(required)"))
        .add(KeySpec::real("mass", 1.0, "kg",
                           "mass (of the grid's span, for a one-cell-thick 2D grid)")
                 .above(0.0))
        .add(KeySpec::reals("cg", {0.0, 0.0, 0.0}, "m", "centre of gravity, as built").length(3))
        .add(KeySpec::reals("rotation_centre", {0.0, 0.0, 0.0}, "m",
                            "centre of rotation as built (origin of eta, nu, the loads' "
                            "moments and the springs)")
                 .length(3))
        .add(KeySpec::reals("radii_of_gyration", {1.0, 1.0, 1.0}, "m",
                            "kxx, kyy, kzz about the centre of gravity")
                 .length(3))
        .add(KeySpec::reals("damping", zeros6, "-",
                            "linear damping per degree of freedom (SI: N s/m, N m s)")
                 .length(6))
        .add(KeySpec::reals("stiffness", zeros6, "-",
                            "linear springs about the position as built, per degree of "
                            "freedom (SI: N/m, N m/rad)")
                 .length(6))
        .add(KeySpec::reals("external_load", zeros6, "-",
                            "constant load in the grid's axes (SI: N, N m): a force through the "
                            "rotation centre and a moment that does not turn with the body")
                 .length(6))
        .add(KeySpec::reals("added_mass", zeros6, "-",
                            "estimate of the fluid's added mass per degree of freedom, body "
                            "axes (SI: kg, kg m^2): integrated implicitly with the body's mass, "
                            "its reaction to the grid's acceleration taken out of the loads; "
                            "needed for stability once the added mass is a sizeable part of "
                            "the mass, and without effect on a converged motion")
                 .length(6))
        .add(KeySpec::reals("initial_displacement", zeros6, "-",
                            "eta at the start (SI: m, rad): the blocks start displaced from "
                            "where they were built")
                 .length(6))
        .add(KeySpec::reals("initial_velocity", zeros6, "-",
                            "nu at the start, body axes (SI: m/s, rad/s)")
                 .length(6))
        .add(KeySpec::strings("free", {},
                              "free degrees of freedom (surge, sway, heave, roll, pitch, yaw; "
                              "the others keep their initial velocity)"))
        .add(KeySpec::string("integrator", "pc3",
                             "6-DOF integrator, predicted before and corrected after each "
                             "flow step: pc3 (AB3 / AM3)"))
        .add(KeySpec::integer("max_corrections", 1, "corrections per step (one: loose coupling)")
                 .range(1, 1))
        .add(KeySpec::real("tolerance", 0.0, "-", "unused with one correction per step")
                 .range(0.0, 1.0)));
const bool frame_declared = SchemaRegistry::instance().add(
    SectionSchema("flow.frame",
                  "A frame of the body hierarchy carrying grid blocks: it turns about an axis "
                  "fixed in its parent, the [flow.body] body or the inertial frame, by "
                  "delta(t) = angle + rate t + amplitude sin(2 pi frequency t) (a rudder on its "
                  "stock, a propeller on its shaft; docs/overset.md \"Frames on bodies\")",
                  true)
        .add(KeySpec::string("name", "frame", "name, for messages"))
        .add(KeySpec::strings("blocks", {}, "the blocks the frame carries (required)"))
        .add(KeySpec::string("parent", "body", "body ([flow.body]) or earth")
                 .choices({"body", "earth"}))
        .add(KeySpec::reals("point", {0.0, 0.0, 0.0}, "m", "a point of the axis, as built")
                 .length(3))
        .add(KeySpec::reals("axis", {0.0, 0.0, 1.0}, "-", "axis direction, as built").length(3))
        .add(KeySpec::real("angle", 0.0, "rad", "delta at t = 0 (e.g. \"10 deg\")"))
        .add(KeySpec::real("rate", 0.0, "rad/s", "constant turning rate (e.g. \"600 rpm\")"))
        .add(KeySpec::real("amplitude", 0.0, "rad", "amplitude of the sinusoidal part"))
        .add(KeySpec::real("frequency", 0.0, "Hz", "frequency of the sinusoidal part")
                 .range(0.0, 1e9)));
}  // namespace

std::shared_ptr<BodyCoupling> read_body(Case& config, const FlowCaseSpec& spec) {
  Section s = config.section("flow.body");
  if (!s.boolean("enabled")) return nullptr;
  BodySpec b;
  b.name = s.string("name");
  b.patches = s.strings("patches");
  if (b.patches.empty()) s.fail("patches", "name the wall patches whose loads move the body");
  for (const std::string& name : b.patches) {
    bool wall = false;
    for (const BoundaryCondition& bc : spec.boundaries)
      wall = wall || (bc.patch == name && bc.kind == grid::BoundaryKind::Wall);
    if (!wall)
      s.fail("patches", "'" + name + "' is not a patch with a [[flow.boundary]] of kind wall");
  }
  if (spec.settings.cfl > 0.0) {
    config.section("flow").fail("cfl",
                                "a body moved by the flow needs a fixed dt (its "
                                "integrator's history starts again at every change)");
  }
  b.rho = spec.forces.loads.rho;
  const auto vec6 = [&s](const char* key) {
    const auto v = s.reals(key);
    motion::Vec6 out;
    for (int i = 0; i < 6; ++i) out[i] = v[static_cast<std::size_t>(i)];
    return out;
  };
  b.stiffness = vec6("stiffness");
  b.external_load = vec6("external_load");
  b.added_mass = vec6("added_mass");
  b.initial.eta = vec6("initial_displacement");
  b.initial.nu = vec6("initial_velocity");
  for (int i = 0; i < 6; ++i) {
    if (b.stiffness[i] < 0.0) s.fail("stiffness", "springs must not be negative");
    if (b.added_mass[i] < 0.0) s.fail("added_mass", "an added mass must not be negative");
  }
  motion::RigidBody body = motion::rigid_body_from(s);
  bool any = false;
  for (const bool f : body.free()) any = any || f;
  if (!any) s.fail("free", "no degree of freedom is free: name at least one, or disable the body");
  const Section motion_section = config.section("flow.motion");
  if (spec.moving_blocks.empty()) {
    motion_section.fail("blocks",
                        "[flow.body] moves the blocks named here: name the body's blocks");
  }
  for (const char* key : {"velocity", "angular_velocity"}) {
    for (const double v : motion_section.reals(key)) {
      if (v != 0.0) {
        motion_section.fail(key,
                            "a prescribed motion and [flow.body] exclude each other; the "
                            "body's equations move the blocks");
      }
    }
  }
  if (motion_section.given("centre")) {
    motion_section.fail("centre",
                        "with [flow.body] the body's rotation_centre is the motion's centre");
  }
  std::unique_ptr<motion::Integrator> integrator;
  try {
    integrator = motion::IntegratorRegistry::instance().create(s.string("integrator"), s);
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    s.fail("integrator", e.what());
  }
  if (!integrator->iterative()) {
    s.fail("integrator", "'" + s.string("integrator") +
                             "' is explicit; the flow coupling predicts and corrects (pc3)");
  }
  return std::make_shared<BodyCoupling>(std::move(b), std::move(body), std::move(integrator), 0.0);
}

std::vector<FlowSettings::BlockMotion> read_frames(Case& config, const FlowCaseSpec& spec,
                                                   const grid::Grid& grid, bool body,
                                                   std::string& state_text) {
  std::vector<FlowSettings::BlockMotion> out;
  std::vector<std::string> on_body = spec.moving_blocks;  // blocks the body carries, in the end
  const auto index_of = [&grid](const std::string& name) {
    for (std::size_t b = 0; b < grid.blocks.size(); ++b)
      if (grid.blocks[b].name() == name) return static_cast<int>(b);
    return -1;
  };
  std::vector<std::string> taken = spec.moving_blocks;
  const std::vector<Section> frames = config.list("flow.frame");
  if (!frames.empty() && spec.settings.motion.moving() && spec.moving_blocks.empty()) {
    config.section("flow.motion")
        .fail("blocks",
              "the motion moves every block, so no [[flow.frame]] can carry some of "
              "them: name its blocks");
  }
  for (const Section& f : frames) {
    FlowSettings::BlockMotion m;
    AxisLaw law;
    const auto p = f.reals("point"), a = f.reals("axis");
    law.point = {p[0], p[1], p[2]};
    law.axis = {a[0], a[1], a[2]};
    if (!(law.axis.norm() > 0.0)) f.fail("axis", "the axis must not be zero");
    law.angle = f.real("angle");
    law.rate = f.real("rate");
    law.amplitude = f.real("amplitude");
    law.frequency = f.real("frequency");
    const bool on = f.string("parent") == "body";
    if (on && !body) f.fail("parent", "there is no [flow.body] (enabled) to carry the frame");
    const auto names = f.strings("blocks");
    if (names.empty()) f.fail("blocks", "name the blocks the frame carries");
    for (const std::string& name : names) {
      const int b = index_of(name);
      if (b < 0) f.fail("blocks", "the grid has no block '" + name + "'");
      if (std::find(taken.begin(), taken.end(), name) != taken.end())
        f.fail("blocks", "block '" + name + "' already moves with [flow.motion] or a frame");
      taken.push_back(name);
      m.blocks.push_back(b);
      if (on) on_body.push_back(name);
    }
    GridMotion parent;
    if (on) {
      parent = spec.settings.motion;
      m.parent = 0;
    }
    m.motion.centre = law.point;
    m.motion.driver = std::make_shared<FrameMotion>(f.string("name"), parent, law);
    state_text += fmt::format(" frame {} {} {} {} {} {} {} {} {} {}", on ? 1 : 0, law.point.x(),
                              law.point.y(), law.point.z(), law.axis.x(), law.axis.y(),
                              law.axis.z(), law.angle, law.rate, law.amplitude);
    state_text += fmt::format(" {}", law.frequency);
    for (const int b : m.blocks) state_text += fmt::format(" b{}", b);
    out.push_back(std::move(m));
  }
  if (body) {  // the body's walls lie on blocks it carries, directly or through its frames
    Section s = config.section("flow.body");
    const auto patches = s.strings("patches");
    for (const grid::Block& block : grid.blocks) {
      for (const grid::Patch& p : block.patches()) {
        if (std::find(patches.begin(), patches.end(), p.name) == patches.end()) continue;
        if (std::find(on_body.begin(), on_body.end(), block.name()) == on_body.end()) {
          s.fail("patches", "'" + p.name + "' lies on block '" + block.name() +
                                "', which the body does not carry ([flow.motion] blocks, or a "
                                "[[flow.frame]] on the body)");
        }
      }
    }
  }
  return out;
}

std::string body_state_text(const BodyCoupling& body) {
  const BodySpec& b = body.spec();
  const motion::RigidBody& r = body.system().body(0);
  const Eigen::Matrix3d& inertia = r.inertia_rotation_centre();
  std::string text = fmt::format(
      " body {} m {} cg {} {} {} rc {} {} {} I {} {} {} rho {}", b.name, r.mass(), r.cg().x(),
      r.cg().y(), r.cg().z(), r.rotation_centre().x(), r.rotation_centre().y(),
      r.rotation_centre().z(), inertia(0, 0), inertia(1, 1), inertia(2, 2), b.rho);
  for (int i = 0; i < 6; ++i) {
    text += fmt::format(" {} {} {} {} {}", b.stiffness[i], b.external_load[i], b.added_mass[i],
                        r.damping()[i], r.free()[static_cast<std::size_t>(i)] ? 1 : 0);
  }
  for (const std::string& p : b.patches) text += " " + p;
  return text;
}

}  // namespace carena::flow
