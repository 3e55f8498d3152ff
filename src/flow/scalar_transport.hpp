// An implicit transport equation for a scalar carried by the flow (the turbulence quantities k
// and omega; the level set), on the flow solver's grid and boundaries:
//   (g0 phi + g1 phi^n + g2 phi^(n-1)) / dt + (U^j/J) dphi/dxi^j
//     - (1/J) d/dxi^j (Gamma g^{jl} dphi/dxi^l) = P - D phi
// The same interior discretization as the momentum equations (flow::add_convection_diffusion);
// P explicit, the destruction rate D >= 0 implicit on the diagonal, so that destruction alone
// never drives phi negative (Patankar 1980, section 7.2-4, source linearization). Boundary points
// take a value or a zero gradient along the grid line (second-order one-sided). The matrix
// pattern is fixed; each solve refills it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "flow/boundary.hpp"
#include "flow/geometry.hpp"
#include "flow/linear_solver.hpp"
#include "flow/sparse_rows.hpp"
#include "flow/transport_stencil.hpp"

namespace carena::flow {

/// A scalar's condition on one of the flow's boundary patches. Value: phi given; ZeroGradient;
/// Inflow: the value where the flow imposes its velocity and a zero gradient where it
/// extrapolates it (a far field's outflow part).
struct ScalarBoundary {
  enum class Kind { Value, ZeroGradient, Inflow };
  std::string patch;  ///< the flow boundary condition's patch name
  Kind kind = Kind::Value;
  ScalarFunction value;  ///< phi at the point and time (zero when empty)
  /// phi per stored point instead of `value` (e.g. a wall value that depends on the first
  /// point's height); read at every solve.
  const std::vector<double>* field = nullptr;
};

/// What one solve needs beyond the scalar's own time levels.
struct ScalarStep {
  double dt = 1.0;
  std::array<double, 3> bdf{1.0, -1.0, 0.0};  ///< BDF coefficients of phi^(n+1), phi^n, phi^(n-1)
  double time = 0.0;                          ///< t^(n+1)
  const std::array<std::vector<double>, 3>* contravariant = nullptr;  ///< U^j / J per point
  const std::vector<double>* diffusivity = nullptr;                   ///< Gamma per point
  const std::vector<double>* production = nullptr;                    ///< P per point (null: none)
  const std::vector<double>* destruction = nullptr;  ///< D >= 0 per point (null: none)
  ConvectionScheme scheme = ConvectionScheme::SecondOrderUpwind;
  /// Keep a non-negative phi non-negative (the turbulence quantities), with first-order
  /// convection and an orthogonal grid: a negative BDF2 history term goes to the diagonal as
  /// a rate (lagged on the iterate), and a zero-gradient boundary extrapolates at first order
  /// where the second-order value would be negative. Both leave the converged equation of
  /// every interior point unchanged.
  bool positive = false;
};

class ScalarTransport {
 public:
  /// Every flow boundary point takes the condition of its patch; a patch without one is a
  /// zero gradient where the flow extrapolates its velocity (outflow) or is a symmetry plane,
  /// and an error naming the scalar and the patch elsewhere.
  ScalarTransport(std::string name, const Geometry& geometry, const BoundaryMap& boundaries,
                  const std::vector<ScalarBoundary>& conditions, LinearSolverSettings settings);

  /// Sets phi and both earlier time levels from f at time t.
  void set(const ScalarFunction& f, double t);
  /// Starts a step: phi^(n-1) = phi^n, phi^n = phi.
  void advance();
  /// phi^(n+1) (into value(), which holds the start: the last iterate).
  LinearSolveResult solve(const ScalarStep& step);
  /// |A phi - b| of the last solve's start (the iterate it began from) and |b|, over the owned
  /// rows.
  double start_residual() const { return start_residual_; }
  double rhs_norm() const { return rhs_norm_; }

  const std::string& name() const { return name_; }
  std::vector<double>& value() { return phi_; }
  const std::vector<double>& value() const { return phi_; }
  /// phi^n, the last time level (a checkpoint's; advance() makes phi^(n-1) from it).
  std::vector<double>& previous() { return phi_old_; }
  /// Drops the matrix pattern (overset rows that changed with a moving body).
  void reset_solver() { solver_.reset(); }
  /// The value the rows of overset holes (and of orphans without a donor) hold (default 0).
  void set_hole_value(double v) { hole_value_ = v; }
  const std::vector<double>& previous() const { return phi_old_; }

 private:
  struct Point {
    ScalarBoundary::Kind kind = ScalarBoundary::Kind::Value;
    int condition = -1;  ///< index into conditions_ (Value)
  };
  const Geometry& geo_;
  const BoundaryMap& bcs_;
  std::string name_;
  std::vector<ScalarBoundary> conditions_;
  std::vector<Point> point_;  ///< per flow boundary point (BoundaryMap::points() order)
  std::vector<double> phi_, phi_old_, phi_old2_;
  SparseRows rows_;
  LinearSolver solver_;
  double hole_value_ = 0.0;
  double start_residual_ = 0.0, rhs_norm_ = 0.0;
};

}  // namespace carena::flow
