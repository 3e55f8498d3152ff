// Surface force integration (src/forces): exact results on flat plates, closure on a sphere
// (uniform pressure and uniform stress give no net force), second-order convergence of the
// buoyancy-like force of a linear pressure on a sphere, per-cell weights and bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/error.hpp"
#include "forces/shedding.hpp"
#include "forces/surface_loads.hpp"

using carena::forces::integrate;
using carena::forces::Loads;
using carena::forces::SurfaceNodes;

namespace {

constexpr double kPi = std::numbers::pi;

/// A flat plate in z = z0, [x0, x0 + lx] x [y0, y0 + ly], nu x nv nodes; u along x, v along y,
/// so x_u x x_v = +z.
SurfaceNodes plate(int nu, int nv, double x0, double y0, double lx, double ly, double z0) {
  SurfaceNodes s;
  s.nu = nu;
  s.nv = nv;
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i)
      s.x.emplace_back(x0 + lx * i / (nu - 1), y0 + ly * j / (nv - 1), z0);
  }
  s.p.assign(s.x.size(), 0.0);
  return s;
}

/// A sphere of radius r by longitude (u, seam repeated) and latitude (v, pole to pole):
/// x_u x x_v points inward, so the body normal sign is -1.
SurfaceNodes sphere(int nu, int nv, double r) {
  SurfaceNodes s;
  s.nu = nu;
  s.nv = nv;
  for (int j = 0; j < nv; ++j) {
    const double th = kPi * j / (nv - 1);
    for (int i = 0; i < nu; ++i) {
      const double ph = 2.0 * kPi * i / (nu - 1);
      s.x.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph),
                       r * std::cos(th));
    }
  }
  s.p.assign(s.x.size(), 0.0);
  return s;
}

}  // namespace

TEST(SurfaceLoads, PlateForceOfALinearPressureAndMomentOfAUniformOneAreExact) {
  // p = a + b x + c y: the cell mean is the centroid value, so the force -int p dA n is exact.
  // The moment's integrand (x - centre) p is quadratic, which the cell rule integrates exactly
  // only for uniform p: checked with p = a.
  SurfaceNodes s = plate(7, 5, 1.0, -2.0, 3.0, 2.0, 0.5);
  const double a = 2.0, b = 0.7, c = -1.3;
  for (std::size_t q = 0; q < s.x.size(); ++q) s.p[q] = a + b * s.x[q].x() + c * s.x[q].y();
  const Eigen::Vector3d centre(0.3, 0.1, -0.2);
  const Loads l = integrate(s, 1, centre);
  // Area 6 over x in [1, 4], y in [-2, 0]: int p dA = 6 a + 15 b - 6 c.
  const double ip = 6.0 * a + 15.0 * b - 6.0 * c;
  EXPECT_NEAR(l.pressure_force.z(), -ip, 1e-12);
  EXPECT_NEAR(l.pressure_force.x(), 0.0, 1e-14);
  EXPECT_NEAR(l.area, 6.0, 1e-12);
  // The body on the other side sees the opposite force.
  EXPECT_NEAR(integrate(s, -1, centre).pressure_force.z(), ip, 1e-12);
  // Uniform p: M = (r_c - centre) x F with r_c the plate centre (2.5, -1, 0.5).
  s.p.assign(s.x.size(), a);
  const Loads u = integrate(s, 1, centre);
  const Eigen::Vector3d f(0.0, 0.0, -6.0 * a);
  const Eigen::Vector3d m = (Eigen::Vector3d(2.5, -1.0, 0.5) - centre).cross(f);
  EXPECT_LT((u.pressure_moment - m).norm(), 1e-12) << u.pressure_moment.transpose();
}

TEST(SurfaceLoads, UniformStressOnAPlateGivesTauDotNArea) {
  SurfaceNodes s = plate(4, 6, 0.0, 0.0, 2.0, 0.5, 0.0);
  Eigen::Matrix3d tau;
  tau << 0.1, 0.2, 0.3, 0.2, -0.4, 0.5, 0.3, 0.5, 0.6;
  s.tau.assign(s.x.size(), tau);
  const Loads l = integrate(s, 1, Eigen::Vector3d::Zero());
  EXPECT_TRUE(l.viscous_force.isApprox(tau.col(2) * 1.0, 1e-13)) << l.viscous_force.transpose();
  EXPECT_TRUE(l.pressure_force.isZero(0.0));
}

TEST(SurfaceLoads, ClosedSphereUniformPressureAndStressGiveNoForce) {
  SurfaceNodes s = sphere(25, 13, 1.7);
  s.p.assign(s.x.size(), 3.5);
  Eigen::Matrix3d tau;
  tau << 1.0, 0.5, -0.2, 0.5, 2.0, 0.1, -0.2, 0.1, -1.0;
  s.tau.assign(s.x.size(), tau);
  const Loads l = integrate(s, -1, Eigen::Vector3d(0.2, 0.0, 0.0));
  EXPECT_LT(l.pressure_force.norm(), 1e-13);
  EXPECT_LT(l.viscous_force.norm(), 1e-13);
  EXPECT_LT(l.pressure_moment.norm(), 1e-13);
}

TEST(SurfaceLoads, LinearPressureOnASphereConvergesAtSecondOrder) {
  // p = g x: F = -int_V grad p dV = -(4/3) pi r^3 g e_x (Archimedes); the area tends to
  // 4 pi r^2. Three grids, each twice as fine; observed order of both errors >= 1.9.
  const double r = 0.8, g = 2.0;
  const double exact_f = -4.0 / 3.0 * kPi * r * r * r * g, exact_a = 4.0 * kPi * r * r;
  double ef[3], ea[3];
  for (int level = 0; level < 3; ++level) {
    const int nu = 16 * (1 << level) + 1, nv = 8 * (1 << level) + 1;
    SurfaceNodes s = sphere(nu, nv, r);
    for (std::size_t q = 0; q < s.x.size(); ++q) s.p[q] = g * s.x[q].x();
    const Loads l = integrate(s, -1, Eigen::Vector3d::Zero());
    ef[level] = std::abs(l.pressure_force.x() - exact_f);
    ea[level] = std::abs(l.area - exact_a);
    EXPECT_LT(std::abs(l.pressure_force.y()), 1e-12);
    EXPECT_LT(std::abs(l.pressure_force.z()), 1e-12);
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_GE(std::log2(ef[k] / ef[k + 1]), 1.9) << "force, level " << k;
    EXPECT_GE(std::log2(ea[k] / ea[k + 1]), 1.9) << "area, level " << k;
  }
  // Sanity bound on the finest grid (65 x 33 nodes, 5.6 degree cells): 0.44 % measured; a
  // first-order scheme would leave several per cent.
  EXPECT_LT(ef[2] / std::abs(exact_f), 1e-2);
}

TEST(SurfaceLoads, CellWeightsShareAnOverlappedSurface) {
  // Two patches covering x in [0, 2] and [1, 3] on the same plane; the overlap [1, 2] carries
  // weight 1/2 in each, so the union's area (3) and force are counted once.
  SurfaceNodes a = plate(5, 3, 0.0, 0.0, 2.0, 1.0, 0.0), b = plate(5, 3, 1.0, 0.0, 2.0, 1.0, 0.0);
  a.p.assign(a.x.size(), 1.0);
  b.p.assign(b.x.size(), 1.0);
  std::vector<double> wa(8, 1.0), wb(8, 1.0);
  for (int j = 0; j < 2; ++j) {
    for (int i = 2; i < 4; ++i)
      wa[static_cast<std::size_t>(i) + 4 * static_cast<std::size_t>(j)] = 0.5;
    for (int i = 0; i < 2; ++i)
      wb[static_cast<std::size_t>(i) + 4 * static_cast<std::size_t>(j)] = 0.5;
  }
  Loads l = integrate(a, 1, Eigen::Vector3d::Zero(), wa);
  l += integrate(b, 1, Eigen::Vector3d::Zero(), wb);
  EXPECT_NEAR(l.area, 3.0, 1e-13);
  EXPECT_NEAR(l.pressure_force.z(), -3.0, 1e-13);
  // Without the weights the overlap counts twice.
  EXPECT_NEAR(
      integrate(a, 1, Eigen::Vector3d::Zero()).area + integrate(b, 1, Eigen::Vector3d::Zero()).area,
      4.0, 1e-13);
}

TEST(SurfaceLoads, InconsistentInputIsAnError) {
  SurfaceNodes s = plate(3, 3, 0.0, 0.0, 1.0, 1.0, 0.0);
  s.p.pop_back();
  EXPECT_THROW(integrate(s, 1, Eigen::Vector3d::Zero()), carena::Error);
  s.p.push_back(0.0);
  EXPECT_THROW(integrate(s, 1, Eigen::Vector3d::Zero(), {1.0}), carena::Error);
  EXPECT_THROW(integrate(s, 0, Eigen::Vector3d::Zero()), carena::Error);
  s.nu = 1;
  EXPECT_THROW(integrate(s, 1, Eigen::Vector3d::Zero()), carena::Error);
}

TEST(Shedding, RecoversPeriodMeanDragAndLiftAmplitudeOfASyntheticSignal) {
  // Cl = 0.33 sin(2 pi f t + 0.4) + 0.01, Cd = 1.34 + 0.02 sin(4 pi f t): St = f L / V with
  // f = 0.164, L = 1, V = 1, sampled at 200 points a cycle over eight cycles. The crossing
  // times are interpolated linearly: error O(dt^2) on the period.
  const double f = 0.164, dt = 1.0 / (200.0 * f);
  std::vector<double> t, cd, cl;
  for (int n = 0; n < 1600; ++n) {
    t.push_back(n * dt);
    cl.push_back(0.33 * std::sin(2.0 * kPi * f * t.back() + 0.4) + 0.01);
    cd.push_back(1.34 + 0.02 * std::sin(4.0 * kPi * f * t.back()));
  }
  const auto s = carena::forces::analyse_shedding(t, cd, cl, 1.0, 1.0);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->strouhal, f, 1e-5 * f);
  EXPECT_EQ(s->cycles, 7);
  EXPECT_NEAR(s->mean_drag, 1.34, 1e-3);
  EXPECT_NEAR(s->lift_amplitude, 0.33, 1e-3);  // samples miss the peak by O(dt^2)
  // A steady lift has no crossings.
  const std::vector<double> flat(t.size(), 0.2);
  EXPECT_FALSE(carena::forces::analyse_shedding(t, cd, flat, 1.0, 1.0).has_value());
  EXPECT_THROW(carena::forces::analyse_shedding(t, cd, {1.0}, 1.0, 1.0), carena::Error);
  // Unevenly spaced samples, as variable time steps give: steps seven times shorter where the
  // drag is above its mean. A sample mean would come out about 0.2 high; the time-weighted
  // (trapezoid) mean stays at 1.34 to the rule's O(h^2).
  std::vector<double> tu, cdu, clu;
  double tt = 0.0;
  for (int n = 0; n < 3200; ++n) {
    tu.push_back(tt);
    const double phase = std::cos(2.0 * kPi * f * tt);
    clu.push_back(0.33 * std::sin(2.0 * kPi * f * tt));
    cdu.push_back(1.34 + 0.5 * phase);
    tt += (phase > 0.0 ? 0.25 : 1.75) * dt;
  }
  const auto u = carena::forces::analyse_shedding(tu, cdu, clu, 1.0, 1.0);
  ASSERT_TRUE(u.has_value());
  EXPECT_NEAR(u->mean_drag, 1.34, 2e-3);
  EXPECT_NEAR(u->strouhal, f, 1e-3 * f);
  EXPECT_TRUE(s->regular());
  EXPECT_NEAR(s->shortest_period, 1.0 / f, 1e-3 / f);
  EXPECT_NEAR(s->longest_period, 1.0 / f, 1e-3 / f);
}

TEST(Shedding, NoiseAboutASteadySideForceIsNotRegular) {
  // A steady side force with step-to-step jitter (a linear congruential sequence, 1e-3), as a
  // conservative overset run before shedding gives: it crosses its mean every few samples at
  // irregular intervals, which the period alone would read as St of order 5.
  std::vector<double> t, cd, cl;
  std::uint32_t state = 12345u;
  for (int n = 0; n < 200; ++n) {
    state = 1664525u * state + 1013904223u;
    t.push_back(0.05 * n);
    cd.push_back(1.28);
    cl.push_back(1e-3 * (static_cast<double>(state >> 8) / 16777216.0 - 0.5));
  }
  const auto s = carena::forces::analyse_shedding(t, cd, cl, 1.0, 1.0);
  ASSERT_TRUE(s.has_value());
  EXPECT_GT(s->strouhal, 1.0);
  EXPECT_FALSE(s->regular());
  // Shedding whose period drifts by 20 % over the window (a wake settling) stays regular.
  std::vector<double> drift;
  double phase = 0.0;
  for (int n = 0; n < 2000; ++n) {
    drift.push_back(0.3 * std::sin(phase));
    phase += 2.0 * kPi * 0.05 * 0.164 * (1.0 + 0.2 * n / 2000.0);
  }
  std::vector<double> td(drift.size()), cdd(drift.size(), 1.3);
  for (std::size_t n = 0; n < td.size(); ++n) td[n] = 0.05 * static_cast<double>(n);
  const auto d = carena::forces::analyse_shedding(td, cdd, drift, 1.0, 1.0);
  ASSERT_TRUE(d.has_value());
  EXPECT_TRUE(d->regular());
  // Small noise on real shedding (+-0.01, 3 % of its amplitude, every step) adds no crossings: the
  // hysteresis below the mean. Without it the noise next to a crossing added one (18 cycles
  // counted instead of 17; checked).
  std::vector<double> noisy(drift);
  std::uint32_t seed = 777u;
  for (double& v : noisy) {
    seed = 1664525u * seed + 1013904223u;
    v += 0.02 * (static_cast<double>(seed >> 8) / 16777216.0 - 0.5);
  }
  const auto nd = carena::forces::analyse_shedding(td, cdd, noisy, 1.0, 1.0);
  ASSERT_TRUE(nd.has_value());
  EXPECT_TRUE(nd->regular());
  EXPECT_EQ(nd->cycles, d->cycles);
  EXPECT_NEAR(nd->strouhal, d->strouhal, 1e-3 * d->strouhal);
  // An odd-even oscillation of the step (+e, -e, ...) repeats exactly, every 2 samples: not
  // resolved, so not shedding.
  std::vector<double> odd_even(200), t2(200), cd2(200, 1.3);
  for (std::size_t n = 0; n < odd_even.size(); ++n) {
    t2[n] = 0.05 * static_cast<double>(n);
    odd_even[n] = n % 2 == 0 ? 1e-3 : -1e-3;
  }
  const auto oe = carena::forces::analyse_shedding(t2, cd2, odd_even, 1.0, 1.0);
  ASSERT_TRUE(oe.has_value());
  EXPECT_EQ(oe->fewest_samples, 2);
  EXPECT_FALSE(oe->regular());
}
