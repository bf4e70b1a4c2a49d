#include "sim/sensory.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim/profile.h"

namespace tooluse::sim {
namespace {

TEST(SensoryLayout, TwentyFiveDimsInFiveNamedSpaces) {
  auto p = load_profile("paper");
  SensoryLayout layout(p->environment);
  EXPECT_EQ(layout.dims(), 25);
  struct Expected {
    const char* name;
    int offset, size;
  };
  for (Expected e : {Expected{"hand", 0, 9}, Expected{"stick1", 9, 6}, Expected{"stick2", 15, 6},
                     Expected{"object", 21, 2}, Expected{"boxes", 23, 2}}) {
    EXPECT_EQ(layout.space(e.name).offset, e.offset) << e.name;
    EXPECT_EQ(layout.space(e.name).size, e.size) << e.name;
  }
  EXPECT_EQ(layout.bounds()[0].min, -1);
  EXPECT_EQ(layout.bounds()[12].min, 0);
  EXPECT_EQ(layout.bounds()[12].max, 1.5);
  EXPECT_EQ(layout.bounds()[21].min, -2);
  EXPECT_EQ(layout.bounds()[23].max, 10);
  EXPECT_EQ(layout.bounds()[24].max, 0.3);
  EXPECT_EQ(layout.column_names()[0], "hand_x_12");
  EXPECT_EQ(layout.column_names()[24], "box_distance");
  EXPECT_THROW(layout.space("tool"), core::InputError);
}

TEST(SensoryLayout, ColumnOfAChannelAtASampleStep) {
  for (const char* profile : {"paper", "cogsci2016"}) {
    auto p = load_profile(profile);
    SensoryLayout layout(p->environment);
    const std::pair<Channel, const char*> channels[] = {
        {Channel::hand_x, "hand_x"},     {Channel::hand_y, "hand_y"},
        {Channel::gripper, "gripper"},   {Channel::stick1_x, "stick1_x"},
        {Channel::stick1_y, "stick1_y"}, {Channel::stick2_x, "stick2_x"},
        {Channel::stick2_y, "stick2_y"}};
    const auto& steps = p->environment.sensory.sample_steps;
    for (const auto& [channel, name] : channels) {
      for (int k = 0; k < static_cast<int>(steps.size()); ++k) {
        EXPECT_EQ(layout.column_names()[layout.column(channel, k)],
                  std::string(name) + "_" + std::to_string(steps[k]))
            << profile;
      }
    }
  }
}

TEST(Boxes, ClosedSquaresAndTheFirstBoxWins) {
  auto p = load_profile("paper");
  const BoxesDef& b = p->environment.boxes;
  EXPECT_EQ(box_containing(b, {0, 1.2}), 0);
  EXPECT_EQ(box_containing(b, {0.6, 0.6}), 9);
  EXPECT_EQ(box_containing(b, {0.7, 0.7}), 9) << "the edge belongs to the box";
  EXPECT_EQ(box_containing(b, {0.7001, 0.6}), 0);
  EXPECT_EQ(box_containing(b, {-1.4, 0.1}), 1);
  EXPECT_NEAR(box_distance(b, {0, 1.2}), 0.2, 1e-15) << "(0,0.9) and (0,1.4) are 0.3 and 0.2 away";
  EXPECT_NEAR(box_distance(b, {0, 1.25}), 0.15, 1e-12);
  EXPECT_EQ(box_distance(b, {0, 0}), 0.3) << "capped";
}

TEST(AssembleSensory, ChannelByChannelThenClipped) {
  auto p = load_profile("paper");
  SensoryLayout layout(p->environment);
  std::vector<StepObservation> steps(50);
  for (int t = 0; t < 50; ++t) {
    steps[t].hand = {t / 100.0, -t / 100.0};
    steps[t].gripper = t % 2 ? 1 : -1;
    steps[t].stick_ends = {Vec2{-3.0, t / 10.0}, Vec2{t / 50.0, -1.0}};
  }
  std::vector<double> s;
  assemble_sensory(p->environment, layout, steps, {0.6, 0.6}, s);
  ASSERT_EQ(s.size(), 25u);
  EXPECT_EQ(s[0], 0.12);
  EXPECT_EQ(s[1], 0.25);
  EXPECT_EQ(s[2], 0.37);
  EXPECT_EQ(s[3], -0.12);
  EXPECT_EQ(s[6], -1);
  EXPECT_EQ(s[7], 1);
  EXPECT_EQ(s[9], -1.5) << "clipped to the stick_x bound";
  EXPECT_EQ(s[12], 1.2);
  EXPECT_EQ(s[13], 1.5) << "2.5 clipped";
  EXPECT_EQ(s[15], 0.24);
  EXPECT_EQ(s[18], 0) << "clipped to the stick_y bound";
  EXPECT_EQ(s[21], 0.6);
  EXPECT_EQ(s[23], 9);
  EXPECT_NEAR(s[24], 0, 1e-15);
}

}  // namespace
}  // namespace tooluse::sim
