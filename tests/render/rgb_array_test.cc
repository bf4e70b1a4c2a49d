#include "render/rgb_array.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace tooluse::render {
namespace {

// A 3 x 2 image whose pixel (x, y) (y from the top) is (x, y, 10x + y), alpha 7.
Image numbered(bool bottom_up) {
  Image image{3, 2, bottom_up, std::vector<std::uint8_t>(3 * 2 * 4)};
  for (int y = 0; y < 2; ++y) {
    const int stored = bottom_up ? 1 - y : y;
    for (int x = 0; x < 3; ++x) {
      std::uint8_t* p = image.rgba.data() + (stored * 3 + x) * 4;
      p[0] = x;
      p[1] = y;
      p[2] = 10 * x + y;
      p[3] = 7;
    }
  }
  return image;
}

TEST(RgbArray, RowsFromTheTopWithoutAlphaWhateverTheStorageOrder) {
  for (bool bottom_up : {false, true}) {
    std::vector<std::uint8_t> out(3 * 2 * 3);
    copy_rgb_top_down(numbered(bottom_up), out);
    for (int y = 0; y < 2; ++y) {
      for (int x = 0; x < 3; ++x) {
        const std::uint8_t* p = out.data() + (y * 3 + x) * 3;
        EXPECT_EQ(p[0], x);
        EXPECT_EQ(p[1], y);
        EXPECT_EQ(p[2], 10 * x + y) << bottom_up;
      }
    }
  }
}

TEST(RgbArray, TheBufferMustFitExactly) {
  std::vector<std::uint8_t> small(17);
  EXPECT_THROW(copy_rgb_top_down(numbered(true), small), std::invalid_argument);
}

}  // namespace
}  // namespace tooluse::render
