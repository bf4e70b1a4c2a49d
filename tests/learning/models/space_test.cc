#include "learning/models/space.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim/profile.h"

namespace tooluse::learning {
namespace {

TEST(Space, NamedSpacesAndRunsOfAdjacentOnes) {
  auto profile = sim::load_profile("cogsci2016");
  const sim::SensoryLayout layout(profile->environment);
  const SpaceDef hand = sensory_space(layout, "hand");
  EXPECT_EQ(hand.offset, 0);
  EXPECT_EQ(hand.size, 9);
  // The authors' flat goal space: columns 1-15.
  const SpaceDef flat = sensory_space(layout, "hand+stick1");
  EXPECT_EQ(flat.offset, 0);
  EXPECT_EQ(flat.size, 15);
  ASSERT_EQ(flat.bounds.size(), 15u);
  EXPECT_EQ(flat.bounds[14].min, 0.0);  // stick 1's far end y
  EXPECT_EQ(flat.bounds[14].max, 1.5);
  const SpaceDef tail = sensory_space(layout, "object+boxes");
  EXPECT_EQ(tail.offset, 21);
  EXPECT_EQ(tail.size, 4);
  EXPECT_EQ(sensory_space(layout, "sensory").size, 25);
}

TEST(Space, RunsMustAdjoinInOrderAndNameKnownSpaces) {
  auto profile = sim::load_profile("cogsci2016");
  const sim::SensoryLayout layout(profile->environment);
  try {
    sensory_space(layout, "hand+stick2");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "space 'hand+stick2': 'stick2' does not follow the spaces before it in the "
                 "sensory vector");
  }
  EXPECT_THROW(sensory_space(layout, "stick1+hand"), core::InputError);
  EXPECT_THROW(sensory_space(layout, "hand+"), core::InputError);
  EXPECT_THROW(sensory_space(layout, "hand+tool"), core::InputError);
}

}  // namespace
}  // namespace tooluse::learning
