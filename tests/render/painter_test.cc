#include "render/painter.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "render/png_reader.h"
#include "render/png_writer.h"
#include "render/scene_builder.h"
#include "sim/environment.h"

namespace tooluse::render {
namespace {

using Pixel = std::array<std::uint8_t, 3>;

Pixel bytes(const Rgba& c) {
  auto b = [](float v) { return static_cast<std::uint8_t>(std::lround(v * 255)); };
  return {b(c.r), b(c.g), b(c.b)};
}

int difference(const Pixel& a, const Pixel& b) {
  int d = 0;
  for (int i = 0; i < 3; ++i) d = std::max(d, std::abs(int(a[i]) - int(b[i])));
  return d;
}

// docs/model.md §8, paper profile: stick 1 grasped and the sphere moved.
const std::vector<double> kStick1Movement = {0.553673,  0.525472,  0.075942,  0.920128,
                                             -0.269087, -0.038070, -0.377085, -0.703693,
                                             -0.730274, 0.434418,  -0.070703, -0.767364};

class PainterTest : public testing::Test {
 protected:
  PainterTest()
      : profile_(sim::load_profile("paper")),
        env_(profile_->environment),
        style_(load_style(default_style_path())),
        view_(style_.default_view, 800, 800),
        builder_(env_, style_) {}

  static Painter& painter(const Style& style) {
    // One painter (and one GL context) for the whole test binary, as in the CLI.
    static Painter p(process_context(), style);
    return p;
  }
  Pixel at(const Image& im, sim::Vec2 w) const {
    const PixelPoint p = view_.to_pixel(w);
    return im.at(static_cast<int>(p.x), static_cast<int>(p.y));
  }

  std::shared_ptr<const sim::Profile> profile_;
  const sim::EnvironmentDef& env_;
  Style style_;
  View view_;
  SceneBuilder builder_;
};

TEST_F(PainterTest, RestSceneReadBackWithLibpng) {
  const Image painted =
      painter(style_).paint(builder_.frame(sim::rest_state(env_), view_.box()), view_);
  const auto path = std::filesystem::path(testing::TempDir()) /
                    ("painter_rest_" + std::to_string(::getpid()) + ".png");
  save_png(painted, path);
  const Image im = read_png(path);
  std::filesystem::remove(path);  // nothing left behind in the temp folder
  ASSERT_EQ(im.width, 800);
  ASSERT_EQ(im.height, 800);

  EXPECT_LE(difference(at(im, env_.sphere.rest), bytes(style_.colours.sphere)), 2);
  // A box colour on each box outline: a quarter along its bottom edge (the
  // middle of box 8's is under the arm).
  const double h = env_.boxes.side / 2;
  for (std::size_t i = 0; i < env_.boxes.centres.size(); ++i) {
    const sim::Vec2 c = env_.boxes.centres[i];
    EXPECT_LE(difference(at(im, {c.x - h / 2, c.y - h}), bytes(style_.colours.box_outline)), 2)
        << "box " << i + 1;
    // Inside, away from the label: the box's fill.
    EXPECT_LE(difference(at(im, {c.x + h / 2, c.y - h / 2}), bytes(style_.colours.box_fill)), 2)
        << "box " << i + 1;
  }
  // The background far from everything (and off the grid lines).
  for (const sim::Vec2 w : {sim::Vec2{1.3, -0.8}, sim::Vec2{-1.2, -0.3}, sim::Vec2{0.3, 1.85}}) {
    EXPECT_EQ(at(im, w), bytes(style_.colours.background)) << w.x << "," << w.y;
  }
  // The sticks in their colours, the arm in the link colour.
  EXPECT_LE(difference(at(im, {-0.9, 0.4}), bytes(style_.colours.stick1)), 2);
  EXPECT_LE(difference(at(im, {0.85, 0.35}), bytes(style_.colours.stick2)), 2);
  EXPECT_LE(difference(at(im, {0, 0.65}), bytes(style_.colours.link)), 2);
}

TEST_F(PainterTest, EdgesAreAntiAliased) {
  const Image im = painter(style_).paint(builder_.frame(sim::rest_state(env_), view_.box()), view_);
  // Across the sphere's edge along its middle row: intermediate shades
  // between the outline and the background.
  const PixelPoint c = view_.to_pixel(env_.sphere.rest);
  const int y = static_cast<int>(c.y);
  const double r_px =
      (env_.box2d.sphere_radius + style_.sizes.sphere_outline) * view_.pixels_per_unit();
  int intermediate = 0;
  for (int x = static_cast<int>(c.x + r_px) - 2; x <= static_cast<int>(c.x + r_px) + 2; ++x) {
    const Pixel p = im.at(x, y);
    if (difference(p, bytes(style_.colours.background)) > 10 &&
        difference(p, bytes(style_.colours.sphere_outline)) > 10) {
      ++intermediate;
    }
  }
  EXPECT_GE(intermediate, 1);
}

TEST_F(PainterTest, AGraspingMovementsLastFrameDiffersWhereTheStickMoved) {
  sim::Environment env(profile_, sim::EngineKind::analytic);
  const sim::Outcome out = env.execute(kStick1Movement, true);
  ASSERT_TRUE(out.states.back().sticks[0].handle.x != env_.sticks[0].handle.x);
  Painter& p = painter(style_);
  const Image rest = p.paint(builder_.frame(out.states.front(), view_.box()), view_);
  const Image last = p.paint(builder_.frame(out.states.back(), view_.box()), view_);
  const sim::Vec2 rest_middle = 0.5 * (env_.sticks[0].handle + env_.sticks[0].far_end());
  const sim::StickState& s = out.states.back().sticks[0];
  const sim::Vec2 end = sim::far_end(s.handle, s.angle, env_.sticks[0].length);
  const sim::Vec2 last_middle = 0.5 * (s.handle + end);
  const Pixel blue = bytes(style_.colours.stick1);
  EXPECT_LE(difference(at(rest, rest_middle), blue), 2);
  EXPECT_GT(difference(at(last, rest_middle), blue), 60) << "the stick has left its rest place";
  EXPECT_LE(difference(at(last, last_middle), blue), 2) << "and lies where the hand took it";
  EXPECT_GT(difference(at(rest, last_middle), blue), 60);
  // The sphere moved too.
  EXPECT_LE(difference(at(last, out.final.sphere), bytes(style_.colours.sphere)), 2);
  EXPECT_GT(difference(at(last, env_.sphere.rest), bytes(style_.colours.sphere)), 60);
}

TEST_F(PainterTest, SameListSamePixels) {
  const DrawList list = builder_.frame(sim::rest_state(env_), view_.box(), {"caption \u00b7 42"});
  const Image a = painter(style_).paint(list, view_);
  const Image b = painter(style_).paint(list, view_);
  EXPECT_EQ(a.rgba, b.rgba);
  EXPECT_TRUE(a.bottom_up);
}

TEST_F(PainterTest, TranslucentStrokesAreBlendedOncePerPixel) {
  // A half-transparent black line turning twice: where segments and round
  // joins overlap it must not be darker than along a segment.
  DrawList d;
  d.background = {1, 1, 1, 1};
  d.add("line", Polyline{{{-1, 0}, {1, 0}, {0, 1}, {0, -1}}, 0.1, {0, 0, 0, 0.5f}, false, true});
  const View v({-2, 2, -2, 2}, 200, 200);
  const Image im = painter(style_).paint(d, v);
  auto px = [&](sim::Vec2 w) {
    const PixelPoint p = v.to_pixel(w);
    return im.at(static_cast<int>(p.x), static_cast<int>(p.y));
  };
  const Pixel along = px({-0.5, 0.0});
  EXPECT_NEAR(along[0], 128, 3);
  EXPECT_EQ(px({1, 0}), along);      // a join
  EXPECT_EQ(px({0, 0.002}), along);  // where the line crosses itself
  EXPECT_EQ(px({0, -0.5}), along);
  EXPECT_EQ(px({-1.5, 1.5}), (Pixel{255, 255, 255}));
}

TEST_F(PainterTest, ConcavePolygonsFillOnlyTheirInside) {
  DrawList d;
  d.background = {1, 1, 1, 1};
  // An L: the notch at the top right stays background.
  d.add("l", Polygon{{{-1, -1}, {1, -1}, {1, 0}, {0, 0}, {0, 1}, {-1, 1}}, {0, 0, 1, 1}});
  const View v({-2, 2, -2, 2}, 200, 200);
  const Image im = painter(style_).paint(d, v);
  auto px = [&](sim::Vec2 w) {
    const PixelPoint p = v.to_pixel(w);
    return im.at(static_cast<int>(p.x), static_cast<int>(p.y));
  };
  EXPECT_EQ(px({-0.5, 0.5}), (Pixel{0, 0, 255}));
  EXPECT_EQ(px({0.5, -0.5}), (Pixel{0, 0, 255}));
  EXPECT_EQ(px({0.5, 0.5}), (Pixel{255, 255, 255}));
  EXPECT_EQ(px({1.5, 1.5}), (Pixel{255, 255, 255}));
}

TEST_F(PainterTest, TextIsDrawnWhereItIsAnchored) {
  DrawList d;
  d.background = {1, 1, 1, 1};
  d.add("t", Text{{0, 0}, "88", 0.5, {0, 0, 0, 1}, HAlign::centre, VAlign::middle});
  const View v({-1, 1, -1, 1}, 200, 200);
  const Image im = painter(style_).paint(d, v);
  int dark_left = 0, dark_right = 0, dark_far = 0;
  for (int y = 0; y < 200; ++y) {
    for (int x = 0; x < 200; ++x) {
      if (im.at(x, y)[0] > 128) continue;
      const bool near = std::abs(y - 100) < 30;
      if (near && x >= 60 && x < 100) ++dark_left;
      if (near && x >= 100 && x < 140) ++dark_right;
      if (!near || x < 50 || x >= 150) ++dark_far;
    }
  }
  EXPECT_GT(dark_left, 100);  // both glyphs, centred about the anchor
  EXPECT_GT(dark_right, 100);
  EXPECT_EQ(dark_far, 0);
}

TEST_F(PainterTest, SizesChangeBetweenCalls) {
  const DrawList list = builder_.frame(sim::rest_state(env_), view_.box());
  const Image small = painter(style_).paint(list, View(style_.default_view, 64, 48));
  EXPECT_EQ(small.width, 64);
  EXPECT_EQ(small.height, 48);
  EXPECT_EQ(small.rgba.size(), 64u * 48u * 4u);
  const Image big = painter(style_).paint(list, view_);
  EXPECT_EQ(big.width, 800);
}

TEST_F(PainterTest, WithoutAntiAliasingEdgesAreHard) {
  Style hard = style_;
  hard.antialias = 0;
  Painter p(process_context(), hard);
  const Image im = p.paint(builder_.frame(sim::rest_state(env_), view_.box()), view_);
  // Every pixel across the sphere's edge is the outline or the background.
  const PixelPoint c = view_.to_pixel(env_.sphere.rest);
  const double r_px =
      (env_.box2d.sphere_radius + style_.sizes.sphere_outline) * view_.pixels_per_unit();
  for (int x = static_cast<int>(c.x + r_px) - 2; x <= static_cast<int>(c.x + r_px) + 2; ++x) {
    const Pixel px = im.at(x, static_cast<int>(c.y));
    EXPECT_TRUE(px == bytes(style_.colours.background) ||
                px == bytes(style_.colours.sphere_outline))
        << x;
  }
}

}  // namespace
}  // namespace tooluse::render
