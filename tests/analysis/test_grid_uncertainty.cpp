// Stern et al. (2001) grid uncertainty (src/analysis/grid_uncertainty.hpp) on solutions of known
// form S(h) = S0 + a h^p, for which the procedure must recover p and S0 exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/grid_uncertainty.hpp"
#include "core/error.hpp"

namespace carena::analysis {
namespace {

double solution(double h, double p) {
  return 3.0 + 0.2 * std::pow(h, p);
}

TEST(GridUncertainty, MonotonicAtTheTheoreticalOrderRecoversOrderAndError) {
  const double s1 = solution(0.1, 2.0), s2 = solution(0.2, 2.0), s3 = solution(0.4, 2.0);
  const GridUncertainty u = grid_uncertainty(s1, s2, s3, 2.0, 2.0);
  EXPECT_EQ(u.convergence, GridConvergence::Monotonic);
  EXPECT_NEAR(u.ratio, 0.25, 1e-12);
  EXPECT_NEAR(u.order, 2.0, 1e-12);
  EXPECT_NEAR(u.correction_factor, 1.0, 1e-12);
  EXPECT_NEAR(u.error_estimate, s1 - 3.0, 1e-14);  // delta*_RE = 0.2 * 0.01
  EXPECT_NEAR(u.corrected, 3.0, 1e-14);
  // |1 - C_G| = 0 < 0.125: U_G = 1.1 |delta*|, U_GC = 0.1 |delta*|
  EXPECT_NEAR(u.uncertainty, 1.1 * 0.002, 1e-14);
  EXPECT_NEAR(u.corrected_uncertainty, 0.1 * 0.002, 1e-14);
}

TEST(GridUncertainty, BelowTheTheoreticalOrderTheFactorOfSafetyGrows) {
  const double s1 = solution(0.1, 1.5), s2 = solution(0.2, 1.5), s3 = solution(0.4, 1.5);
  const GridUncertainty u = grid_uncertainty(s1, s2, s3, 2.0, 2.0);
  EXPECT_EQ(u.convergence, GridConvergence::Monotonic);
  EXPECT_NEAR(u.order, 1.5, 1e-12);
  const double c = (std::pow(2.0, 1.5) - 1.0) / 3.0;  // 0.6095: |1 - C_G| > 0.125
  EXPECT_NEAR(u.correction_factor, c, 1e-12);
  const double d = 0.2 * std::pow(0.1, 1.5);
  EXPECT_NEAR(u.error_estimate, d, 1e-14);
  EXPECT_NEAR(u.uncertainty, (2.0 * (1.0 - c) + 1.0) * d, 1e-14);
  EXPECT_NEAR(u.corrected_uncertainty, (1.0 - c) * d, 1e-14);
}

TEST(GridUncertainty, NearTheTheoreticalOrderTheQuadraticFactorApplies) {
  // p = 2.1 against 2: C_G = (2^2.1 - 1) / 3 = 1.0620, |1 - C_G| < 0.125
  const double s1 = solution(0.1, 2.1), s2 = solution(0.2, 2.1), s3 = solution(0.4, 2.1);
  const GridUncertainty u = grid_uncertainty(s1, s2, s3, 2.0, 2.0);
  const double c = (std::pow(2.0, 2.1) - 1.0) / 3.0, d = 0.2 * std::pow(0.1, 2.1);
  EXPECT_NEAR(u.uncertainty, (9.6 * (1.0 - c) * (1.0 - c) + 1.1) * d, 1e-14);
  EXPECT_NEAR(u.corrected_uncertainty, (2.4 * (1.0 - c) * (1.0 - c) + 0.1) * d, 1e-14);
}

TEST(GridUncertainty, OscillatoryAndDivergentStudies) {
  const GridUncertainty osc = grid_uncertainty(1.00, 1.02, 0.99, 2.0, 2.0);  // R_G = -0.67
  EXPECT_EQ(osc.convergence, GridConvergence::Oscillatory);
  EXPECT_NEAR(osc.uncertainty, 0.5 * (1.02 - 0.99), 1e-14);
  EXPECT_TRUE(osc.estimated());
  const GridUncertainty div = grid_uncertainty(1.00, 1.02, 1.03, 2.0, 2.0);  // R_G = 2
  EXPECT_EQ(div.convergence, GridConvergence::Divergent);
  EXPECT_FALSE(div.estimated());
  const GridUncertainty wild = grid_uncertainty(1.00, 1.05, 1.02, 2.0, 2.0);  // R_G = -1.67
  EXPECT_EQ(wild.convergence, GridConvergence::Divergent);
  const GridUncertainty same = grid_uncertainty(1.0, 1.0, 1.0, 2.0, 2.0);
  EXPECT_EQ(same.convergence, GridConvergence::Converged);
  EXPECT_EQ(same.uncertainty, 0.0);
  EXPECT_EQ(grid_uncertainty(1.0, 1.1, 1.1, 2.0, 2.0).convergence, GridConvergence::Divergent);
  EXPECT_EQ(grid_uncertainty(1.0, 1.0, 1.1, 2.0, 2.0).convergence, GridConvergence::Converged);
}

TEST(GridUncertainty, RejectsMeaninglessInput) {
  EXPECT_THROW(grid_uncertainty(1.0, 1.1, 1.2, 1.0, 2.0), Error);
  EXPECT_THROW(grid_uncertainty(1.0, 1.1, 1.2, 2.0, 0.0), Error);
  EXPECT_THROW(grid_uncertainty(1.0, std::nan(""), 1.2, 2.0, 2.0), Error);
}

TEST(GridUncertainty, ValidationComparesTheErrorWithTheCombinedUncertainty) {
  const Validation v = validate(2.69e-3, 0.0, 2.67e-3, 0.03e-3);
  EXPECT_NEAR(v.error, 0.02e-3, 1e-15);
  EXPECT_NEAR(v.uncertainty, 0.03e-3, 1e-15);
  EXPECT_TRUE(v.validated());
  EXPECT_FALSE(validate(2.69e-3, 0.0, 2.60e-3, 0.03e-3).validated());
}

}  // namespace
}  // namespace carena::analysis
