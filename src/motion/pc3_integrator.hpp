// Implicit third-order predictor-corrector: Adams-Bashforth 3 predictor and two-step
// Adams-Moulton (third order) corrector (Hairer, Norsett & Wanner, "Solving Ordinary
// Differential Equations I", 2nd ed., Springer 1993, sec. III.1):
//   predict: y* = y_n + dt/12 (23 f_n - 16 f_{n-1} + 5 f_{n-2})
//   correct: y  = y_n + dt/12 (5 f(y, loads) + 8 f_n - f_{n-1})
// The first step uses Euler / trapezoid and the second AB2 / AM3, so the order stays three.
// A change of dt restarts the history (first-step formulas). The corrector is applied once per
// force evaluation (fixed-point iteration on the implicit equation).
#pragma once

#include <deque>

#include "motion/integrator.hpp"

namespace carena::motion {

class Pc3Integrator : public Integrator {
 public:
  Pc3Integrator(int max_corrections, double tolerance)
      : max_corrections_(max_corrections), tolerance_(tolerance) {}
  bool iterative() const override { return true; }
  int order() const override { return 3; }
  void initialize(MotionSystem& system, const std::vector<Vec6>& loads) override;
  void predict(MotionSystem& system, double dt) override;
  double correct(MotionSystem& system, const std::vector<Vec6>& loads) override;
  void step(MotionSystem& system, double dt, const LoadFunction& loads) override;
  /// [initialized, dt, t_n, bodies, derivatives kept, y_n, derivatives (newest first), loads]
  std::vector<double> history() const override;
  void set_history(const std::vector<double>& history) override;

 private:
  int max_corrections_;
  double tolerance_;
  bool initialized_ = false;
  std::vector<Vec6> last_loads_;
  Eigen::VectorXd y_n_;
  std::deque<Eigen::VectorXd> history_;  ///< f_n, f_{n-1}, f_{n-2} (front is newest)
  double dt_ = 0.0;
  double t_n_ = 0.0;
};

}  // namespace carena::motion
