#include "flow/frame_motion.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "core/error.hpp"

namespace carena::flow {

double AxisLaw::at(double t) const {
  return angle + rate * t + amplitude * std::sin(2.0 * std::numbers::pi * frequency * t);
}

double AxisLaw::rate_at(double t) const {
  const double w = 2.0 * std::numbers::pi * frequency;
  return rate + amplitude * w * std::cos(w * t);
}

FrameMotion::FrameMotion(std::string name, GridMotion parent, AxisLaw law)
    : name_(std::move(name)), parent_(std::move(parent)), law_(std::move(law)) {
  if (!(law_.axis.norm() > 0.0)) throw Error("flow: frame '" + name_ + "' has a zero axis");
  law_.axis.normalize();
}

RigidPose FrameMotion::pose(double t) const {
  RigidPose p;  // the parent's: the inertial frame unless it moves
  p.origin = parent_.centre;
  if (parent_.moving()) p = parent_.pose(t);
  const double delta = law_.at(t);
  RigidPose q;
  q.origin = p.origin + p.rotation * (law_.point - parent_.centre);
  q.rotation = p.rotation * Eigen::AngleAxisd(delta, law_.axis).toRotationMatrix();
  q.angular_velocity = p.angular_velocity + p.rotation * (law_.rate_at(t) * law_.axis);
  q.velocity = p.velocity + p.angular_velocity.cross(q.origin - p.origin);
  return q;
}

}  // namespace carena::flow
