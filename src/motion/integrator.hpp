// Time integrators of the 6-DOF equations, chosen by name (IntegratorRegistry).
//
// Use with a flow solver, once per non-linear iteration (iterative integrators, e.g. "pc3"):
//
//   integrator->initialize(system, loads_at_t0);        // once, forces of the initial state
//   for each time step:
//     integrator->predict(system, dt);                  // states extrapolated to t + dt
//     for each non-linear iteration:
//       move grids from system.states(); solve the flow; integrate forces -> loads
//       double change = integrator->correct(system, loads);   // implicit corrector
//       if (converged) break;
//
// After predict() the system's time is t + dt and every correct() rewrites the states at t + dt
// from the latest loads; the last correction of a step is the one kept. With a cheap force
// model, step() does all of this (explicit integrators, e.g. "rk4", only offer step()).
#pragma once

#include <vector>

#include "core/registry.hpp"
#include "motion/force_model.hpp"
#include "motion/motion_system.hpp"

namespace carena {
class Section;
}

namespace carena::motion {

class Integrator {
 public:
  static constexpr const char* registry_kind = "integrator";
  virtual ~Integrator() = default;

  /// Whether predict()/correct() may be called (once per non-linear iteration).
  virtual bool iterative() const = 0;
  /// Formal order of accuracy.
  virtual int order() const = 0;

  /// Loads at the current (initial) state; needed before the first predict().
  virtual void initialize(MotionSystem& system, const std::vector<Vec6>& loads);
  /// Start of a step: extrapolates the states to t + dt and sets the time to t + dt.
  virtual void predict(MotionSystem& system, double dt);
  /// Corrects the states at t + dt with loads evaluated at the latest states; returns the
  /// largest change of a state component since the previous prediction or correction.
  virtual double correct(MotionSystem& system, const std::vector<Vec6>& loads);

  /// What the next predict() and correct() depend on besides the system's states (the
  /// derivatives kept, the state at the step's start, the last loads), flat, for checkpoints;
  /// set_history() restores it. Empty for a method that keeps nothing between steps.
  virtual std::vector<double> history() const { return {}; }
  virtual void set_history(const std::vector<double>& history);
  /// One whole step of size dt, evaluating loads through `loads` as often as the method needs.
  virtual void step(MotionSystem& system, double dt, const LoadFunction& loads) = 0;
};

/// Created from the [motion] section.
using IntegratorRegistry = Registry<Integrator, const Section&>;

}  // namespace carena::motion
