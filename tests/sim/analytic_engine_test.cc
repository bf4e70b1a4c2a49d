#include "sim/analytic_engine.h"

#include <gtest/gtest.h>

#include <random>

#include "arm_ik.h"
#include "sim/environment.h"

namespace tooluse::sim {
namespace {

using testing::CommandScript;
using testing::kClosed;
using testing::kOpen;
using testing::solve_arm;

void expect_vector_near(const std::vector<double>& actual, const std::vector<double>& expected,
                        double tol) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) {
    EXPECT_NEAR(actual[i], expected[i], tol) << "dimension " << i;
  }
}

std::vector<double> repeat3(double a, double b) { return {a, a, a, b, b, b}; }

struct Analytic : ::testing::Test {
  Environment paper{load_profile("paper"), EngineKind::analytic};
  Environment cogsci{load_profile("cogsci2016"), EngineKind::analytic};
  const EnvironmentDef& env() const { return paper.profile().environment; }
};

// docs/model.md §8 reference vectors, to 1e-5 (it prints 8 decimals).
TEST_F(Analytic, Cogsci2016NoToolContact) {
  Outcome o = cogsci.execute(std::vector<double>{
      0.48981662, -0.23193498, 0.26313222, -0.29216035, 0.28578779, -0.63969026, 0.82305975,
      0.86425687, -0.05611152, -0.34211432, -0.60495534, -0.93206953});
  std::vector<double> expected = {0.52083210, 0.50888542, 0.45883422, 0.44162417, 0.52735919,
                                  0.44755169, -1,         -1,         -1};
  for (double v : repeat3(-1.17426407, 0.67426407)) expected.push_back(v);
  for (double v : repeat3(0.96213203, 0.46213203)) expected.push_back(v);
  for (double v : {0.0, 1.2, 0.0, 0.2}) expected.push_back(v);
  expect_vector_near(o.sensory, expected, 1e-5);
  EXPECT_EQ(o.final.held, 0);
  EXPECT_EQ(o.final.box, 0);
}

TEST_F(Analytic, Cogsci2016Stick1GraspedSphereInBox9) {
  Outcome o = cogsci.execute(std::vector<double>{0.924197, -0.569363, -0.875116, -0.910702,
                                                 0.439348, 0.291507, -0.806210, -0.388741, 0.269785,
                                                 -0.623245, -0.310115, -0.730651});
  expect_vector_near(o.sensory, {-0.78186590, -0.25329714, -0.01181577, 0.16098930, 0.80221000,
                                 0.66350265,  1,           -1,          -1,         -1.17426407,
                                 0.21782308,  0.58741748,  0.67426407,  1.17375506, 0.69382624,
                                 0.96213203,  0.96213203,  0.96213203,  0.46213203, 0.46213203,
                                 0.46213203,  0.58741748,  0.69382624,  9,          0.09466617},
                     1e-5);
  EXPECT_EQ(o.final.box, 9);
  EXPECT_EQ(o.final.held, 1);
}

TEST_F(Analytic, Cogsci2016Stick2GraspedSphereMoved) {
  Outcome o = cogsci.execute(std::vector<double>{-0.854725, -0.538114, 0.310424, 0.705024, 0.984553,
                                                 -0.027951, -0.969783, 0.722635, 0.662129, 0.150674,
                                                 -0.287250, -0.215244});
  std::vector<double> expected = {0.39599747,  -0.79283264, -0.93818742, 0.73509763, 0.46780624,
                                  -0.03753271, -1,          -1,          -1};
  for (double v : repeat3(-1.17426407, 0.67426407)) expected.push_back(v);
  for (double v : {0.68934621, -0.95430165, -1.21244464, 0.79791893, 0.72064564, 0.08405256,
                   -1.21244464, 0.08405256, 0.0, 0.20552821}) {
    expected.push_back(v);
  }
  expect_vector_near(o.sensory, expected, 1e-5);
}

TEST_F(Analytic, PaperStick1GraspedSphereMoved) {
  Outcome o = paper.execute(std::vector<double>{0.553673, 0.525472, 0.075942, 0.920128, -0.269087,
                                                -0.038070, -0.377085, -0.703693, -0.730274,
                                                0.434418, -0.070703, -0.767364});
  std::vector<double> expected = {-0.74966869, -0.20628216, -0.05073021, 0.40953061, 0.88175002,
                                  0.95811577,  -1,          -1,          -1,         -0.72165881,
                                  0.17433261,  0.25135587,  1.00887646,  1.34557369, 1.47652101};
  for (double v : repeat3(0.96213203, 0.46213203)) expected.push_back(v);
  for (double v : {0.18617822, 1.54942033, 0.0, 0.23872320}) expected.push_back(v);
  expect_vector_near(o.sensory, expected, 1e-5);
}

TEST_F(Analytic, RestPose) {
  CommandTrajectory rest(50, CommandRow{0, 0, 0, 0});
  Outcome o = paper.execute_commands(rest, true);
  std::vector<double> expected = {0, 0, 0, 1, 1, 1, 1, 1, 1};  // gripper 0 >= 0: open
  for (double v : repeat3(-1.17426407, 0.67426407)) expected.push_back(v);
  for (double v : repeat3(0.96213203, 0.46213203)) expected.push_back(v);
  for (double v : {0.0, 1.2, 0.0, 0.2}) expected.push_back(v);
  expect_vector_near(o.sensory, expected, 1e-8);
  ASSERT_EQ(o.states.size(), 51u) << "the rest state, then one per step";
  EXPECT_EQ(o.states[0].gripper, 0);
  EXPECT_EQ(o.states[1].gripper, 1);
  EXPECT_NEAR(o.final.hand.x, 0.0, 1e-15);
  EXPECT_NEAR(o.final.hand.y, 1.0, 1e-15);
  // The zero motor vector gives the same movement.
  EXPECT_EQ(paper.execute(std::vector<double>(12, 0.0)).sensory, o.sensory);
}

TEST_F(Analytic, GraspEachStickThenCarryIt) {
  for (int i = 0; i < kSticks; ++i) {
    const StickDef& stick = env().sticks[i];
    const double angle = i == 0 ? -0.75 : -0.25;  // pointing down onto the handle
    JointAngles at_handle = solve_arm(env().arm, stick.handle, angle, env().arm.link_lengths[2]);
    JointAngles up{0.1, -0.2, 0.3};
    CommandScript s;
    s.hold(at_handle, kOpen, 10).hold(at_handle, kClosed, 10).hold(up, kClosed, 30);
    Outcome o = paper.execute_commands(s.done(), true);
    const SceneState& before = o.states[10];   // after step 9: gripper open, not held
    const SceneState& grasped = o.states[11];  // after step 10: the gripper closed
    EXPECT_FALSE(before.sticks[i].held);
    EXPECT_TRUE(grasped.sticks[i].held) << "stick " << i + 1;
    EXPECT_FALSE(grasped.sticks[1 - i].held);
    ArmPose pose = arm_pose(env().arm, up);
    EXPECT_NEAR(o.final.stick_ends[i].x, far_end(pose.hand(), pose.hand_angle, stick.length).x,
                1e-12);
    EXPECT_EQ(o.final.held, i + 1);
    EXPECT_EQ(o.states.back().sticks[i].handle, pose.hand());
  }
}

TEST_F(Analytic, NoGraspWhenTheHandIsJustOutOfTolerance) {
  const StickDef& stick = env().sticks[1];
  Vec2 near_miss = stick.handle + Vec2{0.0, env().grasp_tolerance * 1.001};
  Vec2 near_hit = stick.handle + Vec2{0.0, env().grasp_tolerance * 0.999};
  for (auto [target, grasps] : {std::pair{near_miss, false}, std::pair{near_hit, true}}) {
    JointAngles q = solve_arm(env().arm, target, -0.25, env().arm.link_lengths[2]);
    CommandScript s;
    s.hold(q, kOpen, 5).hold(q, kClosed, 45);
    EXPECT_EQ(paper.execute_commands(s.done()).final.held, grasps ? 2 : 0);
  }
}

TEST_F(Analytic, NoGraspAtStepZeroEvenWithTheHandOnTheHandle) {
  const StickDef& stick = env().sticks[1];
  JointAngles q = solve_arm(env().arm, stick.handle, -0.25, env().arm.link_lengths[2]);
  CommandScript s;
  s.hold(q, kClosed, 50);  // closed from the start: the state before step 0 is 0, never +1
  EXPECT_EQ(paper.execute_commands(s.done()).final.held, 0);
}

TEST_F(Analytic, ReleaseLeavesTheStickWhereItWasThenRegrasp) {
  const StickDef& stick = env().sticks[1];
  JointAngles at_handle = solve_arm(env().arm, stick.handle, -0.25, env().arm.link_lengths[2]);
  Vec2 drop{0.4, 0.5};
  JointAngles at_drop = solve_arm(env().arm, drop, 0.0, env().arm.link_lengths[2]);
  JointAngles away{0.2, 0.1, 0.0};
  CommandScript s;
  s.hold(at_handle, kOpen, 5)
      .hold(at_handle, kClosed, 5)  // grasp at step 5
      .hold(at_drop, kClosed, 10)   // carry to the drop point
      .hold(away, kOpen, 10)        // release at step 20: stays at the drop point
      .hold(at_drop, kOpen, 10)
      .hold(at_drop, kClosed, 10);  // re-grasp at step 40 where it was dropped
  Outcome o = paper.execute_commands(s.done(), true);
  const SceneState& released = o.states[21];
  EXPECT_FALSE(released.sticks[1].held);
  EXPECT_NEAR(released.sticks[1].handle.x, drop.x, 1e-12);
  EXPECT_NEAR(released.sticks[1].handle.y, drop.y, 1e-12);
  EXPECT_NEAR(released.sticks[1].angle, 0.0, 1e-12);
  EXPECT_EQ(o.states[35].sticks[1].handle, released.sticks[1].handle) << "lies where dropped";
  EXPECT_FALSE(o.states[40].sticks[1].held);
  EXPECT_TRUE(o.states[41].sticks[1].held) << "grasped again where it lay";
  EXPECT_EQ(o.final.held, 2);
}

TEST_F(Analytic, BothSticksHeldWhenBothHandlesAreInReach) {
  // Carry stick 1's handle next to stick 2's handle, drop it, close again there.
  const StickDef& s1 = env().sticks[0];
  const StickDef& s2 = env().sticks[1];
  JointAngles at_s1 = solve_arm(env().arm, s1.handle, -0.75, env().arm.link_lengths[2]);
  Vec2 beside = s2.handle + Vec2{-0.05, 0.0};
  JointAngles at_beside_high =
      solve_arm(env().arm, beside + Vec2{0, 0.3}, 0.25, env().arm.link_lengths[2]);
  JointAngles at_beside = solve_arm(env().arm, beside, -0.25, env().arm.link_lengths[2]);
  CommandScript s;
  s.hold(at_s1, kOpen, 5)
      .hold(at_s1, kClosed, 10)           // grasp stick 1
      .hold(at_beside_high, kClosed, 10)  // carry it over
      .hold(at_beside, kClosed, 5)        // handle 1 now 0.05 from handle 2
      .hold(at_beside, kOpen, 5)          // drop it there
      .hold(at_beside, kClosed, 15);      // close: both handles within 0.1
  Outcome o = paper.execute_commands(s.done(), true);
  EXPECT_EQ(o.states[35].sticks[0].held, false);
  EXPECT_EQ(o.final.held, 3) << "both sticks held at once";
}

TEST_F(Analytic, SphereCaughtByEachStickAndDroppedIntoABox) {
  for (int i = 0; i < kSticks; ++i) {
    const StickDef& stick = env().sticks[i];
    const double reach = env().arm.link_lengths[2] + stick.length;  // the stick extends link 3
    JointAngles at_handle =
        solve_arm(env().arm, stick.handle, i == 0 ? -0.75 : -0.25, env().arm.link_lengths[2]);
    // Bring the far end onto the sphere, then over box 8 (0, 0.9) with the short stick or
    // box 7 (-0.6, 0.6) with the long one.
    JointAngles on_sphere = solve_arm(env().arm, env().sphere.rest, 0.5, reach);
    Vec2 box = i == 0 ? Vec2{-0.6, 0.6} : Vec2{0.0, 0.9};
    JointAngles over_box = solve_arm(env().arm, box, i == 0 ? 1.0 : 0.5, reach);
    CommandScript s;
    s.hold(at_handle, kOpen, 5)
        .hold(at_handle, kClosed, 10)
        .hold(on_sphere, kClosed, 10)
        .hold(over_box, kClosed, 10)
        .hold(over_box, kOpen, 15);  // drop the stick: the sphere stays on its far end
    Outcome o = paper.execute_commands(s.done(), true);
    EXPECT_EQ(o.states[26].sphere_caught_by, i + 1);
    EXPECT_NEAR(o.final.sphere.x, box.x, 1e-9) << "stick " << i + 1;
    EXPECT_NEAR(o.final.sphere.y, box.y, 1e-9);
    EXPECT_EQ(o.final.held, 0);
    EXPECT_EQ(o.final.box, i == 0 ? 7 : 8);
    EXPECT_EQ(o.sensory[23], i == 0 ? 7 : 8);
    EXPECT_NEAR(o.sensory[24], 0.0, 1e-9);
  }
}

TEST_F(Analytic, HandAloneNeverMovesTheSphere) {
  JointAngles up{0, 0, 0};
  CommandScript s;
  s.hold(up, kOpen, 25).hold(up, kClosed, 25);
  Outcome o = paper.execute_commands(s.done());
  EXPECT_EQ(o.final.sphere, env().sphere.rest);
}

TEST_F(Analytic, OutOfRangeCommandsAndMotorValuesAreClipped) {
  CommandTrajectory wild(50, CommandRow{3.0, -7.0, 1.5, -2.0});
  CommandTrajectory clipped(50, CommandRow{1.0, -1.0, 1.0, -1.0});
  EXPECT_EQ(paper.execute_commands(wild).sensory, paper.execute_commands(clipped).sensory);
  std::vector<double> big(12, 4.0), one(12, 1.0);
  EXPECT_EQ(paper.execute(big).sensory, paper.execute(one).sensory);
}

// Steps at which a stick is only carried skip the pose when the sphere is
// out of every held stick's reach (sim/catch_bound.h); recording the states
// computes every step. Both must give the same outcome, bit for bit, in
// movements that grasp, carry, catch, release and grasp again.
TEST_F(Analytic, SkippedCarriedStepsChangeNothing) {
  const EnvironmentDef& e = env();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> joint(-1, 1), unit(0, 1);
  std::vector<JointAngles> anchors;
  for (int i = 0; i < kSticks; ++i) {
    anchors.push_back(solve_arm(e.arm, e.sticks[i].handle, i == 0 ? -0.75 : -0.25,
                                e.arm.link_lengths[2]));
    anchors.push_back(solve_arm(e.arm, e.sphere.rest, 0.5, e.arm.link_lengths[2] + e.sticks[i].length));
  }
  int held_movements = 0, catches = 0, releases_while_held = 0;
  for (int n = 0; n < 3000; ++n) {
    // Five steps open at a stick's handle, five closed (a grasp), then four
    // straight paths in joint space to waypoints, often the stick's reach of
    // the sphere, with the gripper drawn per path (open: a release).
    CommandTrajectory rows;
    JointAngles from = anchors[2 * (n % kSticks)];
    for (int k = 0; k < 10; ++k) rows.push_back({from[0], from[1], from[2], k < 5 ? kOpen : kClosed});
    for (int seg = 0; seg < 4; ++seg) {
      JointAngles to{joint(rng), joint(rng), joint(rng)};
      if (unit(rng) < 0.4) to = anchors[2 * (n % kSticks) + 1];
      for (double& v : to) v = std::clamp(v + 0.05 * (unit(rng) - 0.5), -1.0, 1.0);
      const double gripper = unit(rng) < 0.7 ? kClosed : kOpen;
      for (int k = 0; k < 10; ++k) {
        const double f = (k + 1) / 10.0;
        rows.push_back({from[0] + f * (to[0] - from[0]), from[1] + f * (to[1] - from[1]),
                        from[2] + f * (to[2] - from[2]), gripper});
      }
      from = to;
    }
    const Outcome fast = paper.execute_commands(rows);
    const Outcome every = paper.execute_commands(rows, true);
    ASSERT_EQ(fast.sensory, every.sensory) << "movement " << n;
    ASSERT_EQ(fast.final.hand, every.final.hand);
    ASSERT_EQ(fast.final.stick_ends[0], every.final.stick_ends[0]);
    ASSERT_EQ(fast.final.stick_ends[1], every.final.stick_ends[1]);
    ASSERT_EQ(fast.final.sphere, every.final.sphere);
    ASSERT_EQ(fast.final.held, every.final.held);
    ASSERT_EQ(fast.final.box, every.final.box);
    bool held = false;
    for (std::size_t t = 1; t < every.states.size(); ++t) {
      const SceneState& before = every.states[t - 1];
      const SceneState& now = every.states[t];
      for (int i = 0; i < kSticks; ++i) {
        held = held || now.sticks[i].held;
        if (before.sticks[i].held && !now.sticks[i].held) ++releases_while_held;
      }
      if (before.sphere_caught_by == 0 && now.sphere_caught_by != 0) ++catches;
    }
    held_movements += held;
  }
  // The cases the skipping must get right, each seen many times.
  EXPECT_GT(held_movements, 1500);
  EXPECT_GT(catches, 200);
  EXPECT_GT(releases_while_held, 1000);
}

}  // namespace
}  // namespace tooluse::sim
