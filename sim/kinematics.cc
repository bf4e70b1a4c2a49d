#include "sim/kinematics.h"

#include <cmath>

namespace tooluse::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double wrap_angle(double a) {
  double m = std::fmod(a + 1.0, 2.0);
  if (m < 0) m += 2.0;
  return m - 1.0;
}

ArmPose arm_pose(const ArmDef& arm, const JointAngles& q) {
  ArmPose pose;
  pose.points[0] = arm.base;
  double a = arm.base_angle;
  for (int i = 0; i < kJoints; ++i) {
    a += q[i];
    pose.link_angles[i] = a;
    const double l = arm.link_lengths[i];
    pose.points[i + 1] = {pose.points[i].x + l * std::cos(kPi * a),
                          pose.points[i].y + l * std::sin(kPi * a)};
  }
  pose.hand_angle = wrap_angle(a);
  return pose;
}

Vec2 far_end(Vec2 handle, double angle, double length) {
  return {handle.x + length * std::cos(kPi * angle), handle.y + length * std::sin(kPi * angle)};
}

}  // namespace tooluse::sim
