#include "analysis/grid_uncertainty.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace carena::analysis {

std::string to_string(GridConvergence c) {
  switch (c) {
    case GridConvergence::Monotonic: return "monotonic";
    case GridConvergence::Oscillatory: return "oscillatory";
    case GridConvergence::Converged: return "converged";
    case GridConvergence::Divergent: break;
  }
  return "divergent";
}

GridUncertainty grid_uncertainty(double s1, double s2, double s3, double r, double p_th) {
  if (!(r > 1.0) || !std::isfinite(r))
    throw Error(fmt::format("grid uncertainty: the refinement ratio must exceed 1 (got {})", r));
  if (!(p_th > 0.0) || !std::isfinite(p_th)) {
    throw Error(
        fmt::format("grid uncertainty: the theoretical order must be positive (got {})", p_th));
  }
  if (!std::isfinite(s1) || !std::isfinite(s2) || !std::isfinite(s3)) {
    throw Error(
        fmt::format("grid uncertainty: the solutions must be finite (got {}, {}, {})", s1, s2, s3));
  }
  GridUncertainty u;
  u.corrected = s1;
  const double e21 = s2 - s1, e32 = s3 - s2;
  if (e21 == 0.0) {  // the fine pair agrees exactly (R_G = 0): nothing left to estimate
    u.convergence = GridConvergence::Converged;
    return u;
  }
  if (e32 == 0.0) return u;  // divergent: the coarse pair agrees, the fine one does not
  u.ratio = e21 / e32;
  if (u.ratio > 0.0 && u.ratio < 1.0) {
    u.convergence = GridConvergence::Monotonic;
    u.order = std::log(e32 / e21) / std::log(r);
    const double rp = std::pow(r, u.order);
    u.error_estimate = e21 / (rp - 1.0);
    u.correction_factor = (rp - 1.0) / (std::pow(r, p_th) - 1.0);
    const double c = std::abs(1.0 - u.correction_factor), d = std::abs(u.error_estimate);
    if (c < 0.125) {
      u.uncertainty = (9.6 * c * c + 1.1) * d;
      u.corrected_uncertainty = (2.4 * c * c + 0.1) * d;
    } else {
      u.uncertainty = (2.0 * c + 1.0) * d;
      u.corrected_uncertainty = c * d;
    }
    u.corrected = s1 - u.error_estimate;
  } else if (u.ratio < 0.0 && u.ratio > -1.0) {
    u.convergence = GridConvergence::Oscillatory;
    u.uncertainty = 0.5 * (std::max({s1, s2, s3}) - std::min({s1, s2, s3}));
  }
  return u;
}

Validation validate(double d, double ud, double s, double us) {
  return {d - s, std::hypot(ud, us)};
}

}  // namespace carena::analysis
