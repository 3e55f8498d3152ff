#include "forces/shedding.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace carena::forces {

std::optional<Shedding> analyse_shedding(const std::vector<double>& t,
                                         const std::vector<double>& drag,
                                         const std::vector<double>& lift, double length,
                                         double velocity) {
  if (t.size() != drag.size() || t.size() != lift.size())
    throw Error("shedding analysis: time, drag and lift histories differ in length");
  if (!(length > 0.0) || !(velocity > 0.0))
    throw Error("shedding analysis: reference length and velocity must be positive");
  if (t.size() < 3) return std::nullopt;
  double mean = 0.0;
  for (double v : lift) mean += v;
  mean /= static_cast<double>(lift.size());
  const auto [low, high] = std::minmax_element(lift.begin(), lift.end());
  const double band = 0.1 * 0.5 * (*high - *low);  // hysteresis below the mean
  std::vector<double> up;
  std::vector<std::size_t> at;
  bool armed = false;  // below mean - band since the last crossing counted
  for (std::size_t n = 1; n < lift.size(); ++n) {
    const double a = lift[n - 1] - mean, b = lift[n] - mean;
    if (a < -band) armed = true;
    if (armed && a < 0.0 && b >= 0.0) {
      up.push_back(t[n - 1] + (t[n] - t[n - 1]) * (-a) / (b - a));
      at.push_back(n);
      armed = false;
    }
  }
  if (up.size() < 3) return std::nullopt;
  Shedding s;
  s.cycles = static_cast<int>(up.size() - 1);
  s.period = (up.back() - up.front()) / s.cycles;
  s.strouhal = length / (velocity * s.period);
  s.shortest_period = up[1] - up[0];
  s.longest_period = s.shortest_period;
  s.fewest_samples = static_cast<int>(at[1] - at[0]);
  for (std::size_t n = 2; n < up.size(); ++n) {
    s.shortest_period = std::min(s.shortest_period, up[n] - up[n - 1]);
    s.longest_period = std::max(s.longest_period, up[n] - up[n - 1]);
    s.fewest_samples = std::min(s.fewest_samples, static_cast<int>(at[n] - at[n - 1]));
  }
  // Time-weighted mean (trapezoids: the samples of variable steps are unevenly spaced).
  double lo = lift[at.front()], hi = lift[at.front()], span = 0.0;
  for (std::size_t n = at.front(); n < at.back(); ++n) {
    const double h = t[n + 1] - t[n];
    s.mean_drag += 0.5 * h * (drag[n] + drag[n + 1]);
    span += h;
    lo = std::min(lo, lift[n]);
    hi = std::max(hi, lift[n]);
  }
  s.mean_drag /= span;
  s.lift_amplitude = 0.5 * (hi - lo);
  return s;
}

}  // namespace carena::forces
