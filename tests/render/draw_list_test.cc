#include "render/draw_list.h"

#include <gtest/gtest.h>

namespace tooluse::render {
namespace {

TEST(DrawList, FindsShapesByTagAndPrefix) {
  DrawList d;
  d.add("box.1", Circle{{0, 0}, 1, {}});
  d.add("box.1.outline", Circle{{1, 0}, 1, {}});
  d.add("box.10", Circle{{2, 0}, 1, {}});
  d.add("sphere", Circle{{3, 0}, 1, {}});
  ASSERT_NE(d.find("box.10"), nullptr);
  EXPECT_EQ(std::get<Circle>(d.find("box.10")->geometry).centre.x, 2);
  EXPECT_EQ(d.find("box.2"), nullptr);
  EXPECT_EQ(d.find_all("box.1").size(), 3u);  // a prefix: box.1, box.1.outline, box.10
  EXPECT_EQ(d.find_all("sphere").size(), 1u);
  EXPECT_TRUE(d.find_all("ghost").empty());
}

TEST(Rgba, FadedScalesOnlyAlpha) {
  const Rgba c{0.2f, 0.4f, 0.6f, 0.8f};
  const Rgba f = c.faded(0.5f);
  EXPECT_EQ(f, (Rgba{0.2f, 0.4f, 0.6f, 0.4f}));
}

}  // namespace
}  // namespace tooluse::render
