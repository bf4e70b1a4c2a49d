#include "render/view.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace tooluse::render {
namespace {

TEST(View, CornersMapExactlyWhenAspectsMatch) {
  const View v({-2, 2, -1, 2}, 800, 600);  // 4 x 3 units at 200 px per unit
  EXPECT_EQ(v.to_pixel({-2, 2}).x, 0);
  EXPECT_EQ(v.to_pixel({-2, 2}).y, 0);
  EXPECT_EQ(v.to_pixel({2, -1}).x, 800);
  EXPECT_EQ(v.to_pixel({2, -1}).y, 600);
  EXPECT_EQ(v.to_pixel({2, 2}).x, 800);
  EXPECT_EQ(v.to_pixel({2, 2}).y, 0);
  EXPECT_EQ(v.to_pixel({-2, -1}).x, 0);
  EXPECT_EQ(v.to_pixel({-2, -1}).y, 600);
  EXPECT_DOUBLE_EQ(v.pixels_per_unit(), 200);
}

TEST(View, EffectiveCornersMapExactlyForAnyRequest) {
  // The style's default view on the default image: the requested numbers
  // are not binary fractions and the aspects differ.
  const View v({-1.62, 1.62, -1.02, 1.72}, 800, 800);
  const ViewBox& b = v.box();
  EXPECT_EQ(b.xmin, -1.62);  // the wider side is kept bit for bit
  EXPECT_EQ(b.xmax, 1.62);
  EXPECT_EQ(v.to_pixel({b.xmin, b.ymax}).x, 0);
  EXPECT_EQ(v.to_pixel({b.xmin, b.ymax}).y, 0);
  EXPECT_EQ(v.to_pixel({b.xmax, b.ymin}).x, 800);
  EXPECT_EQ(v.to_pixel({b.xmax, b.ymin}).y, 800);
  EXPECT_NEAR(b.ymax - b.ymin, 3.24, 1e-12);
  EXPECT_NEAR((b.ymax + b.ymin) / 2, 0.35, 1e-12);
}

TEST(View, SquareViewOnSquareImage) {
  const View v({-2, 2, -1, 3}, 800, 800);
  EXPECT_EQ(v.to_pixel({-2, 3}).x, 0);
  EXPECT_EQ(v.to_pixel({-2, 3}).y, 0);
  EXPECT_EQ(v.to_pixel({2, -1}).x, 800);
  EXPECT_EQ(v.to_pixel({2, -1}).y, 800);
  // The centre of the view is the centre of the image; +y is up in the
  // world and down in the image.
  EXPECT_DOUBLE_EQ(v.to_pixel({0, 1}).x, 400);
  EXPECT_DOUBLE_EQ(v.to_pixel({0, 1}).y, 400);
  EXPECT_LT(v.to_pixel({0, 2}).y, v.to_pixel({0, 1}).y);
}

TEST(View, GrowsTheShortSideAboutTheCentreToKeepDiscsRound) {
  const View v({-1, 1, 0, 1}, 400, 400);  // 2 x 1 asked for a square image
  EXPECT_EQ(v.box().xmin, -1);
  EXPECT_EQ(v.box().xmax, 1);
  EXPECT_DOUBLE_EQ(v.box().ymin, -0.5);
  EXPECT_DOUBLE_EQ(v.box().ymax, 1.5);
  EXPECT_DOUBLE_EQ(v.pixels_per_unit(), 200);
  // The effective corners map exactly.
  EXPECT_EQ(v.to_pixel({v.box().xmin, v.box().ymax}).x, 0);
  EXPECT_EQ(v.to_pixel({v.box().xmin, v.box().ymax}).y, 0);
  EXPECT_EQ(v.to_pixel({v.box().xmax, v.box().ymin}).x, 400);
  EXPECT_EQ(v.to_pixel({v.box().xmax, v.box().ymin}).y, 400);
  // Equal world lengths are equal pixel lengths along both axes.
  const PixelPoint o = v.to_pixel({0, 0});
  EXPECT_DOUBLE_EQ(v.to_pixel({0.5, 0}).x - o.x, o.y - v.to_pixel({0, 0.5}).y);
}

TEST(View, ToWorldInvertsToPixel) {
  const View v({-1.62, 1.62, -1.02, 1.72}, 800, 600);
  for (const sim::Vec2 w : {sim::Vec2{0, 0}, sim::Vec2{1.1, 1.1}, sim::Vec2{-1.4, 0}}) {
    const sim::Vec2 back = v.to_world(v.to_pixel(w));
    EXPECT_NEAR(back.x, w.x, 1e-12);
    EXPECT_NEAR(back.y, w.y, 1e-12);
  }
}

TEST(View, RejectsInvertedEmptyOrNonFiniteBoxes) {
  EXPECT_THROW(View({1, -1, 0, 1}, 100, 100), core::InputError);
  EXPECT_THROW(View({-1, 1, 1, 0}, 100, 100), core::InputError);
  EXPECT_THROW(View({0, 0, 0, 1}, 100, 100), core::InputError);
  EXPECT_THROW(View({-1, 1, 0, std::nan("")}, 100, 100), core::InputError);
  try {
    View({1, -1, 0, 1}, 100, 100);
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inverted"), std::string::npos) << e.what();
  }
}

TEST(View, RejectsViewsTooSmallTooLargeOrTooFarForSinglePrecision) {
  for (const ViewBox& b : {ViewBox{0, 1e-300, 0, 1e-300}, ViewBox{0, 1e-4, 0, 1},
                           ViewBox{-1e7, 1e7, 0, 1}, ViewBox{1e7, 1e7 + 1, 0, 1}}) {
    try {
      validate_view_box(b, "view");
      ADD_FAILURE() << b.xmin << " " << b.xmax;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("each side must be in 0.001..1e+06 scene units"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_NO_THROW(validate_view_box({0, 1e-3, 0, 1e-3}, "view"));
  EXPECT_NO_THROW(validate_view_box({-5e5, 5e5, -5e5, 5e5}, "view"));
}

TEST(View, RejectsZeroAndHugeSizes) {
  EXPECT_THROW(View({-1, 1, -1, 1}, 0, 800), core::InputError);
  EXPECT_THROW(View({-1, 1, -1, 1}, 800, kMinImageSide - 1), core::InputError);
  EXPECT_THROW(View({-1, 1, -1, 1}, kMaxImageSide + 1, 800), core::InputError);
  EXPECT_NO_THROW(View({-1, 1, -1, 1}, kMinImageSide, kMaxImageSide));
}

}  // namespace
}  // namespace tooluse::render
