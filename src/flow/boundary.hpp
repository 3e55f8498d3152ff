// Boundary conditions of the flow solver, attached to the grid's named patches, and their
// assignment to boundary points. Where faces meet, the stronger condition wins:
// wall > inflow > far field > symmetry > outflow.
//   wall      u = wall velocity (no slip),           dp/dn = 0
//   inflow    u = given velocity,                    dp/dn = 0
//   outflow   d2u/dn2 = 0, or convective du/dt + Uc du/dn = 0 (convective = true), dp/dn = 0
//   symmetry  u.n = 0, d(u.t)/dn = 0 (planes normal to a coordinate axis), dp/dn = 0
//   farfield  u = U_inf where U_inf.n_out < 0, du/dn = 0 elsewhere;  p = p_inf where U_inf
//             leaves, dp/dn = 0 where it enters (freestream)
// Any condition may instead impose the pressure (pressure = "dirichlet"). Values may depend on
// position and time (manufactured solutions, moving walls). A Neumann pressure holds the
// derivative along the true normal, n . grad p (zero, or pressure_gradient where given), also
// where the grid meets the boundary obliquely (Projection::apply_pressure_boundaries).
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "flow/geometry.hpp"
#include "flow/overset_rows.hpp"
#include "grid/block.hpp"

namespace carena::flow {

using VectorFunction = std::function<Eigen::Vector3d(const Eigen::Vector3d& x, double t)>;
using ScalarFunction = std::function<double(const Eigen::Vector3d& x, double t)>;
/// A value that depends on the boundary's outward unit normal n too.
using NormalFunction =
    std::function<double(const Eigen::Vector3d& x, const Eigen::Vector3d& n, double t)>;

/// Freestream: the far-field value where U_inf leaves the domain (extrapolated velocity), zero
/// normal gradient where it enters (imposed velocity), so that no point over-determines the
/// pressure of an inflow.
enum class PressureCondition { Neumann, Dirichlet, Freestream };

struct BoundaryCondition {
  std::string patch;  ///< the grid patch name it applies to
  grid::BoundaryKind kind = grid::BoundaryKind::Wall;
  VectorFunction velocity;  ///< wall/inflow/far-field velocity (zero when empty)
  ScalarFunction pressure;  ///< Dirichlet pressure value (zero when empty)
  /// Neumann pressure: the outward normal derivative n . grad p (zero when empty), given the
  /// point, the outward unit normal there and the time.
  NormalFunction pressure_gradient;
  PressureCondition pressure_condition = PressureCondition::Neumann;
  bool convective = false;        ///< outflow: convective condition instead of d2u/dn2 = 0
  double convective_speed = 1.0;  ///< outflow: Uc
};

/// The default pressure condition of a kind: Freestream for far field, Neumann otherwise.
PressureCondition default_pressure_condition(grid::BoundaryKind kind);

/// One boundary point with its condition.
struct BoundaryPoint {
  std::size_t node = 0;
  int condition = 0;                                 ///< index into BoundaryMap::conditions()
  int direction = 0;                                 ///< index direction normal to the face
  int inward = 1;                                    ///< +1 on a min face, -1 on a max face
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< outward unit normal
  /// The velocity follows the interior (outflow; far field where U_inf leaves the domain) rather
  /// than being imposed. Fixed for the run (far fields are classified with U_inf at t = 0).
  bool extrapolated = false;
  /// The condition's pressure condition at this point (Freestream resolved to one of the two).
  PressureCondition pressure = PressureCondition::Neumann;
  /// An outflow point that fixes no pressure: it carries the outflow's mass-balance shift
  /// (Projection::balance_outflow).
  bool balances_outflow() const { return extrapolated && pressure == PressureCondition::Neumann; }
};

/// How an extrapolated boundary point's velocity responds to the two points inward of it,
/// u_b = w[0] u_1 + w[1] u_2 + (a part that does not depend on them), exactly as its momentum
/// row says (MomentumAssembler::boundary_row): d2u/dn2 = 0 gives (2, -1), du/dn = 0 (4/3, -1/3),
/// the convective condition (2c, -c/2)/(g0/dt + 3c/2) with c = Uc/h; (1, 0) and c/(g0/dt + c)
/// with only two points in the direction. {0, 0} for imposed velocities. `g0_over_dt` is the
/// BDF coefficient of u^(n+1) over the step.
std::array<double, 2> velocity_response(const BoundaryCondition& bc, const BoundaryPoint& bp,
                                        const Geometry& geometry, double g0_over_dt);
/// The same extrapolation for a smooth field (the weights sum to one): the convective condition
/// extrapolates linearly, (2, -1). Used for the boundary point's share of the momentum
/// interpolation next to an open boundary (Projection).
std::array<double, 2> extrapolation_weights(const BoundaryCondition& bc, const BoundaryPoint& bp,
                                            const Geometry& geometry);

class BoundaryMap {
 public:
  /// Every non-periodic face point must be covered by a patch with a condition; throws
  /// carena::InputError-free carena::Error naming the block, face and patch otherwise.
  /// `grid_velocity` (may be empty) is the grid's velocity at t = 0: a far-field point is an
  /// outflow where U_inf - xdot leaves the domain.
  BoundaryMap(const grid::Block& block, const Geometry& geometry,
              std::vector<BoundaryCondition> conditions,
              const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& grid_velocity = {});
  /// Every block of the grid (the geometry's layout); only owned points get a condition, and a
  /// copy of another block's boundary point next to an interior point is an error (a grid
  /// whose interface ends inside a face of the block across, not supported).
  BoundaryMap(const grid::Grid& grid, const Geometry& geometry,
              std::vector<BoundaryCondition> conditions,
              const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& grid_velocity = {});

  const std::vector<BoundaryCondition>& conditions() const { return conditions_; }
  const std::vector<BoundaryPoint>& points() const { return points_; }
  /// Index into points() of a stored point, -1 for interior points and for copies.
  long point_of(std::size_t node) const { return point_of_[node]; }
  bool is_boundary(std::size_t node) const { return point_of_[node] >= 0; }
  const BoundaryPoint& point_at(std::size_t node) const {
    return points_[static_cast<std::size_t>(point_of_[node])];
  }
  const BoundaryCondition& condition_at(std::size_t node) const {
    return conditions_[static_cast<std::size_t>(
        points_[static_cast<std::size_t>(point_of_[node])].condition)];
  }
  /// Whether some boundary imposes the pressure level.
  bool pressure_fixed() const;
  /// The overset roles of the points (flow::OversetRows, owned by the solver; null: none).
  void set_overset(const OversetRows* overset) { overset_ = overset; }
  const OversetRows* overset() const { return overset_; }
  /// A point whose row is an overset interpolation or a hole rather than its equation.
  bool replaced(std::size_t node) const { return overset_ != nullptr && overset_->replaced(node); }
  /// A point whose discretized interior equations are solved: neither a boundary point nor
  /// replaced.
  bool solved(std::size_t node) const { return point_of_[node] < 0 && !replaced(node); }

 private:
  std::vector<BoundaryCondition> conditions_;
  std::vector<BoundaryPoint> points_;
  std::vector<long> point_of_;
  const OversetRows* overset_ = nullptr;
};

}  // namespace carena::flow
