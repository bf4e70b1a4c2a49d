#include "learning/exploration_measure.h"

#include <gtest/gtest.h>

#include "sim/profile.h"

namespace tooluse::learning {
namespace {

TEST(ExplorationMeasure, CellsAreTruncatedAndClipped) {
  EXPECT_EQ(ExplorationMeasure::cell(-2.0), 0);
  EXPECT_EQ(ExplorationMeasure::cell(0.0), 50);
  EXPECT_EQ(ExplorationMeasure::cell(0.039), 50);
  EXPECT_EQ(ExplorationMeasure::cell(2.0), 99);  // clipped to the grid
  EXPECT_EQ(ExplorationMeasure::cell(-5.0), 0);
}

TEST(ExplorationMeasure, CountsDistinctCellsAndBoxesOneToTen) {
  auto profile = sim::load_profile("paper");
  ExplorationMeasure m(profile->environment);
  sim::FinalState f;
  f.hand = {0, 1};
  f.stick_ends = {sim::Vec2{-1.17, 0.67}, sim::Vec2{0.96, 0.46}};
  f.sphere = {0, 1.2};
  m.observe(f);
  m.observe(f);
  EXPECT_EQ(m.cells(0), 1);
  EXPECT_EQ(m.cells(4), 0);  // "no box" is not a cell
  f.hand = {0.01, 1.0};  // same cell
  f.sphere = {5, 5};     // clipped to the bounds [-2,2]
  f.box = 10;
  m.observe(f);
  EXPECT_EQ(m.cells(0), 1);
  EXPECT_EQ(m.cells(3), 2);
  EXPECT_EQ(m.cells(4), 1);
  f.hand = {3, 3};  // clipped to the hand bounds [-1,1]: cell (75, 75)
  m.observe(f);
  EXPECT_EQ(m.cells(0), 2);
  EXPECT_EQ(m.total(0), 10000);
  EXPECT_EQ(m.total(4), 10);
}

}  // namespace
}  // namespace tooluse::learning
