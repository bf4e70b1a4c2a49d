#pragma once
// Test helper: joint angles that put a point of the arm's last segment where
// a hand-built test wants it, and command trajectories made of held poses.
#include <cmath>
#include <optional>
#include <stdexcept>

#include "sim/dmp.h"
#include "sim/kinematics.h"

namespace tooluse::sim::testing {

// Joints (relative, units of pi) such that the end of a last segment of
// length `last_length` at absolute angle `last_angle` (units of pi) is at
// `target`. last_length = the last link's length puts the hand there; adding
// a held stick's length puts that stick's far end there.
inline JointAngles solve_arm(const ArmDef& arm, Vec2 target, double last_angle,
                             double last_length) {
  constexpr double kPi = 3.14159265358979323846;
  const double l1 = arm.link_lengths[0], l2 = arm.link_lengths[1];
  const Vec2 w = target - arm.base -
                 last_length * Vec2{std::cos(kPi * last_angle), std::sin(kPi * last_angle)};
  const double d2 = squared_norm(w);
  const double c2 = (d2 - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  if (c2 < -1 || c2 > 1) throw std::runtime_error("solve_arm: target out of reach");
  const double t2 = std::acos(c2);
  const double t1 = std::atan2(w.y, w.x) - std::atan2(l2 * std::sin(t2), l1 + l2 * std::cos(t2));
  const double a1 = t1 / kPi, a2 = (t1 + t2) / kPi;
  return {wrap_angle(a1 - arm.base_angle), wrap_angle(a2 - a1), wrap_angle(last_angle - a2)};
}

// Builds a command trajectory step by step: hold(pose, gripper, n) appends n rows.
class CommandScript {
 public:
  CommandScript& hold(const JointAngles& q, double gripper, int steps) {
    for (int i = 0; i < steps; ++i) rows_.push_back({q[0], q[1], q[2], gripper});
    return *this;
  }
  CommandTrajectory done(int total = 50) {
    if (static_cast<int>(rows_.size()) != total) {
      throw std::runtime_error("CommandScript: " + std::to_string(rows_.size()) + " rows");
    }
    return rows_;
  }
  int size() const { return static_cast<int>(rows_.size()); }

 private:
  CommandTrajectory rows_;
};

inline constexpr double kOpen = 1.0;
inline constexpr double kClosed = -1.0;

}  // namespace tooluse::sim::testing
