#include "render/picture.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "render/style.h"
#include "sim/environment.h"

namespace tooluse::render {
namespace {

const std::vector<double> kStick1Movement = {0.553673,  0.525472,  0.075942,  0.920128,
                                             -0.269087, -0.038070, -0.377085, -0.703693,
                                             -0.730274, 0.434418,  -0.070703, -0.767364};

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

class PictureTest : public testing::Test {
 protected:
  PictureTest()
      : profile_(sim::load_profile("paper")),
        def_(profile_->environment),
        style_(load_style(default_style_path())),
        builder_(def_, style_),
        view_(View(style_.default_view, 400, 400).box()) {
    sim::Environment env(profile_, sim::EngineKind::analytic);
    states_ = env.execute(kStick1Movement, true).states;
  }
  static std::string caption_of(const DrawList& d, int line) {
    const Shape* s = d.find("caption." + std::to_string(line));
    return s ? std::get<Text>(s->geometry).text : "";
  }

  std::shared_ptr<const sim::Profile> profile_;
  const sim::EnvironmentDef& def_;
  Style style_;
  SceneBuilder builder_;
  ViewBox view_;
  std::vector<sim::SceneState> states_;
};

TEST_F(PictureTest, AFrameIsTheBuildersFrameWithItsCaption) {
  PictureSpec spec;  // the last state
  const DrawList d = picture(builder_, def_, states_, spec, view_, "head");
  EXPECT_EQ(caption_of(d, 0), "head \u00b7 step 49");
  const DrawList expected =
      builder_.frame(states_.back(), view_, {"head \u00b7 step 49", caption_of(d, 1)});
  EXPECT_EQ(d.shapes.size(), expected.shapes.size());
  spec.state = 0;
  EXPECT_EQ(caption_of(picture(builder_, def_, states_, spec, view_, "head"), 0),
            "head \u00b7 rest");
  spec.caption = false;
  EXPECT_EQ(picture(builder_, def_, states_, spec, view_, "head").find("caption.0"), nullptr);
}

TEST_F(PictureTest, ASnapshotShowsTheWholeMovement) {
  PictureSpec spec;
  spec.snapshots = 8;
  const DrawList d = picture(builder_, def_, states_, spec, view_, "head");
  EXPECT_EQ(caption_of(d, 0), "head \u00b7 steps 0-49, 8 earlier poses");
  EXPECT_FALSE(d.find_all("ghost").empty());
}

TEST_F(PictureTest, TheSceneAtRestNeedsNoMovement) {
  const std::vector<sim::SceneState> rest{sim::rest_state(def_)};
  const DrawList d = picture(builder_, def_, rest, PictureSpec{}, view_, "head");
  EXPECT_EQ(caption_of(d, 0), "head \u00b7 rest");
  PictureSpec snapshot;
  snapshot.snapshots = 2;
  EXPECT_NE(error_of([&] {
              picture(builder_, def_, rest, snapshot, view_, "head");
            }).find("needs a movement"),
            std::string::npos);
}

TEST_F(PictureTest, RequestsAreChecked) {
  EXPECT_EQ(step_state_index(0, 50, "x"), 1);
  EXPECT_EQ(step_state_index(49, 50, "x"), 50);
  EXPECT_EQ(error_of([] { step_state_index(50, 50, "--step '50'"); }),
            "--step '50': expected 'rest' or a step in 0..49");
  EXPECT_EQ(error_of([] { step_state_index(-1, 50, "step=-1"); }),
            "step=-1: expected 'rest' or a step in 0..49");
  EXPECT_NO_THROW(check_snapshots(50, 50, "x"));
  EXPECT_EQ(error_of([] { check_snapshots(0, 50, "--snapshots 0"); }),
            "--snapshots 0: expected 1..50 ghosted poses");
  PictureSpec spec;
  spec.state = 51;
  EXPECT_NE(error_of([&] { picture(builder_, def_, states_, spec, view_, "h"); }).find("0..50"),
            std::string::npos);
}

}  // namespace
}  // namespace tooluse::render
