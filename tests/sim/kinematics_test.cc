#include "sim/kinematics.h"

#include <gtest/gtest.h>

#include "arm_ik.h"
#include "sim/profile.h"

namespace tooluse::sim {
namespace {

TEST(Kinematics, RestPoseIsVerticalWithTheHandAtZeroOne) {
  ArmDef arm;
  ArmPose p = arm_pose(arm, {0, 0, 0});
  EXPECT_NEAR(p.hand().x, 0.0, 1e-15);
  EXPECT_NEAR(p.hand().y, 1.0, 1e-15);
  EXPECT_NEAR(p.points[1].y, 0.5, 1e-15);
  EXPECT_NEAR(p.points[2].y, 0.8, 1e-15);
  EXPECT_EQ(p.hand_angle, 0.5);
}

TEST(Kinematics, AbsoluteAnglesAccumulate) {
  ArmDef arm;
  ArmPose p = arm_pose(arm, {-0.5, 0.5, 0.5});  // link 1 along +x, link 2 up, link 3 along -x
  EXPECT_NEAR(p.points[1].x, 0.5, 1e-12);
  EXPECT_NEAR(p.points[1].y, 0.0, 1e-12);
  EXPECT_NEAR(p.points[2].x, 0.5, 1e-12);
  EXPECT_NEAR(p.points[2].y, 0.3, 1e-12);
  EXPECT_NEAR(p.hand().x, 0.3, 1e-12);
  EXPECT_NEAR(p.hand().y, 0.3, 1e-12);
  EXPECT_EQ(p.hand_angle, -1.0) << "1.0 wraps to -1";
}

TEST(Kinematics, WrapAngleUsesANonNegativeModulo) {
  EXPECT_EQ(wrap_angle(0.25), 0.25);
  EXPECT_EQ(wrap_angle(1.0), -1.0);
  EXPECT_EQ(wrap_angle(-1.0), -1.0);
  EXPECT_EQ(wrap_angle(1.5), -0.5);
  EXPECT_EQ(wrap_angle(-1.5), 0.5);
  EXPECT_EQ(wrap_angle(3.25), -0.75);
}

TEST(Kinematics, FarEndOfTheSticksAtRest) {
  Vec2 e1 = far_end({-0.75, 0.25}, 0.75, 0.6);
  EXPECT_NEAR(e1.x, -1.174264, 1e-6);
  EXPECT_NEAR(e1.y, 0.674264, 1e-6);
}

TEST(Kinematics, TestIkReachesItsTarget) {
  ArmDef arm;
  struct Case {
    Vec2 target;
    double angle;
  };
  for (Case c : {Case{{0.75, 0.25}, -0.3}, Case{{-0.75, 0.25}, -0.75}, Case{{0.2, 0.6}, 0.9}}) {
    const Vec2 target = c.target;
    JointAngles q = testing::solve_arm(arm, target, c.angle, arm.link_lengths[2]);
    ArmPose p = arm_pose(arm, q);
    EXPECT_NEAR(p.hand().x, target.x, 1e-12);
    EXPECT_NEAR(p.hand().y, target.y, 1e-12);
    EXPECT_NEAR(p.hand_angle, c.angle, 1e-12);
  }
}

}  // namespace
}  // namespace tooluse::sim
