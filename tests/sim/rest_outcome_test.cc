// The scene at rest (sim/rest_outcome.h) and a classic state as a frame
// (sim/classic_frame.h), against what the engines give for a movement that
// holds the rest pose.
#include "sim/rest_outcome.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim/classic_frame.h"
#include "sim/environment.h"
#include "sim/scene_engine.h"

namespace tooluse::sim {
namespace {

// A movement that keeps the arm at rest, the gripper open: every channel but
// the gripper reads what the rest reads.
std::vector<double> holding_rest(const Environment& env) {
  std::vector<double> c(static_cast<std::size_t>(env.profile().environment.dmp.steps) * env.dofs(),
                        0.0);
  return c;
}

TEST(RestOutcome, IsWhatAMovementHoldingTheRestReadsButTheGripper) {
  for (const char* name : {"paper", "cogsci2016", "iros2016"}) {
    SCOPED_TRACE(name);
    const auto profile = load_profile(name);
    Environment env(profile, EngineKind::analytic);
    const Outcome held = env.execute_flat_commands(holding_rest(env));
    const SceneFrame rest = profile->scene.classic ? classic_frame(profile->environment,
                                                                   rest_state(profile->environment))
                                                   : scene_rest_frame(profile->scene);
    const Outcome o = rest_outcome(profile->scene, rest, profile->environment.dmp.steps);
    const SensoryLayout& layout = env.layout();
    ASSERT_EQ(o.sensory.size(), held.sensory.size());
    const auto& names = layout.column_names();
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i].starts_with("gripper_")) {
        EXPECT_EQ(o.sensory[i], 0) << names[i];  // before step 0
        EXPECT_EQ(held.sensory[i], 1) << names[i];
      } else if (!profile->scene.random() || names[i].starts_with("hand_")) {
        // (iros2016's distractors walk during the movement, not at rest)
        EXPECT_NEAR(o.sensory[i], held.sensory[i], 1e-15) << names[i];
      }
    }
    EXPECT_EQ(o.final_columns.size(), env.final_column_names().size());
    ASSERT_EQ(o.frames.size(), 1u);
  }
}

TEST(RestOutcome, LeavesOutTheSensoryNoise) {
  auto profile = load_profile("iros2016");
  SceneDef noisy = profile->scene;
  noisy.sensory.uniform_noise = 0.5;
  const SceneFrame rest = scene_rest_frame(noisy);
  const Outcome a = rest_outcome(noisy, rest, 50);
  const Outcome b = rest_outcome(profile->scene, rest, 50);
  EXPECT_EQ(a.sensory, b.sensory);
}

TEST(ClassicFrame, IsTheSceneEnginesRestFrameOfTheClassicScene) {
  const auto profile = load_profile("paper");
  const SceneFrame a = classic_frame(profile->environment, rest_state(profile->environment));
  const SceneFrame b = scene_rest_frame(profile->scene);
  ASSERT_EQ(a.arm.size(), b.arm.size());
  for (std::size_t j = 0; j < a.arm.size(); ++j) {
    EXPECT_NEAR(a.arm[j].x, b.arm[j].x, 1e-15);
    EXPECT_NEAR(a.arm[j].y, b.arm[j].y, 1e-15);
  }
  ASSERT_EQ(a.sticks.size(), b.sticks.size());
  for (std::size_t i = 0; i < a.sticks.size(); ++i) {
    EXPECT_EQ(a.sticks[i].handle.x, b.sticks[i].handle.x);
    EXPECT_NEAR(a.sticks[i].end.x, b.sticks[i].end.x, 1e-15);
    EXPECT_NEAR(a.sticks[i].end.y, b.sticks[i].end.y, 1e-15);
  }
  ASSERT_EQ(a.objects.size(), 1u);
  EXPECT_EQ(a.objects[0].y, b.objects[0].y);
  EXPECT_EQ(a.gripper, 0);
}

TEST(Environment, FlatCommandsAreTheRowsOfAnyArm) {
  Environment env(load_profile("paper"), EngineKind::analytic);
  std::vector<double> m(12, 0.3);
  const CommandTrajectory rows = env.commands(m);
  std::vector<double> flat;
  for (const CommandRow& r : rows) flat.insert(flat.end(), r.begin(), r.end());
  EXPECT_EQ(env.execute_flat_commands(flat).sensory, env.execute(m).sensory);
  flat.pop_back();
  EXPECT_THROW(env.execute_flat_commands(flat), core::InputError);
}

}  // namespace
}  // namespace tooluse::sim
