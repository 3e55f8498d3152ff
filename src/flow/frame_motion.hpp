// A frame of the body hierarchy carrying grid blocks ([[flow.frame]], docs/overset.md "Frames
// on bodies"): it turns about an axis fixed in its parent (the flow-moved body of [flow.body],
// or the inertial frame) by a prescribed angle
//   delta(t) = angle + rate t + amplitude sin(2 pi frequency t),
// as a rudder on its stock or a propeller on its shaft (src/motion/frame_tree.hpp's axis
// frame). A point built at x0 is then, with the parent's pose (R_P, o_P about its centre c_P),
//   x = o_P + R_P (p - c_P) + R_P R_a(delta) (x0 - p),
// moving at v_P + omega_P x (x - o_P) + R_P (delta' a) x (x - origin).
#pragma once

#include <string>

#include "flow/flow_solver.hpp"

namespace carena::flow {

struct AxisLaw {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< p, a point of the axis as built [m]
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< a (normalised by the constructor)
  double angle = 0.0;                               ///< [rad]
  double rate = 0.0;                                ///< [rad/s]
  double amplitude = 0.0;                           ///< [rad]
  double frequency = 0.0;                           ///< [Hz]
  double at(double t) const;
  double rate_at(double t) const;
};

class FrameMotion final : public MotionDriver {
 public:
  /// `parent` the parent's motion (a body's, with its driver; or none: the inertial frame).
  FrameMotion(std::string name, GridMotion parent, AxisLaw law);
  void advance(double /*t_next*/) override {}
  RigidPose pose(double t) const override;
  bool keeps_normal(const Eigen::Vector3d& n) const override {
    return (!parent_.moving() || parent_.keeps_normal(n)) && law_.axis.cross(n).norm() <= 1e-12;
  }
  bool function_of_time() const override { return parent_.prescribed(); }

 private:
  std::string name_;
  GridMotion parent_;
  AxisLaw law_;
};

}  // namespace carena::flow
