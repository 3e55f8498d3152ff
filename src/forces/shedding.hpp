// Periodic vortex shedding from a force-coefficient history: the period from the upward
// crossings of the side force's mean (linear interpolation between samples; a crossing counts
// only once the force has been below the mean by a tenth of its half range since the last one,
// so that small noise about the mean does not add crossings), the Strouhal number St = L / (V T),
// and over the whole cycles between the first and last crossing the mean drag coefficient and
// the lift amplitude (half the peak-to-peak). The shortest and longest cycle and the fewest
// samples in a cycle are kept: shedding repeats over many samples, while step-to-step noise
// about a steady side force crosses its mean at irregular intervals a few samples apart (a
// conservative overset run's lift, amplitude 8e-4, rms step change 4.4e-4, read as St 5.66).
#pragma once

#include <optional>
#include <vector>

namespace carena::forces {

struct Shedding {
  double period = 0.0;
  double strouhal = 0.0;
  double mean_drag = 0.0;
  double lift_amplitude = 0.0;
  int cycles = 0;
  double shortest_period = 0.0;
  double longest_period = 0.0;
  int fewest_samples = 0;  ///< samples in the shortest cycle (by count)
  /// Whether the cycles repeat and are resolved: the shortest at least `ratio` times the
  /// longest, and every cycle over at least `samples` samples (an oscillation of the step
  /// itself, odd against even steps, has 2).
  [[nodiscard]] bool regular(double ratio = 0.5, int samples = 8) const {
    return shortest_period >= ratio * longest_period && fewest_samples >= samples;
  }
};

/// `t`, `drag` and `lift` sampled together; nullopt with fewer than three upward crossings.
std::optional<Shedding> analyse_shedding(const std::vector<double>& t,
                                         const std::vector<double>& drag,
                                         const std::vector<double>& lift, double length,
                                         double velocity);

}  // namespace carena::forces
