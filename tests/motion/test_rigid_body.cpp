// Analytic tests of the rigid-body equations and the integrators.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/error.hpp"
#include "motion/kinematics.hpp"
#include "motion/motion_system.hpp"
#include "motion/pc3_integrator.hpp"
#include "motion/rk4_integrator.hpp"

namespace carena::motion {
namespace {

RigidBody box(double mass, const Vec3& inertia, const Vec3& cg, const Vec3& centre) {
  return RigidBody(mass, inertia.asDiagonal(), cg, centre);
}

TEST(Kinematics, EulerMatrixAndRatesAreConsistent) {
  const Vec3 e(0.3, -0.2, 1.1);
  const Mat3 r = rotation_ship_to_earth(e);
  EXPECT_NEAR((r * r.transpose() - Mat3::Identity()).norm(), 0.0, 1e-14);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  EXPECT_NEAR((euler_from_rotation(r) - e).norm(), 0.0, 1e-14);
  EXPECT_NEAR((body_rate_to_euler_rate(e) * euler_rate_to_body_rate(e) - Mat3::Identity()).norm(),
              0.0, 1e-14);
  // Rotation about z by psi alone is Rz.
  EXPECT_NEAR((rotation_ship_to_earth(Vec3(0, 0, 0.5)) - axis_rotation(Vec3::UnitZ(), 0.5)).norm(),
              0.0, 1e-15);
  // J2^-1 maps Euler rates to body rates: check against the finite difference of R (R' = R S(w)).
  const Vec3 rate(0.4, -0.7, 0.25);
  const double h = 1e-6;
  const Mat3 dr =
      (rotation_ship_to_earth(e + h * rate) - rotation_ship_to_earth(e - h * rate)) / (2.0 * h);
  const Mat3 s = r.transpose() * dr;
  const Vec3 w(s(2, 1), s(0, 2), s(1, 0));
  EXPECT_NEAR((w - euler_rate_to_body_rate(e) * rate).norm(), 0.0, 1e-8);
}

TEST(RigidBody, ParallelAxisShift) {
  const RigidBody b = box(2.0, Vec3(1.0, 2.0, 3.0), Vec3(0.0, 0.0, 0.0), Vec3(1.0, 2.0, 0.5));
  const Mat3 i = b.inertia_rotation_centre();
  // r_g = (-1, -2, -0.5): I_x = 1 + 2 (4 + 0.25), I_xy = -m xg yg.
  EXPECT_DOUBLE_EQ(i(0, 0), 1.0 + 2.0 * (4.0 + 0.25));
  EXPECT_DOUBLE_EQ(i(1, 1), 2.0 + 2.0 * (1.0 + 0.25));
  EXPECT_DOUBLE_EQ(i(2, 2), 3.0 + 2.0 * (1.0 + 4.0));
  EXPECT_DOUBLE_EQ(i(0, 1), -2.0 * (-1.0) * (-2.0));
}

// A constant force through the centre of gravity of a body whose centre of rotation is
// elsewhere: pure translation, x = F t^2 / (2 m), exactly (both integrators are exact for
// quadratic solutions).
TEST(RigidBody, ConstantForceIsExact) {
  for (const std::string name : {"rk4", "pc3"}) {
    MotionSystem sys;
    const Vec3 cg(2.0, -1.0, 0.5), centre(0.0, 0.0, 0.0);
    sys.add("body", box(4.0, Vec3(3.0, 5.0, 6.0), cg, centre));
    const Vec3 f(2.0, -1.0, 3.0);
    Vec6 tau;
    tau << f, (cg - centre).cross(f);
    std::unique_ptr<Integrator> integ;
    if (name == "rk4")
      integ = std::make_unique<Rk4Integrator>();
    else
      integ = std::make_unique<Pc3Integrator>(20, 1e-15);
    const LoadFunction loads = [&](double, const std::vector<BodyState>&, std::vector<Vec6>& out) {
      out[0] = tau;
    };
    const double dt = 0.1;
    for (int n = 0; n < 50; ++n) integ->step(sys, dt, loads);
    const double t = sys.time();
    const Vec3 expected = f * t * t / (2.0 * 4.0);
    EXPECT_NEAR((sys.state(0).eta.head<3>() - expected).norm(), 0.0, 1e-11) << name;
    EXPECT_NEAR(sys.state(0).eta.tail<3>().norm(), 0.0, 1e-13) << name;
    EXPECT_NEAR((sys.state(0).nu.head<3>() - f * t / 4.0).norm(), 0.0, 1e-12) << name;
  }
}

// Damped oscillator in heave, m z'' + zeta z' + k z = 0, against the analytic solution, and the
// observed order of accuracy of each integrator.
double oscillator_error(Integrator& integ, double dt) {
  const double m = 2.0, k = 50.0, zeta = 1.5;
  MotionSystem sys;
  sys.add("body", box(m, Vec3(1.0, 1.0, 1.0), Vec3::Zero(), Vec3::Zero()));
  Vec6 zeta_v = Vec6::Zero();
  zeta_v(kHeave) = zeta;
  sys.body(0).set_damping(zeta_v);
  sys.state(0).eta(kHeave) = 1.0;
  const LoadFunction loads = [&](double, const std::vector<BodyState>& s, std::vector<Vec6>& out) {
    out[0] = Vec6::Zero();
    out[0](kHeave) = -k * s[0].eta(kHeave);
  };
  const double t_end = 2.0;
  const int steps = static_cast<int>(std::lround(t_end / dt));
  for (int n = 0; n < steps; ++n) integ.step(sys, dt, loads);
  const double a = zeta / (2.0 * m), wd = std::sqrt(k / m - a * a);
  const double exact =
      std::exp(-a * t_end) * (std::cos(wd * t_end) + a / wd * std::sin(wd * t_end));
  return std::abs(sys.state(0).eta(kHeave) - exact);
}

TEST(Integrators, DampedOscillatorPhaseDecayAndOrder) {
  // The 0.1 ms-step solution matches the analytic decay and phase to 1e-9.
  {
    Rk4Integrator rk4;
    EXPECT_LT(oscillator_error(rk4, 1e-3), 1e-9);
  }
  for (const int expected : {4, 3}) {
    auto make = [&]() -> std::unique_ptr<Integrator> {
      if (expected == 4) return std::make_unique<Rk4Integrator>();
      return std::make_unique<Pc3Integrator>(50, 1e-14);
    };
    auto i1 = make(), i2 = make();
    const double e1 = oscillator_error(*i1, 0.01), e2 = oscillator_error(*i2, 0.005);
    const double order = std::log2(e1 / e2);
    // Asymptotic range: the observed order is within 0.25 of the formal one.
    EXPECT_NEAR(order, expected, 0.25) << "errors " << e1 << " " << e2;
  }
}

// The pc3 driven as a flow solver drives it: predict, then one correction per "non-linear
// iteration"; after enough iterations it equals the converged implicit solution.
TEST(Integrators, Pc3PredictCorrectApi) {
  const double k = 4.0;
  MotionSystem sys;
  sys.add("body", box(1.0, Vec3(1.0, 1.0, 1.0), Vec3::Zero(), Vec3::Zero()));
  sys.state(0).eta(kSurge) = 1.0;
  auto force = [&](const BodyState& s) {
    Vec6 f = Vec6::Zero();
    f(kSurge) = -k * s.eta(kSurge);
    return f;
  };
  Pc3Integrator pc(1, 0.0);
  EXPECT_THROW(pc.predict(sys, 0.01), Error);
  pc.initialize(sys, {force(sys.state(0))});
  const double dt = 0.01;
  for (int n = 0; n < 300; ++n) {
    pc.predict(sys, dt);
    double change = 1.0;
    for (int it = 0; it < 30 && change > 1e-14; ++it)
      change = pc.correct(sys, {force(sys.state(0))});
    EXPECT_LT(change, 1e-13);
  }
  EXPECT_NEAR(sys.time(), 3.0, 1e-12);
  EXPECT_NEAR(sys.state(0).eta(kSurge), std::cos(2.0 * 3.0), 2e-6);
  Rk4Integrator rk4;
  EXPECT_THROW(rk4.predict(sys, dt), Error);
}

// A checkpoint of the pc3 (its history() with the states) continues bit for bit: the same
// predictions and corrections as the run that never stopped, and a malformed history is an
// error rather than a silent restart.
TEST(Integrators, Pc3HistoryRestoresTheRunBitForBit) {
  const double k = 4.0, dt = 0.01;
  auto force = [&](const BodyState& s) {
    Vec6 f = Vec6::Zero();
    f(kSurge) = -k * s.eta(kSurge) - 0.3 * s.nu(kSurge);
    return f;
  };
  auto make = [] {
    MotionSystem sys;
    sys.add("body", box(1.0, Vec3(1.0, 1.0, 1.0), Vec3::Zero(), Vec3::Zero()));
    sys.state(0).eta(kSurge) = 1.0;
    return sys;
  };
  auto steps = [&](MotionSystem& sys, Pc3Integrator& pc, int n) {
    for (int i = 0; i < n; ++i) {
      pc.predict(sys, dt);
      pc.correct(sys, {force(sys.state(0))});
    }
  };
  MotionSystem whole = make();
  Pc3Integrator a(1, 0.0);
  a.initialize(whole, {force(whole.state(0))});
  steps(whole, a, 7);
  const std::vector<double> saved = a.history();
  const BodyState state = whole.state(0);
  const double time = whole.time();
  steps(whole, a, 13);

  MotionSystem resumed = make();
  resumed.state(0) = state;
  resumed.set_time(time);
  Pc3Integrator b(1, 0.0);
  b.set_history(saved);
  steps(resumed, b, 13);
  EXPECT_EQ(resumed.state(0).eta, whole.state(0).eta);
  EXPECT_EQ(resumed.state(0).nu, whole.state(0).nu);
  EXPECT_EQ(b.history(), a.history());
  // without the history the continuation differs (the test can tell)
  MotionSystem fresh = make();
  fresh.state(0) = state;
  fresh.set_time(time);
  Pc3Integrator c(1, 0.0);
  c.initialize(fresh, {force(fresh.state(0))});
  steps(fresh, c, 13);
  EXPECT_NE(fresh.state(0).eta(kSurge), whole.state(0).eta(kSurge));
  std::vector<double> cut(saved.begin(), saved.end() - 1);
  EXPECT_THROW(Pc3Integrator(1, 0.0).set_history(cut), Error);
}

// Torque-free asymmetric body spinning about its axis of largest inertia with a small wobble:
// kinetic energy and Earth-frame angular momentum conserved to 1e-8 over 1000 periods.
TEST(RigidBody, TorqueFreeConservesEnergyAndAngularMomentum) {
  MotionSystem sys;
  sys.add("body", box(1.0, Vec3(1.0, 2.0, 3.0), Vec3::Zero(), Vec3::Zero()));
  sys.state(0).nu.tail<3>() = Vec3(0.05, 0.03, 2.0 * std::numbers::pi);
  const auto& b = sys.body(0);
  auto energy = [&] { return b.kinetic_energy(sys.state(0).nu); };
  auto h_earth = [&] {
    const Vec6& eta = sys.state(0).eta;
    return Vec3(rotation_ship_to_earth(eta.tail<3>()) *
                (b.inertia_rotation_centre() * sys.state(0).nu.tail<3>()));
  };
  const double e0 = energy();
  const Vec3 h0 = h_earth();
  Rk4Integrator rk4;
  const LoadFunction none = [](double, const std::vector<BodyState>&, std::vector<Vec6>& out) {
    out[0].setZero();
  };
  const double period = 1.0;  // spin period about z
#ifdef NDEBUG
  const int periods = 1000;
  const double bound = 1e-8;
#else
  // Debug and sanitizer builds (about 500 times slower): 20 periods against a 50 times tighter
  // bound, the same requirement since the drift grows linearly in time.
  const int periods = 20;
  const double bound = 2e-10;
#endif
  const int per_period = 500;  // RK4: drift ~ dt^4; 200 steps per period gave 2e-7
  for (int n = 0; n < periods * per_period; ++n) rk4.step(sys, period / per_period, none);
  EXPECT_LT(std::abs(energy() - e0) / e0, bound);
  EXPECT_LT((h_earth() - h0).norm() / h0.norm(), bound);
  std::printf("torque-free, %d periods: energy drift %.2e, angular momentum drift %.2e\n", periods,
              std::abs(energy() - e0) / e0, (h_earth() - h0).norm() / h0.norm());
}

// Gyroscopic precession of a heavy symmetric top with its spin axis horizontal, pivoted at the
// centre of rotation: with the initial precession rate set to the steady value
// Omega = m g l / (A s), the axis stays horizontal and precesses at Omega.
TEST(RigidBody, GyroscopicPrecession) {
  const double m = 1.0, l = 0.2, g = 9.81, a = 0.02, b = 0.05, s = 200.0;
  MotionSystem sys;
  sys.add("top", box(m, Vec3(a, b - m * l * l, b - m * l * l), Vec3(l, 0, 0), Vec3::Zero()));
  sys.body(0).set_free({false, false, false, true, true, true});
  const double omega = m * g * l / (a * s);
  sys.state(0).nu.tail<3>() = Vec3(s, 0.0, omega);
  const LoadFunction gravity = [&](double, const std::vector<BodyState>& st,
                                   std::vector<Vec6>& out) {
    const Mat3 r = rotation_ship_to_earth(st[0].eta.tail<3>());
    const Vec3 f = r.transpose() * Vec3(0, 0, -m * g);
    out[0] << f, Vec3(l, 0, 0).cross(f);
  };
  Rk4Integrator rk4;
  const double t_end = 2.0 * std::numbers::pi / omega;  // one precession period
  const int steps = 40000;  // per half period; spin 200 rad/s, s dt = 0.008
  auto axis = [&] { return Vec3(rotation_ship_to_earth(sys.state(0).eta.tail<3>()).col(0)); };
#ifndef NDEBUG
  // Debug and sanitizer builds: a quarter period only; the axis has turned to +y.
  for (int n = 0; n < steps / 2; ++n) rk4.step(sys, 0.5 * t_end / steps, gravity);
  EXPECT_NEAR((axis() - Vec3::UnitY()).norm(), 0.0, 1e-6);
  return;
#endif
  for (int n = 0; n < steps; ++n) rk4.step(sys, 0.5 * t_end / steps, gravity);
  // Half a period: the spin axis (body x) is horizontal and points the other way; pitch zero.
  EXPECT_NEAR((axis() + Vec3::UnitX()).norm(), 0.0, 1e-6);
  EXPECT_NEAR(sys.state(0).eta(kPitch), 0.0, 1e-6);
  for (int n = 0; n < steps; ++n) rk4.step(sys, 0.5 * t_end / steps, gravity);
  EXPECT_NEAR((axis() - Vec3::UnitX()).norm(), 0.0, 1e-6);
  EXPECT_NEAR(axis().z(), 0.0, 1e-6);
}

TEST(RigidBody, ConstraintsAndSurgeInertiaDivisor) {
  RigidBody b = box(10.0, Vec3(1.0, 1.0, 1.0), Vec3(1.0, 0.0, 0.0), Vec3::Zero());
  b.set_free({true, false, true, true, true, false});
  Vec6 tau;
  tau << 1.0, 2.0, 3.0, 0.4, 0.5, 0.6;
  Vec6 acc = b.acceleration(Vec6::Zero(), tau);
  EXPECT_EQ(acc(kSway), 0.0);
  EXPECT_EQ(acc(kYaw), 0.0);
  EXPECT_NEAR(acc(kSurge), 0.1, 1e-14);
  b.set_surge_inertia_divisor(20.0);
  EXPECT_NEAR(b.acceleration(Vec6::Zero(), tau)(kSurge), 2.0, 1e-13);
  EXPECT_THROW(b.set_surge_inertia_divisor(0.5), Error);
}

}  // namespace
}  // namespace carena::motion
