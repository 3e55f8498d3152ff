// Periodic vortex shedding from a force-coefficient history: the period from the upward
// crossings of the side force's mean (linear interpolation between samples), the Strouhal number
// St = L / (V T), and over the whole cycles between the first and last crossing the mean drag
// coefficient and the lift amplitude (half the peak-to-peak). The shortest and longest cycle
// are kept: shedding repeats, so they differ little, while step-to-step noise about a steady
// side force crosses its mean at irregular intervals (a conservative overset run's lift jitter
// of 1e-4 read as St 5.7).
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
  /// Whether the cycles repeat: the shortest at least `ratio` times the longest.
  [[nodiscard]] bool regular(double ratio = 0.5) const {
    return shortest_period >= ratio * longest_period;
  }
};

/// `t`, `drag` and `lift` sampled together; nullopt with fewer than three upward crossings.
std::optional<Shedding> analyse_shedding(const std::vector<double>& t,
                                         const std::vector<double>& drag,
                                         const std::vector<double>& lift, double length,
                                         double velocity);

}  // namespace carena::forces
