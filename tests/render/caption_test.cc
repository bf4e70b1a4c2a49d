#include "render/caption.h"

#include <gtest/gtest.h>

#include "sim/environment.h"

namespace tooluse::render {
namespace {

// docs/model.md §8, paper profile: stick 1 grasped and the sphere moved.
const std::vector<double> kStick1Movement = {0.553673,  0.525472,  0.075942,  0.920128,
                                             -0.269087, -0.038070, -0.377085, -0.703693,
                                             -0.730274, 0.434418,  -0.070703, -0.767364};

TEST(Caption, NamesTheProfileAndTheEngine) {
  EXPECT_EQ(engine_words(sim::EngineKind::analytic, std::nullopt), "analytic engine");
  EXPECT_EQ(engine_words(sim::EngineKind::box2d, sim::ContactMode::physical),
            "box2d engine (physical contact)");
  EXPECT_EQ(caption_head("paper", sim::EngineKind::box2d, sim::ContactMode::kinematic),
            "paper profile \u00b7 box2d engine (kinematic contact)");
  EXPECT_EQ(step_words(0), "rest");
  EXPECT_EQ(step_words(50), "step 49");
  EXPECT_EQ(snapshot_words(50, 8), "steps 0-49, 8 earlier poses");
}

TEST(Caption, SaysWhatIsHeldAndWhereTheSphereIs) {
  auto profile = sim::load_profile("paper");
  const sim::EnvironmentDef& def = profile->environment;
  const sim::SceneState rest = sim::rest_state(def);
  EXPECT_EQ(state_words(def, rest), "");
  EXPECT_EQ(caption_lines("head", "rest", def, rest), std::vector<std::string>{"head \u00b7 rest"});

  sim::SceneState s = rest;
  s.sticks[0].held = true;
  EXPECT_EQ(state_words(def, s), "holding the long stick");
  s.sticks[1].held = true;
  s.sphere_caught_by = 2;
  EXPECT_EQ(state_words(def, s), "holding both sticks \u00b7 sphere on the short stick");
  s = rest;
  s.sphere = def.boxes.centres[2];
  EXPECT_EQ(state_words(def, s), "sphere in box 3");

  sim::Environment env(profile, sim::EngineKind::analytic);
  const sim::SceneState last = env.execute(kStick1Movement, true).states.back();
  const auto lines = caption_lines("head", "step 49", def, last);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "head \u00b7 step 49");
  EXPECT_NE(lines[1].find("holding the long stick"), std::string::npos) << lines[1];
}

}  // namespace
}  // namespace tooluse::render
