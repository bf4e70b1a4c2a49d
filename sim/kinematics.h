#pragma once
// Closed-form geometry shared by the engines and the renderer (docs/model.md §2.2-2.3).
#include <array>

#include "sim/profile.h"

namespace tooluse::sim {

using JointAngles = std::array<double, kJoints>;  // relative, units of pi

struct ArmPose {
  std::array<Vec2, kJoints + 1> points;     // base, joint 2, joint 3, hand
  std::array<double, kJoints> link_angles;  // absolute, units of pi
  Vec2 hand() const { return points[kJoints]; }
  // Direction of the last link, wrapped to [-1, 1): ((a3 + 1) mod 2) - 1.
  double hand_angle;
};

ArmPose arm_pose(const ArmDef& arm, const JointAngles& q);

// Wraps an angle in units of pi to [-1, 1) with a non-negative modulo.
double wrap_angle(double a);

// handle + length * (cos(pi angle), sin(pi angle)).
Vec2 far_end(Vec2 handle, double angle, double length);

}  // namespace tooluse::sim
