#include "learning/experiment/behaviour_measure.h"

#include <gtest/gtest.h>

namespace tooluse::learning {
namespace {

TEST(BehaviourMeasure, ObjectThenStickThenHand) {
  sim::FinalState f;
  f.stick_ends = {sim::Vec2{-1.174264, 0.674264}, sim::Vec2{0.962132, 0.462132}};
  f.sphere = {0, 1.2};
  EXPECT_EQ(classify_behaviour(f), Behaviour::hand);
  f.stick_ends[1].x = 0.98;  // 0.02 from 0.96
  EXPECT_EQ(classify_behaviour(f), Behaviour::stick);
  f.sphere.x = 0.02;
  EXPECT_EQ(classify_behaviour(f), Behaviour::object);
  BehaviourMeasure m;
  m.observe(f);
  f.sphere.x = 0;
  m.observe(f);
  EXPECT_EQ(m.counts()[2], 1);
  EXPECT_EQ(m.counts()[1], 1);
}

}  // namespace
}  // namespace tooluse::learning
