// Menter's SST k-omega model in its 2003 form (Menter, Kuntz & Langtry 2003, "Ten years of
// industrial experience with the SST turbulence model", Turbulence, Heat and Mass Transfer 4,
// 625-632; Menter 1994, AIAA J. 32(8) 1598-1605):
//   Dk/Dt = P~k - beta* k omega + div((nu + sigma_k nu_t) grad k)
//   Dw/Dt = alpha S^2 - beta w^2 + div((nu + sigma_w nu_t) grad w)
//           + 2 (1 - F1) sigma_w2 (1/w) grad k . grad w
//   nu_t = a1 k / max(a1 w, S F2),   P~k = min(nu_t S^2, 10 beta* k w),   S = sqrt(2 S_ij S_ij)
//   F1 = tanh(arg1^4), arg1 = min(max(sqrt(k)/(beta* w d), 500 nu/(d^2 w)), 4 sigma_w2 k/(CD d^2))
//   F2 = tanh(arg2^2), arg2 = max(2 sqrt(k)/(beta* w d), 500 nu/(d^2 w))
//   CD = max(2 sigma_w2 (1/w) grad k . grad w, 1e-10)
// with alpha, beta, sigma_k, sigma_w blended by F1 between the inner (1) and outer (2) sets.
// The two equations are flow::ScalarTransport solves inside the flow's outer iterations (a flow
// stage after the pressure correction, whose residuals join the flow's convergence test),
// destruction implicit; the cross-diffusion term enters
// as production where positive and as destruction where negative, so neither solve is pushed
// below zero by its sources. Walls: k = 0, omega = 60 nu / (beta1 d1^2) (Menter 1994, d1 the
// first point's wall distance); inflows: the free-stream values from a turbulence intensity
// and a viscosity ratio; outflows and symmetry planes: zero gradient.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "flow/flow_solver.hpp"
#include "flow/scalar_transport.hpp"
#include "flow/turbulence_model.hpp"
#include "turbulence/wall_distance.hpp"

namespace carena::turbulence {

/// The model's constants (Menter 2003), inner set 1 and outer set 2.
struct SstConstants {
  double a1 = 0.31, beta_star = 0.09, kappa = 0.41;
  double alpha1 = 5.0 / 9.0, beta1 = 0.075, sigma_k1 = 0.85, sigma_w1 = 0.5;
  double alpha2 = 0.44, beta2 = 0.0828, sigma_k2 = 1.0, sigma_w2 = 0.856;
};

/// What the closure needs at one point.
struct SstPoint {
  double k = 0.0, omega = 1.0, nu = 0.0, wall_distance = 0.0;
  Eigen::Vector3d grad_k = Eigen::Vector3d::Zero(), grad_omega = Eigen::Vector3d::Zero();
  Eigen::Matrix3d grad_u = Eigen::Matrix3d::Zero();  ///< (i, j) = du_i/dx_j
};

/// The closure's values at one point.
struct SstTerms {
  double f1 = 0.0, f2 = 0.0, strain = 0.0, nu_t = 0.0;
  double vorticity = 0.0;      ///< Omega = sqrt(2 W_ij W_ij)
  double k_production = 0.0;   ///< P~k
  double k_destruction = 0.0;  ///< rate: beta* omega
  double w_production = 0.0;   ///< alpha S^2 plus the cross diffusion where positive
  double w_destruction = 0.0;  ///< rate: beta omega, plus the cross diffusion where negative
  double sigma_k = 0.0, sigma_w = 0.0;
};

struct SstSettings {
  SstConstants constants;
  double intensity = 1e-3;       ///< free-stream turbulence intensity, sqrt(2k/3) / |U_inf|
  double viscosity_ratio = 0.1;  ///< free-stream nu_t / nu
  Eigen::Vector3d freestream = Eigen::Vector3d::UnitX();  ///< U_inf [m/s]
  flow::LinearSolverSettings solver;                      ///< for both equations
  /// Convection of k and omega: first-order upwind by default (monotone: omega falls by
  /// orders of magnitude within the first cells off a wall, where the second-order upwind
  /// stencil undershoots to negative values; CFL3D also advects its turbulence equations at
  /// first order by default).
  flow::ConvectionScheme scheme = flow::ConvectionScheme::FirstOrderUpwind;
  /// The settings of a [flow.turbulence] section (the default constants).
  static SstSettings from(const flow::TurbulenceSpec& spec);
};

class SstModel : public flow::TurbulenceModel {
 public:
  /// The closure at one point (the unit of the model's algebra, tested on its own).
  static SstTerms closure(const SstConstants& c, const SstPoint& p);

  /// Builds the wall distance and the two equations on the flow's grid and boundaries, sets k
  /// and omega to the free stream, and adds the "turbulence" stage to the flow's outer
  /// iterations (which then sets the flow's eddy viscosity). The stage refers to the model:
  /// the model must live as long as the flow steps. The equations are convected with the
  /// velocity of the outer iteration's start (the flow's U^j/J), the closure takes the latest.
  SstModel(flow::FlowSolver& flow, SstSettings settings);
  /// The flow's stage and the wall condition refer to this object: it stays where it is.
  SstModel(const SstModel&) = delete;
  SstModel& operator=(const SstModel&) = delete;

  double freestream_k() const { return k_inf_; }
  double freestream_omega() const { return w_inf_; }
  const std::vector<double>& k() const { return k_->value(); }
  const std::vector<double>& omega() const { return w_->value(); }
  const std::vector<double>& eddy_viscosity() const { return nu_t_; }
  const std::vector<double>& f1() const { return f1_; }
  /// The rate of k's destruction term per point (beta* omega in SST; DDES changes it).
  const std::vector<double>& k_destruction() const { return dk_; }
  const WallDistance& wall_distance() const { return distance_; }
  /// Points (owned, over all ranks) whose k or omega the last solve left below its floor.
  long clipped() const { return clipped_; }
  /// k, omega, nu_t, the wall distance and F1.
  std::vector<Field> output_fields() const override;
  /// k and omega at the last two time levels ("turbulence/k", "turbulence/k_previous", ...).
  void save(io::Checkpoint& checkpoint) const override;
  void restore(const io::Checkpoint& checkpoint) override;
  std::string state_text() const override;
  /// Free-stream k and omega, the largest nu_t / nu, the clipped points of the last solve.
  void report(Summary& summary) const override;

  /// Sets k and omega everywhere (e.g. an analytic start), and the eddy viscosity from them;
  /// carena::Error naming the point where k < 0 or omega <= 0.
  void set(const flow::ScalarFunction& k, const flow::ScalarFunction& omega);

 protected:
  /// A subclass's change to the closure at stored point q (DDES: the destruction of k), called
  /// by every evaluation after closure(); SST leaves the terms as they are.
  virtual void modify(std::size_t q, const SstPoint& point, SstTerms& terms);
  const SstSettings& settings() const { return settings_; }
  /// F1, F2, nu_t and the source terms at every point from the current fields.
  void evaluate();
  flow::FlowSolver& flow() { return flow_; }
  const flow::FlowSolver& flow() const { return flow_; }

 private:
  /// One outer iteration: closure terms from the latest velocity, the k and omega solves,
  /// the eddy viscosity.
  void solve();
  void update_wall_omega();
  /// The start residual of an equation's last solve relative to the step's first (`first`,
  /// set at a step's first outer iteration), for the flow's convergence test.
  double relative_residual(const flow::ScalarTransport& eq, double& first) const;

  flow::FlowSolver& flow_;
  SstSettings settings_;
  WallDistance distance_;
  double k_inf_ = 0.0, w_inf_ = 0.0;
  std::vector<double> w_wall_;  ///< omega at wall points, 60 nu / (beta1 d1^2)
  std::unique_ptr<flow::ScalarTransport> k_, w_;
  std::vector<double> nu_t_, f1_, gamma_k_, gamma_w_, pk_, dk_, pw_, dw_;
  long last_step_ = -1;
  bool new_step_ = false;
  double first_k_ = 0.0, first_w_ = 0.0;
  long clipped_ = 0;
};

}  // namespace carena::turbulence
