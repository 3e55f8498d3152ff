// A rigid body moved by the flow's loads ([flow.body], docs/overset.md "Bodies moved by the
// flow"): the 6-DOF equations of src/motion (RigidBody, MotionSystem, an iterative integrator
// such as "pc3") driving the grid blocks of [flow.motion] blocks through FlowSolver's
// MotionDriver. Loosely coupled, once per time step:
//
//   step n -> n+1:  advance(t^(n+1))  the integrator predicts the state at t^(n+1) (AB3); the
//                                     grid is placed at that pose (and assembled there);
//                   the flow step     the outer iterations, with the grid where it was placed;
//                   correct(...)      the loads of the new flow field on the body's walls,
//                                     plus springs and an external load, correct the state at
//                                     t^(n+1) (AM3); the next prediction starts from it.
//
// The grid keeps the predicted pose for the step it was placed for (the flow's geometry and
// grid velocity agree with each other); the body's corrected state differs from it by the
// predictor's error, O(dt^4) in position.
//
// Added-mass stabilization: a loose coupling of this kind is unstable once the fluid's added
// mass is a sizeable part of the body's (measured: a cylinder of twice the displaced fluid's
// mass diverged within ten steps). With an estimate M_A of the added mass (`added_mass`), the
// body is integrated with M + M_A and the loads carry + M_A a_grid, the grid's acceleration
// over the step just solved (the flow's own BDF of the grid velocities). The two cancel when
// the body's acceleration is the grid's, so M_A changes the answer only by the coupling's
// O(dt) lag and not at all at a converged state; only the fluid's added mass less M_A is then
// left explicit (the "artificial added mass" of partitioned fluid-structure coupling).
//
// Body axes are the grid's axes at rest; eta is the displacement of the rotation centre in
// the grid's (inertial) axes and z-y-x Euler angles, nu the velocities in body axes
// (src/motion/kinematics.hpp). Springs are linear about the position as built: -k_i eta_i for
// the translations in inertial axes, -k_i times the Euler angle for the rotations, about the
// body axes.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "flow/flow_solver.hpp"
#include "flow/wall_loads.hpp"
#include "io/checkpoint.hpp"
#include "motion/integrator.hpp"
#include "motion/motion_system.hpp"

namespace carena::flow {

struct BodySpec {
  std::string name = "body";
  std::vector<std::string> patches;  ///< wall patches whose loads move the body
  double rho = 1.0;                  ///< fluid density [kg/m^3] (pressure is kinematic)
  motion::Vec6 stiffness = motion::Vec6::Zero();
  motion::Vec6 external_load = motion::Vec6::Zero();  ///< inertial axes, about the rotation centre
  motion::Vec6 added_mass = motion::Vec6::Zero();     ///< M_A estimate, diagonal, body axes
  motion::BodyState initial;
};

class BodyCoupling final : public MotionDriver {
 public:
  /// `body` its mass properties and free degrees of freedom; `integrator` must be iterative.
  BodyCoupling(BodySpec spec, motion::RigidBody body,
               std::unique_ptr<motion::Integrator> integrator, double t0);

  // MotionDriver
  void advance(double t_next) override;
  RigidPose pose(double t) const override;
  bool keeps_normal(const Eigen::Vector3d& n) const override;

  /// The loads at the initial state (the flow's initial field): needed before the first step.
  /// Collective over the ranks.
  void start(const FlowSolver& solver, const grid::Grid& grid);
  /// After the flow step to the time advance() reached: corrects the state with the new
  /// field's loads (the step's BDF coefficients and dt from the solver give the grid's
  /// acceleration). Collective over the ranks. Returns the largest state change.
  double correct(const FlowSolver& solver, const grid::Grid& grid);

  /// The fluid's loads on the body (inertial axes, about the rotation centre where the grid
  /// has it) from the last start() or correct().
  const forces::Loads& fluid_loads() const { return fluid_; }
  const motion::BodyState& state() const { return system_.state(0); }
  const motion::MotionSystem& system() const { return system_; }
  const BodySpec& spec() const { return spec_; }
  /// Rotation centre as built (c0 of the motion).
  const Eigen::Vector3d& centre() const { return centre_; }

  /// What the next step depends on: the state, the pose the grid was placed at, the
  /// integrator's history ("body/..." datasets).
  void save(io::Checkpoint& checkpoint) const;
  void restore(const io::Checkpoint& checkpoint);

 private:
  RigidPose pose_of(const motion::BodyState& s) const;
  /// Loads in body axes about the rotation centre: the fluid's, the springs', the external.
  motion::Vec6 body_loads(const motion::BodyState& s) const;
  void take_fluid_loads(const FlowSolver& solver, const grid::Grid& grid);
  BodySpec spec_;
  motion::MotionSystem system_;
  std::unique_ptr<motion::Integrator> integrator_;
  Eigen::Vector3d centre_;
  forces::Loads fluid_;
  RigidPose placed_;  ///< the pose the grid has at placed_time_
  /// The grid's nu (body axes) at the last three placements, newest first.
  std::array<motion::Vec6, 3> grid_nu_{};
  motion::Vec6 grid_acceleration_ = motion::Vec6::Zero();  ///< of the step last solved
  double placed_time_ = 0.0;
  bool started_ = false;
};

}  // namespace carena::flow
