#include "render/scene_drawing.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/error.h"
#include "sim/environment.h"
#include "sim/scene_engine.h"

namespace tooluse::render {
namespace {

// The movement of assets/examples/scenes/iros2016-magnetic.csv: stick 1
// grasped, magnetic1 caught and carried.
std::vector<double> magnetic_movement() {
  std::ifstream in(sim::assets_dir() + "/examples/scenes/iros2016-magnetic.csv");
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#' && line[0] != 'm') last = line;
  }
  std::vector<double> m;
  std::stringstream s(last);
  for (std::string v; std::getline(s, v, ',');) m.push_back(std::stod(v));
  return m;
}

struct SceneDrawingTest : testing::Test {
  std::shared_ptr<const sim::Profile> profile = sim::load_profile("iros2016");
  sim::Environment env{profile, sim::EngineKind::analytic};
  Style style = load_style(default_style_path());
  SceneDrawing drawing{profile->scene, style};
  ViewBox view = View(style.default_view, 800, 800).box();
};

// Every element is drawn; the kinds are told apart: the magnetic end and
// the object it moves share a colour the scratch ones do not have; an
// object no rule moves is hollow (an outline, no fill); distractors are discs.
TEST_F(SceneDrawingTest, TheRestFrameDrawsEveryElementKindApart) {
  const DrawList d = drawing.frame(sim::scene_rest_frame(profile->scene), view);
  for (const char* tag : {"stick.1", "stick.2", "arm.links", "arm.gripper", "object.magnetic1",
                          "object.scratch1", "object.cat", "object.static4.outline"}) {
    EXPECT_NE(d.find(tag), nullptr) << tag;
  }
  EXPECT_EQ(d.find("object.static4"), nullptr) << "static objects are hollow";
  EXPECT_EQ(d.find("object.magnetic2"), nullptr) << "a catch radius of 0: it never moves";
  EXPECT_TRUE(std::holds_alternative<Circle>(d.find("object.cat")->geometry));
  EXPECT_TRUE(std::holds_alternative<Polygon>(d.find("object.magnetic1")->geometry));
  const Rgba magnetic = drawing.kind_colour("magnetic"), scratch = drawing.kind_colour("scratch");
  EXPECT_FALSE(magnetic.r == scratch.r && magnetic.g == scratch.g && magnetic.b == scratch.b);
  const auto& fill = std::get<Polygon>(d.find("object.magnetic1")->geometry).fill;
  EXPECT_EQ(fill.r, magnetic.r);
  EXPECT_EQ(std::get<Circle>(d.find("stick.1.end")->geometry).fill.r, magnetic.r);
}

// A snapshot of the movement: the paths of what moved, with a legend, and a
// caption saying what happened.
TEST_F(SceneDrawingTest, ASnapshotShowsThePathsOfWhatMoved) {
  const sim::Outcome o = env.execute(magnetic_movement(), true);
  ASSERT_EQ(o.frames.size(), 51u);
  PictureSpec spec;
  spec.snapshots = 8;
  const DrawList d = scene_picture(drawing, o.frames, spec, view, "head");
  EXPECT_NE(d.find("path.hand"), nullptr);
  EXPECT_NE(d.find("path.stick1's end"), nullptr);
  EXPECT_NE(d.find("path.magnetic1"), nullptr);
  EXPECT_EQ(d.find("path.scratch1"), nullptr) << "it did not move";
  EXPECT_EQ(d.find("path.cat"), nullptr) << "a distractor's walk is no path";
  EXPECT_EQ(d.find_all("legend.").size(), 6u);  // three lines, their text
  const Text& caption = std::get<Text>(d.find("caption.1")->geometry);
  EXPECT_EQ(caption.text, "holding stick1 \u00b7 magnetic1 moved");
  spec.snapshots = 0;
  spec.state = 51;
  EXPECT_THROW(scene_picture(drawing, o.frames, spec, view, "head"), core::InputError);
}

}  // namespace
}  // namespace tooluse::render
