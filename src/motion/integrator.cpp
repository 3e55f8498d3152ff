#include "motion/integrator.hpp"

#include "core/error.hpp"
#include "core/schema.hpp"

namespace carena::motion {

namespace {
const bool declared = SchemaRegistry::instance().add(
    SectionSchema("motion", "Time integration of the 6-DOF equations of motion.")
        .add(KeySpec::string("integrator", "rk4",
                             "integrator: rk4 (explicit, system-based runs) or pc3 (implicit "
                             "third-order predictor-corrector, once per non-linear iteration)"))
        .add(KeySpec::real("time_step", 0.1, "s", "time step").above(0.0))
        .add(KeySpec::integer("max_corrections", 3,
                              "pc3: corrections per step when forces are cheap (step())")
                 .range(1, 100))
        .add(KeySpec::real("tolerance", 1e-10, "-",
                           "pc3: stop correcting when the largest state change is below this")
                 .range(0.0, 1.0)));
}  // namespace

void Integrator::set_history(const std::vector<double>& history) {
  if (!history.empty())
    throw Error("this integrator keeps no history between steps; the checkpoint holds one");
}

void Integrator::initialize(MotionSystem& /*system*/, const std::vector<Vec6>& /*loads*/) {}

void Integrator::predict(MotionSystem& /*system*/, double /*dt*/) {
  throw Error(
      "this integrator is explicit: it cannot be driven once per non-linear iteration "
      "(use integrator = \"pc3\")");
}

double Integrator::correct(MotionSystem& system, const std::vector<Vec6>& /*loads*/) {
  predict(system, 0.0);
  return 0.0;
}

}  // namespace carena::motion
