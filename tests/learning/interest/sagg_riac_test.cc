#include "learning/interest/sagg_riac.h"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

namespace tooluse::learning {
namespace {

using V = std::vector<double>;

SpaceDef unit(int dims) {
  SpaceDef s;
  s.name = "test";
  s.size = dims;
  s.bounds.assign(dims, sim::Interval{0, 1});
  return s;
}

TEST(SaggRiac, UniformInTheWholeBoxWhileNoLeafHasProgress) {
  SaggRiac m(unit(2));
  Random r(4), same(4);
  V g;
  m.sample_goal(r, g);
  EXPECT_EQ(g, (V{same.uniform(0, 1), same.uniform(0, 1)}));
}

TEST(SaggRiac, ALeafSplitsWhenThe101stGoalArrivesAtTheBestProgressDifference) {
  SaggRiac m(unit(2));
  Random r(9);
  // Goals with x < 0.5 are reached with improving competence; x >= 0.5 never
  // improve (reached far away). The best split separates them along dim 0.
  for (int i = 0; i < 100; ++i) {
    const double x = (i % 2) ? 0.25 + 0.002 * i : 0.75 + 0.002 * i * 0.1;
    const double err = (i % 2) ? 1.0 - 0.01 * i : 1.0;
    m.update(V{x, 0.5}, V{x + err, 0.5}, r);
  }
  EXPECT_EQ(m.nodes().size(), 1u);  // 100 goals: not yet
  m.update(V{0.3, 0.5}, V{0.3, 0.5}, r);
  ASSERT_EQ(m.nodes().size(), 3u);
  const auto& root = m.nodes()[0];
  EXPECT_EQ(root.split_dim, 0);
  EXPECT_GT(root.split_value, 0.45);  // between the two groups (random candidates)
  EXPECT_LT(root.split_value, 0.75);
  EXPECT_EQ(m.nodes()[1].goals.size() + m.nodes()[2].goals.size(), 101u);
  EXPECT_EQ(m.nodes()[1].depth, 1);
  // The children split along dim 1 next (dims cycle by depth).
  EXPECT_EQ(m.leaf_of(V{0.1, 0.9}), root.lower);
  EXPECT_EQ(m.leaf_of(V{root.split_value, 0.9}), root.greater);  // >= goes up
}

TEST(SaggRiac, ProgressOfTheLast50HalfAgainstHalf) {
  SaggRiac m(unit(1));
  Random r(1);
  std::vector<std::uint32_t> ids;
  for (int i = 0; i < 60; ++i) {
    m.update(V{0.5}, V{0.5 + (i < 35 ? 0.3 : 0.0)}, r);
    ids.push_back(i);
  }
  // The last 50 are goals 10..59: the older 25 (10..34) at exp(-3), the newer at 1.
  EXPECT_DOUBLE_EQ(m.progress(ids), 1 - std::exp(-3.0));
  EXPECT_EQ(m.progress({0}), 0);
}

TEST(SaggRiac, SamplesLeavesByProgressTimesVolume) {
  SaggRiac m(unit(1));
  Random r(3);
  // 101 goals: the lower part of [0,1] improves, the upper does not.
  for (int i = 0; i < 101; ++i) {
    const bool low = i % 2;
    const double x = low ? 0.1 + 0.001 * i : 0.9 - 0.001 * i;
    m.update(V{x}, V{x + (low ? 1.0 - 0.0099 * i : 0.5)}, r);
  }
  ASSERT_EQ(m.nodes().size(), 3u);
  const double split = m.nodes()[0].split_value;
  int below = 0;
  V g;
  for (int i = 0; i < 4000; ++i) {
    m.sample_goal(r, g);
    below += g[0] < split;
  }
  // Weights exp(v / (0.2 max v)): the best leaf e^5 against e^(small).
  const auto& lo = m.nodes()[m.nodes()[0].lower];
  const auto& hi = m.nodes()[m.nodes()[0].greater];
  const double vl = lo.progress * m.volume(lo), vh = hi.progress * m.volume(hi);
  const double mx = std::max(vl, vh);
  const double p = std::exp(vl / (0.2 * mx)) / (std::exp(vl / (0.2 * mx)) + std::exp(vh / (0.2 * mx)));
  EXPECT_NEAR(below / 4000.0, p, 0.03);
  EXPECT_GT(p, 0.9);
}

TEST(SaggRiac, SaveLoadKeepsTheTree) {
  SaggRiac a(unit(2)), b(unit(2));
  Random r(5);
  for (int i = 0; i < 250; ++i) {
    V g{r.uniform01(), r.uniform01()}, s{r.uniform01(), r.uniform01()};
    a.update(g, s, r);
    b.replay(g, s);
  }
  std::stringstream buf;
  a.save(buf);
  b.load(buf);
  ASSERT_EQ(a.nodes().size(), b.nodes().size());
  for (std::size_t i = 0; i < a.nodes().size(); ++i) {
    EXPECT_EQ(a.nodes()[i].goals, b.nodes()[i].goals);
    EXPECT_EQ(a.nodes()[i].split_value, b.nodes()[i].split_value);
  }
  Random r1(8), r2(8);
  V g1, g2;
  a.sample_goal(r1, g1);
  b.sample_goal(r2, g2);
  EXPECT_EQ(g1, g2);
}

}  // namespace
}  // namespace tooluse::learning
