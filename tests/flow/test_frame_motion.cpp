// FrameMotion (a frame of the body hierarchy turning its grid blocks about an axis fixed in its
// parent) on a parent that translates and turns: the positions it gives, differentiated in
// time, are the velocities it gives, and its rotation's rate is its angular velocity. The
// flow tests (tests/flow/frames.sh) cover a turning frame on a resting parent and a resting
// frame on a turning body; this one has both turning, where the order of R_P R_a and the
// parent's rotation of the frame's rate matter.
#include <gtest/gtest.h>

#include <cmath>

#include "flow/frame_motion.hpp"

namespace carena::flow {
namespace {

TEST(FrameMotion, PositionsVelocitiesAndRotationRateAgreeOnATurningParent) {
  GridMotion parent;  // prescribed: translating and turning about a tilted axis
  parent.velocity = {0.3, -0.2, 0.1};
  parent.angular_velocity = {0.2, -0.1, 0.7};
  parent.centre = {1.0, 0.5, -0.3};
  AxisLaw law;
  law.point = {2.0, -0.4, 0.2};
  law.axis = {0.1, 0.3, 1.0};
  law.angle = 0.2;
  law.rate = 0.4;
  law.amplitude = 0.3;
  law.frequency = 0.25;
  const FrameMotion frame("rudder", parent, law);
  GridMotion m;
  m.centre = law.point;
  m.driver = std::make_shared<FrameMotion>(frame);
  const Eigen::Vector3d x0(2.5, 0.7, -0.4);
  const double h = 1e-5;
  for (const double t : {0.0, 0.7, 3.1}) {
    SCOPED_TRACE(t);
    const Eigen::Vector3d x = m.position(x0, t);
    const Eigen::Vector3d fd = (m.position(x0, t + h) - m.position(x0, t - h)) / (2.0 * h);
    EXPECT_LT((fd - m.point_velocity(x, t)).norm(), 1e-8);
    // R' R^T = [omega]x
    const Eigen::Matrix3d r = m.rotation(t);
    const Eigen::Matrix3d dr = (m.rotation(t + h) - m.rotation(t - h)) / (2.0 * h);
    const Eigen::Matrix3d w = dr * r.transpose();
    const Eigen::Vector3d omega(w(2, 1), w(0, 2), w(1, 0));
    EXPECT_LT((omega - m.pose(t).angular_velocity).norm(), 1e-8);
    // the axis point rides on the parent
    EXPECT_LT((m.position(law.point, t) - parent.position(law.point, t)).norm(), 1e-12);
  }
  // a plane normal to the frame's axis stays a plane only if the parent keeps it too
  EXPECT_FALSE(frame.keeps_normal(Eigen::Vector3d::UnitZ()));
  AxisLaw about_z = law;
  about_z.axis = Eigen::Vector3d::UnitZ();
  EXPECT_TRUE(
      FrameMotion("propeller", GridMotion{}, about_z).keeps_normal(Eigen::Vector3d::UnitZ()));
  EXPECT_FALSE(
      FrameMotion("propeller", GridMotion{}, about_z).keeps_normal(Eigen::Vector3d::UnitX()));
  EXPECT_FALSE(FrameMotion("turning", parent, about_z).keeps_normal(Eigen::Vector3d::UnitZ()));
}

}  // namespace
}  // namespace carena::flow
