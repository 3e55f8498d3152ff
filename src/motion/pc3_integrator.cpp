#include "motion/pc3_integrator.hpp"

#include <cmath>

#include "core/case.hpp"
#include "core/error.hpp"

namespace carena::motion {

namespace {
const bool registered = IntegratorRegistry::instance().add(
    "pc3", "implicit third-order predictor-corrector (AB3/AM3), once per non-linear iteration",
    [](const Section& s) {
      return std::make_unique<Pc3Integrator>(s.integer32("max_corrections"), s.real("tolerance"));
    });
}  // namespace

void Pc3Integrator::initialize(MotionSystem& system, const std::vector<Vec6>& loads) {
  last_loads_ = loads;
  history_.clear();
  initialized_ = true;
  dt_ = 0.0;
  y_n_ = system.pack();
  t_n_ = system.time();
}

void Pc3Integrator::predict(MotionSystem& system, double dt) {
  if (!initialized_) {
    throw Error("pc3 integrator: initialize() with the initial loads before the first predict()");
  }
  if (!(dt > 0.0)) throw Error("pc3 integrator: time step must be positive");
  y_n_ = system.pack();
  t_n_ = system.time();
  if (std::abs(dt - dt_) > 1e-12 * dt) history_.clear();  // restart on a change of dt
  dt_ = dt;
  history_.push_front(system.derivative(y_n_, last_loads_));
  while (history_.size() > 3) history_.pop_back();
  Eigen::VectorXd y;
  switch (history_.size()) {
    case 1: y = y_n_ + dt * history_[0]; break;
    case 2: y = y_n_ + dt / 2.0 * (3.0 * history_[0] - history_[1]); break;
    default: y = y_n_ + dt / 12.0 * (23.0 * history_[0] - 16.0 * history_[1] + 5.0 * history_[2]);
  }
  system.unpack(y);
  system.set_time(t_n_ + dt);
}

double Pc3Integrator::correct(MotionSystem& system, const std::vector<Vec6>& loads) {
  if (history_.empty()) throw Error("pc3 integrator: correct() before predict()");
  last_loads_ = loads;
  const Eigen::VectorXd y_old = system.pack();
  const Eigen::VectorXd f_new = system.derivative(y_old, loads);
  Eigen::VectorXd y;
  if (history_.size() == 1) {
    y = y_n_ + dt_ / 2.0 * (f_new + history_[0]);
  } else {
    y = y_n_ + dt_ / 12.0 * (5.0 * f_new + 8.0 * history_[0] - history_[1]);
  }
  system.unpack(y);
  return (y - y_old).lpNorm<Eigen::Infinity>();
}

void Pc3Integrator::step(MotionSystem& system, double dt, const LoadFunction& loads) {
  std::vector<Vec6> out(system.size(), Vec6::Zero());
  if (!initialized_) {
    loads(system.time(), system.states(), out);
    initialize(system, out);
  }
  predict(system, dt);
  for (int k = 0; k < max_corrections_; ++k) {
    loads(system.time(), system.states(), out);
    if (correct(system, out) <= tolerance_) break;
  }
}

std::vector<double> Pc3Integrator::history() const {
  std::vector<double> h{initialized_ ? 1.0 : 0.0, dt_, t_n_,
                        static_cast<double>(last_loads_.size()),
                        static_cast<double>(history_.size())};
  const auto append = [&h](const Eigen::VectorXd& v) {
    h.push_back(static_cast<double>(v.size()));
    h.insert(h.end(), v.data(), v.data() + v.size());
  };
  append(y_n_);
  for (const Eigen::VectorXd& f : history_) append(f);
  for (const Vec6& l : last_loads_) h.insert(h.end(), l.data(), l.data() + 6);
  return h;
}

void Pc3Integrator::set_history(const std::vector<double>& h) {
  const auto bad = [] {
    return Error("pc3 integrator: the checkpoint's integrator history is malformed");
  };
  std::size_t at = 0;
  const auto next = [&]() {
    if (at >= h.size()) throw bad();
    return h[at++];
  };
  const auto vector = [&]() {
    const double n = next();
    if (!(n >= 0.0) || n > static_cast<double>(h.size())) throw bad();
    Eigen::VectorXd v(static_cast<Eigen::Index>(n));
    for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = next();
    return v;
  };
  initialized_ = next() != 0.0;
  dt_ = next();
  t_n_ = next();
  const double bodies = next(), kept = next();
  if (!(bodies >= 0.0 && bodies < 1e6) || !(kept >= 0.0 && kept <= 3.0)) throw bad();
  y_n_ = vector();
  history_.clear();
  for (int k = 0; k < static_cast<int>(kept); ++k) history_.push_back(vector());
  last_loads_.assign(static_cast<std::size_t>(bodies), Vec6::Zero());
  for (Vec6& l : last_loads_) {
    for (int i = 0; i < 6; ++i) l[i] = next();
  }
  if (at != h.size()) throw bad();
}

}  // namespace carena::motion
