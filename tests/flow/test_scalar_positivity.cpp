// ScalarStep::positive (flow::ScalarTransport), which the turbulence equations use: BDF2's
// history term 2 phi^n - phi^(n-1) / 2 is negative where phi fell by more than 4 over the last
// step, and the plain solve then gives a negative phi; the positive form lags it onto the
// diagonal, stays non-negative, and converges under repeated solves (outer iterations) to the
// plain equation's solution wherever that is positive.
#include <gtest/gtest.h>

#include <algorithm>

#include "flow/box_grid.hpp"
#include "flow/scalar_transport.hpp"

namespace carena::flow {
namespace {

struct Square {
  grid::Block block;
  Layout lay;
  Geometry geo;
  BoundaryMap bcs;
  Square()
      : block(make_box({.points = {9, 9, 2}, .upper = {1.0, 1.0, 0.1}})),
        lay(block),
        geo(block, lay),
        bcs(block, geo, walls()) {}
  static std::vector<BoundaryCondition> walls() {
    std::vector<BoundaryCondition> out;
    for (const char* name : {"imin", "imax", "jmin", "jmax"}) {
      BoundaryCondition bc;
      bc.patch = name;
      out.push_back(bc);
    }
    return out;
  }
};

/// phi^(n-1) = 10, phi^n = 1 everywhere (boundaries held at 1), production P, no flow,
/// a small diffusivity; `solves` solves of one BDF2 step (dt = 1) from the iterate phi^n.
std::vector<double> step(const Square& s, double production, bool positive, int solves) {
  std::vector<ScalarBoundary> bc;
  for (const char* name : {"imin", "imax", "jmin", "jmax"}) {
    ScalarBoundary b;
    b.patch = name;
    b.value = [](const Eigen::Vector3d&, double) { return 1.0; };
    bc.push_back(b);
  }
  LinearSolverSettings ls;
  ls.rtol = 1e-13;
  ScalarTransport phi("phi", s.geo, s.bcs, bc, ls);
  phi.set([](const Eigen::Vector3d&, double) { return 10.0; }, 0.0);
  phi.advance();
  std::fill(phi.value().begin(), phi.value().end(), 1.0);
  phi.advance();  // phi^(n-1) = 10, phi^n = 1, iterate 1
  const std::size_t n = s.lay.size();
  const std::array<std::vector<double>, 3> contra{
      std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  const std::vector<double> gamma(n, 1e-6), p(n, production);
  ScalarStep st;
  st.dt = 1.0;
  st.bdf = {1.5, -2.0, 0.5};
  st.contravariant = &contra;
  st.diffusivity = &gamma;
  st.production = &p;
  st.scheme = ConvectionScheme::FirstOrderUpwind;
  st.positive = positive;
  for (int k = 0; k < solves; ++k) phi.solve(st);
  return phi.value();
}

double centre(const Square& s, const std::vector<double>& phi) {
  return phi[s.lay.index(0, 4, 4, 0)];
}

TEST(ScalarPositivity, NegativeHistoryStaysNonNegative) {
  const Square s;
  // plain BDF2: 1.5 phi = 2 - 5 = -3, phi = -2 away from the boundaries
  EXPECT_NEAR(centre(s, step(s, 0.0, false, 1)), -2.0, 1e-6);
  for (int solves : {1, 2, 10}) {
    const auto phi = step(s, 0.0, true, solves);
    EXPECT_GE(*std::min_element(phi.begin(), phi.end()), 0.0) << solves << " solves";
    EXPECT_LT(centre(s, phi), 1e-2) << solves << " solves";
  }
}

TEST(ScalarPositivity, ConvergesToThePlainSolutionWhereThatIsPositive) {
  const Square s;
  // production 4: 1.5 phi = -3 + 4, phi = 2/3; the lagged form's fixed point is the same, and
  // the iteration contracts by 0.75 per solve near it (phi -> 4 / (1.5 + 3 / phi))
  EXPECT_NEAR(centre(s, step(s, 4.0, false, 1)), 2.0 / 3.0, 1e-6);
  const double one = centre(s, step(s, 4.0, true, 1));
  EXPECT_NEAR(one, 4.0 / 4.5, 1e-6);  // the first solve, from the iterate 1
  EXPECT_NEAR(centre(s, step(s, 4.0, true, 80)), 2.0 / 3.0, 1e-6);
}

// A zero-gradient boundary (imax) behind a steep rise inward: phi = 0.1 at the point next to it
// and 1 beyond. The second-order extrapolation (4 phi1 - phi2) / 3 = -0.2 would be negative;
// the positive form takes phi0 = phi1 there.
TEST(ScalarPositivity, ZeroGradientExtrapolatesAtFirstOrderWhereSecondWouldBeNegative) {
  const Square s;
  for (const bool positive : {false, true}) {
    std::vector<ScalarBoundary> bc;
    for (const char* name : {"imin", "jmin", "jmax"}) {
      ScalarBoundary b;
      b.patch = name;
      b.value = [](const Eigen::Vector3d& x, double) { return x.x() > 0.8 ? 0.1 : 1.0; };
      bc.push_back(b);
    }
    ScalarBoundary out;
    out.patch = "imax";
    out.kind = ScalarBoundary::Kind::ZeroGradient;
    bc.push_back(out);
    LinearSolverSettings ls;
    ls.rtol = 1e-13;
    ScalarTransport phi("phi", s.geo, s.bcs, bc, ls);
    phi.set([](const Eigen::Vector3d& x, double) { return x.x() > 0.8 ? 0.1 : 1.0; }, 0.0);
    phi.advance();
    const std::size_t n = s.lay.size();
    const std::array<std::vector<double>, 3> contra{
        std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
    const std::vector<double> gamma(n, 1e-9);
    ScalarStep st;
    st.dt = 1e-6;  // the interior keeps its values
    st.contravariant = &contra;
    st.diffusivity = &gamma;
    st.scheme = ConvectionScheme::FirstOrderUpwind;
    st.positive = positive;
    phi.solve(st);
    const double boundary = phi.value()[s.lay.index(0, 8, 4, 0)];
    if (positive) {
      EXPECT_NEAR(boundary, 0.1, 1e-9);
    } else {
      EXPECT_NEAR(boundary, (4.0 * 0.1 - 1.0) / 3.0, 1e-9);
    }
  }
}

}  // namespace
}  // namespace carena::flow
