#include "render/font.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "render/style.h"

namespace tooluse::render {
namespace {

TEST(Utf8, DecodesAndReplacesInvalidBytes) {
  EXPECT_EQ(decode_utf8("box 9"), U"box 9");
  EXPECT_EQ(decode_utf8("a \u00b7 b"), U"a \u00b7 b");
  EXPECT_EQ(decode_utf8("\xe2\x82\xac"), U"\u20ac");
  EXPECT_EQ(decode_utf8("x\xffy"), U"x\uFFFDy");
  EXPECT_EQ(decode_utf8("\xc3"), U"\uFFFD");  // truncated sequence
}

TEST(Font, RendersAntiAliasedDigits) {
  Font font(load_style(default_style_path()).font);
  const Glyph& eight = font.glyph(U'8', 32);
  EXPECT_GT(eight.width, 5);
  EXPECT_GT(eight.rows, 15);
  EXPECT_GT(eight.advance, 10);
  EXPECT_EQ(eight.coverage.size(), static_cast<std::size_t>(eight.width * eight.rows));
  // Full coverage inside the strokes and partial coverage on their edges.
  EXPECT_EQ(*std::max_element(eight.coverage.begin(), eight.coverage.end()), 255);
  EXPECT_TRUE(std::any_of(eight.coverage.begin(), eight.coverage.end(),
                          [](std::uint8_t c) { return c > 20 && c < 235; }));
  EXPECT_EQ(&font.glyph(U'8', 32), &eight) << "cached";
  EXPECT_GT(font.glyph(U'8', 64).rows, eight.rows);
  const Glyph& space = font.glyph(U' ', 32);
  EXPECT_EQ(space.rows, 0);
  EXPECT_GT(space.advance, 0);
  EXPECT_GT(font.ascender(32), 20);
}

TEST(Font, MissingFileIsAnError) { EXPECT_THROW(Font("/nonexistent/font.ttf"), core::InputError); }

}  // namespace
}  // namespace tooluse::render
