#include "sim/environment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/error.h"

namespace tooluse::sim {
namespace {

template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error thrown";
  return "";
}

TEST(Environment, MotorVectorsAreValidatedNeverFixed) {
  Environment env(load_profile("paper"), EngineKind::analytic);
  EXPECT_EQ(error_of([&] { env.execute(std::vector<double>(11, 0.0)); }),
            "motor vector has 11 values, expected 12");
  std::vector<double> m(12, 0.0);
  m[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_of([&] { env.execute(m); }),
            "motor value 3 of 12 is nan (must be a finite number)");
  m[2] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(error_of([&] { env.execute(m); }),
            "motor value 3 of 12 is -inf (must be a finite number)");
}

TEST(Environment, CommandTrajectoriesAreValidated) {
  Environment env(load_profile("paper"), EngineKind::analytic);
  EXPECT_EQ(error_of([&] { env.execute_commands(CommandTrajectory(49)); }),
            "command trajectory has 49 rows, expected 50");
  CommandTrajectory q(50);
  q[7][3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_of([&] { env.execute_commands(q); }),
            "command trajectory row 7 column 4 is not finite");
}

TEST(Environment, AnalyticHasNoContactMode) {
  EXPECT_EQ(error_of([] {
              Environment(load_profile("paper"), EngineKind::analytic, ContactMode::physical);
            }),
            "the analytic engine has no contact mode (got 'physical'); use --engine box2d");
}

TEST(Environment, EngineAndContactNames) {
  EXPECT_EQ(parse_engine_kind("box2d"), EngineKind::box2d);
  EXPECT_EQ(parse_contact_mode("physical"), ContactMode::physical);
  EXPECT_EQ(error_of([] { parse_engine_kind("bullet"); }),
            "unknown engine 'bullet' (known: analytic, box2d)");
  EXPECT_EQ(error_of([] { parse_contact_mode("soft"); }),
            "unknown contact mode 'soft' (known: kinematic, physical)");
}

TEST(Environment, SameInputSameBitsWithinAProcess) {
  auto profile = load_profile("paper");
  Environment a(profile, EngineKind::analytic), b(profile, EngineKind::analytic);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    std::vector<double> m(12);
    for (double& v : m) v = u(rng);
    Outcome first = a.execute(m, true);
    Outcome again = a.execute(m, true);
    Outcome other = b.execute(m);
    ASSERT_EQ(first.sensory, again.sensory);
    ASSERT_EQ(first.sensory, other.sensory);
    ASSERT_EQ(final_state_columns(first.final), final_state_columns(other.final));
  }
}

TEST(Environment, RecordedStatesAgreeWithTheSensoryVector) {
  Environment env(load_profile("cogsci2016"), EngineKind::analytic);
  Outcome o = env.execute(
      std::vector<double>{0.924197, -0.569363, -0.875116, -0.910702, 0.439348, 0.291507, -0.806210,
                          -0.388741, 0.269785, -0.623245, -0.310115, -0.730651},
      true);
  ASSERT_EQ(o.states.size(), 51u);
  const SceneState& last = o.states.back();
  EXPECT_EQ(last.sphere, o.final.sphere);
  ArmPose pose = arm_pose(env.profile().environment.arm, last.joints);
  EXPECT_EQ(pose.hand(), o.final.hand);
  // Step 15 (a sample step): hand x is sensory dimension 0.
  ArmPose p15 = arm_pose(env.profile().environment.arm, o.states[16].joints);
  EXPECT_EQ(p15.hand().x, o.sensory[0]);
  EXPECT_EQ(last.sphere_caught_by, 1);
}

}  // namespace
}  // namespace tooluse::sim
