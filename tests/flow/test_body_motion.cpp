// A body moved by the flow ([flow.body], issue 7: overset grids driven by the body's equations
// of motion), end to end through `carena run`: a cylinder on a linear spring, free in sway,
// released 0.02 D from rest in fluid at rest (cases/overset_cylinder_free_decay.toml: its
// O-grid moves inside a resting background, assembled again every step).
//
// Reference: the linear (small-amplitude) unsteady Stokes flow around an oscillating cylinder
// (Stokes 1851, "On the effect of the internal friction of fluids on the motion of
// pendulums", Trans. Cambridge Phil. Soc. 9, gave its limits; the closed form in modified
// Bessel functions is Stuart's, "Unsteady boundary layers", in Rosenhead (ed.), "Laminar
// Boundary Layers", Oxford 1963). For a displacement X e^(st) the fluid's force per span is
//   F = -m_f s^2 X [1 + 4 K1(l) / (l K0(l))],   l = R sqrt(s / nu),   m_f = rho pi R^2,
// which for s = i omega and large beta = D^2 f / nu gives Wang's (1968) added-mass coefficient
// 1 + 4 (pi beta)^-1/2 + ... and damping. The free decay of mass m on spring k is then the root
// s = -sigma + i omega_d of (m + m_f G(s)) s^2 + k = 0, G = 1 + 4 K1 / (l K0): at mass ratio 2
// and beta = 50, omega_d = 3.13503 rad/s and sigma = 0.166520 1/s (against sqrt(k/m) =
// 4.050 rad/s without the fluid, and sqrt(k/(m + m_f)) = 3.307 with potential flow alone).
//
// Measured (23 Dec, one core), from the zero crossings and extrema after the first:
//   full form (129 x 61 O-grid in 121 x 121, dt = T/100, six periods, 72 s):
//     omega_d -0.09 %, sigma +0.21 % (dt = T/200: -0.05 %, +0.10 %; T/400: -0.015 %, +0.03 %);
//   short form (65 x 31 in 61 x 61, dt = T/50, four periods, 12 s): omega_d -0.16 %,
//     sigma +1.41 %.
// Bands: omega_d within 0.5 % and sigma within 3 % (full) or 4 % (short): the theory is linear
// and the run has KC = 2 pi A / D = 0.13 at the start, and the successive half cycles' decay
// rates differ by about 4 % of their mean (a small drift of the equilibrium), which the fit
// averages. A coupling that dropped the fluid's loads would be 29 % off in frequency and would
// not decay; one that kept only the pressure's inertia (potential flow) 5.5 % off.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/runner.hpp"
#include "support/validation.hpp"

namespace carena {
namespace {

namespace fs = std::filesystem;
using Complex = std::complex<double>;

/// K1(z) / K0(z) by the asymptotic expansion of K_n (Abramowitz & Stegun 9.7.2), for |z| large
/// (about 9 here: fourteen terms leave 6e-9, near the series' best at this |z|) and |arg z| < 3 pi
/// / 2.
Complex bessel_k_ratio(Complex z) {
  const auto series = [&z](double order) {
    const double mu = 4.0 * order * order;
    Complex sum = 1.0, term = 1.0;
    for (int k = 1; k <= 14; ++k) {
      const double odd = 2.0 * k - 1.0;
      term *= (mu - odd * odd) / (static_cast<double>(k) * 8.0) / z;
      sum += term;
    }
    return sum;
  };
  return series(1.0) / series(0.0);
}

struct StokesCylinder {
  double nu = 0.01, radius = 0.5, mf = 0.0;  ///< m_f = rho pi R^2 times the span
  Complex g(Complex s) const {
    const Complex l = radius * std::sqrt(s / nu);
    return 1.0 + 4.0 * bessel_k_ratio(l) / l;
  }
  /// The root s = -sigma + i omega_d near the potential-flow frequency, by Newton's method.
  Complex free_decay(double m, double k) const {
    Complex s(0.0, std::sqrt(k / (m + mf)));
    const auto f = [&](Complex x) { return (m + mf * g(x)) * x * x + k; };
    for (int it = 0; it < 50; ++it) {
      const Complex h = 1e-7 * std::abs(s);
      const Complex step = f(s) / ((f(s + h) - f(s - h)) / (2.0 * h));
      s -= step;
      if (std::abs(step) < 1e-13 * std::abs(s)) break;
    }
    return s;
  }
};

TEST(BodyMotion, BesselRatioMatchesTabulatedValues) {
  // scipy.special.kv(1, z) / kv(0, z) at z = 8.862269 exp(i pi / 4) (the case's l at
  // omega = pi): 1.03979396 - 0.03842609 i (computed once with SciPy 1.10.1, Debian 12)
  const Complex z = std::polar(8.862269254527580, M_PI / 4.0);
  const Complex r = bessel_k_ratio(z);
  EXPECT_NEAR(r.real(), 1.03979396, 2e-8);
  EXPECT_NEAR(r.imag(), -0.03842609, 2e-8);
  // Wang's (1968) added-mass coefficient at beta = 50: 1 + 4 (pi beta)^-1/2 + (pi beta)^-3/2
  StokesCylinder c;
  const double beta = 50.0, omega = 2.0 * M_PI * beta * c.nu;  // D = 1
  const double pb = M_PI * beta;
  EXPECT_NEAR(c.g(Complex(0.0, omega)).real(), 1.0 + 4.0 / std::sqrt(pb) + std::pow(pb, -1.5),
              2e-4);
}

struct Decay {
  double omega = 0.0, sigma = 0.0;
};

/// The damped angular frequency from the zero crossings of eta y and the decay rate from its
/// extrema (parabolas through the three samples around each), by least squares over those after
/// the first (the start from rest is not yet the free mode).
Decay measure(const fs::path& bodies_csv) {
  std::ifstream in(bodies_csv);
  std::string line;
  std::getline(in, line);
  std::vector<double> t, y;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    t.push_back(v.at(1));
    y.push_back(v.at(3));
  }
  std::vector<double> crossings, peak_t, peak_log;
  for (std::size_t i = 0; i + 1 < y.size(); ++i) {
    if (y[i] * y[i + 1] < 0.0)
      crossings.push_back(t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i]));
    if (i > 0 && std::abs(y[i]) >= std::abs(y[i - 1]) && std::abs(y[i]) > std::abs(y[i + 1])) {
      const double a = 0.5 * (y[i + 1] + y[i - 1] - 2.0 * y[i]), b = 0.5 * (y[i + 1] - y[i - 1]);
      peak_t.push_back(t[i] - b / (2.0 * a) * (t[i + 1] - t[i]));
      peak_log.push_back(std::log(std::abs(y[i] - b * b / (4.0 * a))));
    }
  }
  const auto slope = [](const std::vector<double>& x, const std::vector<double>& v) {
    double sx = 0, sv = 0, sxx = 0, sxv = 0;
    const double n = static_cast<double>(x.size() - 1);
    for (std::size_t i = 1; i < x.size(); ++i) {
      sx += x[i];
      sv += v[i];
      sxx += x[i] * x[i];
      sxv += x[i] * v[i];
    }
    return (n * sxv - sx * sv) / (n * sxx - sx * sx);
  };
  Decay d;
  if (crossings.size() < 4 || peak_t.size() < 4) return d;
  std::vector<double> index;
  for (std::size_t i = 0; i < crossings.size(); ++i) index.push_back(static_cast<double>(i));
  d.omega = M_PI / slope(index, crossings);  // a zero crossing every half period
  d.sigma = -slope(peak_t, peak_log);
  return d;
}

TEST(BodyMotion, SpringMountedCylinderDecaysAsTheUnsteadyStokesTheory) {
  const bool full = testing::full_validation();
  RunOptions o;
  o.case_file = fs::path(CARENA_SOURCE_DIR) /
                (full ? "cases/overset_cylinder_free_decay.toml"
                      : "tests/flow/cases/overset_cylinder_free_decay_short.toml");
  o.output =
      fs::path(CARENA_BINARY_DIR) / "test-output" / "body_motion" / (full ? "full" : "short");
  o.overwrite = true;
  const fs::path dir = run_case(o);
  const Decay d = measure(dir / "bodies.csv");
  StokesCylinder c;
  c.mf = M_PI * 0.25 * 0.1;  // rho = 1, span 0.1 m
  const Complex s = c.free_decay(2.0 * c.mf, 2.5766216);
  const double omega = s.imag(), sigma = -s.real();
  std::printf("omega_d %.5f (theory %.5f, %+.2f %%), sigma %.5f (theory %.5f, %+.2f %%)\n", d.omega,
              omega, 100.0 * (d.omega / omega - 1.0), d.sigma, sigma,
              100.0 * (d.sigma / sigma - 1.0));
  EXPECT_NEAR(omega, 3.13503, 2e-5);  // the reference itself (SciPy's Bessel functions agree)
  EXPECT_NEAR(sigma, 0.166520, 2e-6);
  EXPECT_NEAR(d.omega, omega, 0.005 * omega);
  EXPECT_NEAR(d.sigma, sigma, (full ? 0.03 : 0.04) * sigma);
  char buf[1200];
  std::snprintf(
      buf, sizeof buf,
      "### Spring-mounted cylinder released in fluid at rest (issue 7: a body moved by the "
      "flow)\n\n%s form: cases/overset_cylinder_free_decay.toml%s. Mass ratio 2, beta = 50, "
      "released 0.02 D from rest; the O-grid moves in sway inside the resting background, "
      "driven by the flow's loads. Reference: the unsteady Stokes flow of an oscillating "
      "cylinder (Stokes 1851; Stuart 1963), free-decay root of (m + m_f G(s)) s^2 + k = 0. Bands: "
      "omega_d "
      "within 0.5 %%, sigma within %s.\n\n| | damped frequency omega_d [rad/s] | decay rate "
      "sigma [1/s] |\n|---|---|---|\n| carena | %.5f (%+.2f %%) | %.5f (%+.2f %%) |\n| "
      "unsteady Stokes theory | %.5f | %.5f |\n| without the fluid | %.5f | 0 |\n\n"
      "![body motion](body_motion_decay.png)\n",
      full ? "Full" : "Short",
      full ? " (129 x 61 O-grid in a 121 x 121 background, dt = T / 100, six periods)"
           : " at half the points in each direction, dt = T / 50, four periods",
      full ? "3 %" : "4 %", d.omega, 100.0 * (d.omega / omega - 1.0), d.sigma,
      100.0 * (d.sigma / sigma - 1.0), omega, sigma, std::sqrt(2.5766216 / (2.0 * c.mf)));
  const fs::path vdir = testing::write_validation_section("body_motion", buf);
  if (!vdir.empty()) {
    fs::copy_file(dir / "bodies.png", vdir / "body_motion_decay.png",
                  fs::copy_options::overwrite_existing);
  }
}

}  // namespace
}  // namespace carena
