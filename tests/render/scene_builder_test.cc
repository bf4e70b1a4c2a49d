#include "render/scene_builder.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "sim/environment.h"
#include "sim/kinematics.h"

namespace tooluse::render {
namespace {

// docs/model.md §8, paper profile: stick 1 grasped and the sphere moved.
const std::vector<double> kStick1Movement = {0.553673,  0.525472,  0.075942,  0.920128,
                                             -0.269087, -0.038070, -0.377085, -0.703693,
                                             -0.730274, 0.434418,  -0.070703, -0.767364};

class SceneBuilderTest : public testing::Test {
 protected:
  SceneBuilderTest()
      : profile_(sim::load_profile("paper")),
        env_(profile_->environment),
        style_(load_style(default_style_path())),
        builder_(env_, style_),
        view_(View(style_.default_view, 800, 800).box()) {}

  template <typename T>
  const T& shape(const DrawList& d, const std::string& tag) {
    const Shape* s = d.find(tag);
    EXPECT_NE(s, nullptr) << tag;
    if (!s) throw std::runtime_error("no shape " + tag);
    const T* g = std::get_if<T>(&s->geometry);
    if (!g) throw std::runtime_error("shape " + tag + " has another type");
    return *g;
  }
  static std::size_t index_of(const DrawList& d, const std::string& tag) {
    for (std::size_t i = 0; i < d.shapes.size(); ++i) {
      if (d.shapes[i].tag == tag) return i;
    }
    return d.shapes.size();
  }
  std::vector<sim::SceneState> movement() {
    sim::Environment env(profile_, sim::EngineKind::analytic);
    return env.execute(kStick1Movement, true).states;
  }

  std::shared_ptr<const sim::Profile> profile_;
  const sim::EnvironmentDef& env_;
  Style style_;
  SceneBuilder builder_;
  ViewBox view_;
};

void expect_near(sim::Vec2 a, sim::Vec2 b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
}

TEST_F(SceneBuilderTest, RestSticksSphereAndArmSitWhereTheSpecPutsThem) {
  const DrawList d = builder_.frame(sim::rest_state(env_), view_);
  const auto& stick1 = shape<Polyline>(d, "stick.1");
  ASSERT_EQ(stick1.points.size(), 2u);
  expect_near(stick1.points[0], {-0.75, 0.25});
  expect_near(stick1.points[1], {-1.174264, 0.674264}, 1e-6);  // docs/model.md §2.3
  EXPECT_EQ(stick1.width, env_.box2d.stick_width);
  const auto& stick2 = shape<Polyline>(d, "stick.2");
  expect_near(stick2.points[1], {0.962132, 0.462132}, 1e-6);
  expect_near(shape<Circle>(d, "stick.1.handle").centre, {-0.75, 0.25});
  expect_near(shape<Circle>(d, "stick.2.handle").centre, {0.75, 0.25});
  EXPECT_EQ(d.find("stick.1.halo"), nullptr);  // nothing is held at rest

  const auto& sphere = shape<Circle>(d, "sphere");
  expect_near(sphere.centre, {0, 1.2});
  EXPECT_EQ(sphere.radius, env_.box2d.sphere_radius);
  EXPECT_EQ(sphere.fill, style_.colours.sphere);

  const auto& links = shape<Polyline>(d, "arm.links");
  ASSERT_EQ(links.points.size(), 4u);
  expect_near(links.points[0], {0, 0});
  expect_near(links.points[1], {0, 0.5});
  expect_near(links.points[2], {0, 0.8});
  expect_near(links.points[3], {0, 1.0});  // the hand at rest
  expect_near(shape<Circle>(d, "arm.joint.1").centre, {0, 0.5});
}

TEST_F(SceneBuilderTest, EveryBoxIsASquareOfTheProfileWithItsNumber) {
  const DrawList d = builder_.frame(sim::rest_state(env_), view_);
  ASSERT_EQ(env_.boxes.centres.size(), 10u);
  const double h = env_.boxes.side / 2;
  for (int id = 1; id <= 10; ++id) {
    const std::string tag = "box." + std::to_string(id);
    const sim::Vec2 c = env_.boxes.centres[id - 1];
    const auto& fill = shape<Polygon>(d, tag);
    const auto& outline = shape<Polyline>(d, tag + ".outline");
    ASSERT_EQ(fill.points.size(), 4u);
    EXPECT_TRUE(outline.closed);
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_NEAR(std::abs(fill.points[k].x - c.x), h, 1e-12) << tag;
      EXPECT_NEAR(std::abs(fill.points[k].y - c.y), h, 1e-12) << tag;
      expect_near(outline.points[k], fill.points[k]);
    }
    EXPECT_EQ(fill.fill, style_.colours.box_fill) << "the sphere is in no box at rest";
    const auto& label = shape<Text>(d, tag + ".label");
    EXPECT_EQ(label.text, std::to_string(id));
    EXPECT_GT(label.anchor.x, c.x - h);  // inside the box
    EXPECT_LT(label.anchor.y, c.y + h);
  }
}

TEST_F(SceneBuilderTest, TheBoxHoldingTheSphereIsTinted) {
  sim::SceneState s = sim::rest_state(env_);
  s.sphere = env_.boxes.centres[8];  // box 9
  const DrawList d = builder_.frame(s, view_);
  EXPECT_EQ(shape<Polygon>(d, "box.9").fill, style_.colours.box_target);
  EXPECT_EQ(shape<Polygon>(d, "box.8").fill, style_.colours.box_fill);
  expect_near(shape<Circle>(d, "sphere").centre, env_.boxes.centres[8]);
}

TEST_F(SceneBuilderTest, GripperOpenOrClosedAroundTheHand) {
  sim::SceneState s = sim::rest_state(env_);
  s.joints = {0.1, -0.3, 0.25};
  const sim::ArmPose pose = sim::arm_pose(env_.arm, s.joints);
  auto gap = [&](double gripper) {
    s.gripper = gripper;
    const DrawList d = builder_.frame(s, view_);  // kept: shape() refers into it
    const auto& g = shape<Polyline>(d, "gripper");
    EXPECT_EQ(g.points.size(), 4u);
    // The palm (points 1 and 2) is centred on the hand, across the last link.
    expect_near(0.5 * (g.points[1] + g.points[2]), pose.hand());
    const sim::Vec2 across = g.points[1] - g.points[2];
    const sim::Vec2 along{std::cos(M_PI * pose.hand_angle), std::sin(M_PI * pose.hand_angle)};
    EXPECT_NEAR(across.x * along.x + across.y * along.y, 0, 1e-12);
    return std::sqrt(squared_norm(across)) / 2;
  };
  EXPECT_DOUBLE_EQ(gap(1), style_.sizes.gripper_open);
  EXPECT_DOUBLE_EQ(gap(0), style_.sizes.gripper_open);  // before step 0: open, as in the draft
  EXPECT_DOUBLE_EQ(gap(-1), style_.sizes.gripper_closed);
}

TEST_F(SceneBuilderTest, AHeldStickIsHighlightedAndDrawnOverTheArm) {
  sim::SceneState s = sim::rest_state(env_);
  const DrawList free = builder_.frame(s, view_);
  EXPECT_LT(index_of(free, "stick.1"), index_of(free, "arm.links"));
  s.sticks[0].held = true;
  const DrawList held = builder_.frame(s, view_);
  ASSERT_NE(held.find("stick.1.halo"), nullptr);
  EXPECT_EQ(held.find("stick.2.halo"), nullptr);
  EXPECT_GT(index_of(held, "stick.1"), index_of(held, "arm.links"));
  EXPECT_LT(index_of(held, "stick.1"), index_of(held, "gripper"));
  EXPECT_GT(shape<Polyline>(held, "stick.1.halo").width, shape<Polyline>(held, "stick.1").width);
}

TEST_F(SceneBuilderTest, FramesOfAMovementFollowTheEngine) {
  sim::Environment env(profile_, sim::EngineKind::analytic);
  const sim::Outcome out = env.execute(kStick1Movement, true);
  ASSERT_EQ(out.states.size(), 51u);
  const DrawList last = builder_.frame(out.states.back(), view_);
  expect_near(shape<Polyline>(last, "arm.links").points[3], out.final.hand);
  expect_near(shape<Polyline>(last, "stick.1").points[1], out.final.stick_ends[0]);
  expect_near(shape<Polyline>(last, "stick.2").points[1], out.final.stick_ends[1]);
  expect_near(shape<Circle>(last, "sphere").centre, out.final.sphere);
  // At step 12 (a sample step) the hand and far ends are the sensory values.
  const DrawList at12 = builder_.frame(out.states[13], view_);
  expect_near(shape<Polyline>(at12, "arm.links").points[3], {out.sensory[0], out.sensory[3]});
  expect_near(shape<Polyline>(at12, "stick.1").points[1], {out.sensory[9], out.sensory[12]});
}

TEST_F(SceneBuilderTest, CaptionLinesStackFromTheTopLeftCorner) {
  const DrawList d = builder_.frame(sim::rest_state(env_), view_, {"first", "second"});
  const auto& a = shape<Text>(d, "caption.0");
  const auto& b = shape<Text>(d, "caption.1");
  EXPECT_EQ(a.text, "first");
  EXPECT_GT(a.anchor.x, view_.xmin);
  EXPECT_LT(a.anchor.y, view_.ymax);
  EXPECT_LT(b.anchor.y, a.anchor.y);
  EXPECT_EQ(builder_.frame(sim::rest_state(env_), view_).find("caption.0"), nullptr);
}

TEST(GhostIndices, SpreadEvenlyOldestFirstWithoutTheFinalState) {
  EXPECT_EQ(ghost_indices(51, 6), (std::vector<int>{0, 8, 16, 25, 33, 41}));
  EXPECT_EQ(ghost_indices(51, 1), (std::vector<int>{0}));
  const std::vector<int> all = ghost_indices(51, 50);
  ASSERT_EQ(all.size(), 50u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(all[i], i);
  EXPECT_EQ(ghost_indices(51, 80).size(), 50u);  // no more ghosts than earlier states
  EXPECT_TRUE(ghost_indices(1, 5).empty());
  EXPECT_THROW(ghost_indices(51, 0), core::InputError);
}

TEST_F(SceneBuilderTest, SnapshotHasFadingGhostsPathsOfWhatMovedAndTheFinalPose) {
  const std::vector<sim::SceneState> states = movement();
  const DrawList d = builder_.snapshot(states, 6, view_);
  float previous = 0;
  for (int k : ghost_indices(51, 6)) {
    const auto& arm = shape<Polyline>(d, "ghost." + std::to_string(k) + ".arm.links");
    EXPECT_GT(arm.colour.a, previous) << "older ghosts are fainter";
    previous = arm.colour.a;
    expect_near(arm.points[3], sim::arm_pose(env_.arm, states[k].joints).hand());
  }
  EXPECT_LT(previous, 1.0f);

  const auto& hand = shape<Polyline>(d, "path.hand");
  ASSERT_EQ(hand.points.size(), states.size());
  for (std::size_t t = 0; t < states.size(); ++t) {
    expect_near(hand.points[t], sim::arm_pose(env_.arm, states[t].joints).hand());
  }
  const auto& end1 = shape<Polyline>(d, "path.stick.1");
  expect_near(end1.points.front(), {-1.174264, 0.674264}, 1e-6);
  EXPECT_EQ(d.find("path.stick.2"), nullptr) << "stick 2 never moved";
  const auto& sphere = shape<Polyline>(d, "path.sphere");
  expect_near(sphere.points.front(), {0, 1.2});
  expect_near(sphere.points.back(), states.back().sphere);

  // The final pose is opaque and on top of the ghosts and paths.
  const auto& final_arm = shape<Polyline>(d, "arm.links");
  EXPECT_EQ(final_arm.colour.a, 1.0f);
  EXPECT_GT(index_of(d, "arm.links"), index_of(d, "path.hand"));
  EXPECT_GT(index_of(d, "path.hand"), index_of(d, "ghost.41.arm.links"));
  ASSERT_NE(d.find("legend.path.stick.1"), nullptr);
  EXPECT_EQ(d.find("legend.path.stick.2"), nullptr);
}

TEST_F(SceneBuilderTest, SnapshotDrawsAStillStickOnceNotStacked) {
  const std::vector<sim::SceneState> states = movement();
  const DrawList d = builder_.snapshot(states, 50, view_);
  // Stick 2 never moves: it equals the final state and gets no ghost at all.
  EXPECT_TRUE(d.find_all("ghost.0.stick.2").empty());
  // Stick 1 lies at rest until it is grasped: one ghost for all those steps.
  int rest_ghosts = 0;
  for (const Shape* s : d.find_all("ghost.")) {
    const auto* line = std::get_if<Polyline>(&s->geometry);
    if (line && s->tag.ends_with(".stick.1") && line->points[0] == env_.sticks[0].handle) {
      ++rest_ghosts;
    }
  }
  EXPECT_EQ(rest_ghosts, 1);
}

TEST_F(SceneBuilderTest, SameInputSameDrawList) {
  const std::vector<sim::SceneState> states = movement();
  const DrawList a = builder_.snapshot(states, 8, view_, {"x"});
  const DrawList b = builder_.snapshot(states, 8, view_, {"x"});
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  for (std::size_t i = 0; i < a.shapes.size(); ++i) EXPECT_EQ(a.shapes[i].tag, b.shapes[i].tag);
}

TEST_F(SceneBuilderTest, HugeViewsGetABoundedGrid) {
  const DrawList d = builder_.frame(sim::rest_state(env_), {-1e6, 1e6, -1e6, 1e6});
  EXPECT_LE(d.find_all("grid.").size(), 402u);
  EXPECT_GE(d.find_all("grid.").size(), 100u);
}

}  // namespace
}  // namespace tooluse::render
