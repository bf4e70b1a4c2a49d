#include "learning/experiment/exploration_measure.h"

#include <gtest/gtest.h>

#include "learning/models/random.h"
#include "sim/environment.h"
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
  const sim::SensoryLayout layout(profile->environment);
  const std::vector<double> s(layout.dims(), 0.0);  // not read: step 49 is the final state
  ExplorationMeasure m(profile->environment, layout, {49});
  sim::FinalState f;
  f.hand = {0, 1};
  f.stick_ends = {sim::Vec2{-1.17, 0.67}, sim::Vec2{0.96, 0.46}};
  f.sphere = {0, 1.2};
  m.observe(f, s);
  m.observe(f, s);
  EXPECT_EQ(m.cells(0), 1);
  EXPECT_EQ(m.cells(4), 0);  // "no box" is not a cell
  f.hand = {0.01, 1.0};      // same cell
  f.sphere = {5, 5};         // clipped to the bounds [-2,2]
  f.box = 10;
  m.observe(f, s);
  EXPECT_EQ(m.cells(0), 1);
  EXPECT_EQ(m.cells(3), 2);
  EXPECT_EQ(m.cells(4), 1);
  f.hand = {3, 3};  // clipped to the hand bounds [-1,1]: cell (75, 75)
  m.observe(f, s);
  EXPECT_EQ(m.cells(0), 2);
  EXPECT_EQ(m.total(0), 10000);
  EXPECT_EQ(m.total(4), 10);
}

// `paper`: the hand and stick grids count the positions at every sample
// step (12, 25, 37), read from the sensory vector; the object its final one.
TEST(ExplorationMeasure, SampleStepsAreReadFromTheSensoryVector) {
  auto profile = sim::load_profile("paper");
  const sim::SensoryLayout layout(profile->environment);
  ExplorationMeasure m(profile->environment, layout, {12, 25, 37});
  std::vector<double> s(layout.dims(), 0.0);
  for (int k = 0; k < 3; ++k) {
    s[layout.column(sim::Channel::hand_x, k)] = 0.1 * k;  // three cells 2.5 apart
    s[layout.column(sim::Channel::hand_y, k)] = 0.5;
    s[layout.column(sim::Channel::stick1_x, k)] = -1.17;  // at rest: one cell
    s[layout.column(sim::Channel::stick1_y, k)] = 0.67;
    s[layout.column(sim::Channel::stick2_x, k)] = 0.96;
    s[layout.column(sim::Channel::stick2_y, k)] = 0.46 + 0.5 * (k == 2);
  }
  sim::FinalState f;  // the final hand and stick positions are not counted
  f.hand = {-0.9, -0.9};
  f.sphere = {0, 1.2};
  m.observe(f, s);
  EXPECT_EQ(m.cells(0), 3);
  EXPECT_EQ(m.cells(1), 1);
  EXPECT_EQ(m.cells(2), 2);
  EXPECT_EQ(m.cells(3), 1);
  // Whereas counting step 49 reads the final state only.
  ExplorationMeasure last(profile->environment, layout, {49});
  last.observe(f, s);
  EXPECT_EQ(last.cells(0), 1);
}

// On `cogsci2016` step 49 is both the last sample step and the final state:
// its sensory columns are the final positions once clipped, so counting it
// from the final state (the measure as first specified) is the same.
TEST(ExplorationMeasure, LastSampleStepEqualsTheFinalPosition) {
  sim::Environment env(sim::load_profile("cogsci2016"), sim::EngineKind::analytic);
  const auto& e = env.profile().environment;
  const auto& layout = env.layout();
  ExplorationMeasure last(e, layout, {49});
  ExplorationMeasure all(e, layout, {15, 32, 49});
  Random r(8);
  std::vector<double> m;
  for (int i = 0; i < 3000; ++i) {
    r.uniform_in(std::vector<sim::Interval>(env.motor_dims(), {-1, 1}), m);
    const sim::Outcome o = env.execute(m);
    using sim::Channel;
    EXPECT_EQ(o.sensory[layout.column(Channel::hand_x, 2)], e.sensory.hand.clip(o.final.hand.x));
    EXPECT_EQ(o.sensory[layout.column(Channel::hand_y, 2)], e.sensory.hand.clip(o.final.hand.y));
    EXPECT_EQ(o.sensory[layout.column(Channel::stick1_x, 2)],
              e.sensory.stick_x.clip(o.final.stick_ends[0].x));
    EXPECT_EQ(o.sensory[layout.column(Channel::stick1_y, 2)],
              e.sensory.stick_y.clip(o.final.stick_ends[0].y));
    EXPECT_EQ(o.sensory[layout.column(Channel::stick2_x, 2)],
              e.sensory.stick_x.clip(o.final.stick_ends[1].x));
    EXPECT_EQ(o.sensory[layout.column(Channel::stick2_y, 2)],
              e.sensory.stick_y.clip(o.final.stick_ends[1].y));
    last.observe(o.final, o.sensory);
    all.observe(o.final, o.sensory);
  }
  // The earlier samples add cells in every space but the object's.
  for (int s = 0; s < 3; ++s) EXPECT_GT(all.cells(s), last.cells(s)) << s;
  EXPECT_EQ(all.cells(3), last.cells(3));
}

}  // namespace
}  // namespace tooluse::learning
