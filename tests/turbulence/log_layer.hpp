// The log layer (Wilcox 2006, section 4.6.1) as a closure input: with the friction velocity
// u_tau at height y, k = u_tau^2 / sqrt(beta*), omega = u_tau / (sqrt(beta*) kappa y),
// du/dy = u_tau / (kappa y). Shared by the SST and DDES closure tests.
#pragma once

#include <cmath>

#include "turbulence/sst.hpp"

namespace carena::turbulence::test {

inline SstPoint log_layer_point(const SstConstants& c, double ut, double y, double nu) {
  SstPoint p;
  p.k = ut * ut / std::sqrt(c.beta_star);
  p.omega = ut / (std::sqrt(c.beta_star) * c.kappa * y);
  p.nu = nu;
  p.wall_distance = y;
  p.grad_u(0, 1) = ut / (c.kappa * y);
  return p;
}

}  // namespace carena::turbulence::test
