#include "learning/interest/progress_interest.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"

namespace tooluse::learning {
namespace {

using V = std::vector<double>;

SpaceDef square() {  // [0,3] x [0,4]: D = 5
  SpaceDef s;
  s.name = "test";
  s.size = 2;
  s.bounds = {{0, 3}, {0, 4}};
  return s;
}

TEST(ProgressInterest, ProgressMeasureByHand) {
  ProgressInterest m(square(), InterestMeasure::progress, 10, 0.1);
  Random r(1);
  // First goal: i = 0, I stays 0.
  m.update(V{0, 0}, V{3, 4}, r);
  EXPECT_EQ(m.interest(), 0);
  EXPECT_DOUBLE_EQ(m.stored_competence(0), -1.0);  // -5/5
  // Second goal (1,0), reached (1,0): c = 0. The nearest stored goal is
  // (0,0), whose outcome (3,4) is at distance sqrt(4+16) from (1,0):
  // i = |0 - (-sqrt(20)/5)|.
  m.update(V{1, 0}, V{1, 0}, r);
  const double i = std::sqrt(20.0) / 5;
  EXPECT_DOUBLE_EQ(m.interest(), i / 10);
  // Third: goal (1,0.1) nearest stored is (1,0) with outcome (1,0); reached
  // (1,0.1): c = 0, old c' = -0.1/5: i = 0.02.
  m.update(V{1, 0.1}, V{1, 0.1}, r);
  EXPECT_DOUBLE_EQ(m.interest(), i / 10 + (0.02 - i / 10) / 10);
}

TEST(ProgressInterest, DeviationMeasureUsesTheLastWindowUntilMoreThan20) {
  ProgressInterest m(square(), InterestMeasure::deviation, 4, 0.1);
  Random r(1);
  // Competences stored with the floor: reached at distance 0 -> -0.1/5.
  m.update(V{1, 1}, V{1, 1}, r);  // mu = 0 (none stored): i = 0.02
  EXPECT_DOUBLE_EQ(m.interest(), 0.02 / 4);
  EXPECT_DOUBLE_EQ(m.stored_competence(0), -0.02);
  // c = -5/5 = -1 for goal (0,0) reached (3,4); mu = mean of the last 4
  // stored (only one: -0.02): i = 0.98.
  const double before = m.interest();
  m.update(V{0, 0}, V{3, 4}, r);
  EXPECT_DOUBLE_EQ(m.interest(), before + (0.98 - before) / 4);
}

TEST(ProgressInterest, DeviationMeasureUsesThe20NearestOnceMoreThan20) {
  ProgressInterest m(square(), InterestMeasure::deviation, 1, 0.1);
  Random r(1);
  // 21 goals: 20 near (0,0) reached exactly (c = -0.02), one far reached badly.
  for (int k = 0; k < 20; ++k) m.update(V{0.01 * k, 0}, V{0.01 * k, 0}, r);
  m.update(V{3, 4}, V{0, 0}, r);  // c = -1
  EXPECT_EQ(m.stored(), 21u);
  // Goal (0,0): the 20 nearest are the near ones (mu = -0.02); reached at
  // distance 5 (c = -1): with window 1, I = i = 0.98.
  m.update(V{0, 0}, V{3, 4}, r);
  EXPECT_DOUBLE_EQ(m.interest(), 0.98);
}

TEST(ProgressInterest, LocalInterestNearestTenInTimeOrder) {
  ProgressInterest m(square(), InterestMeasure::progress, 1000, 0.1);
  Random r(1);
  EXPECT_EQ(m.local_interest(V{0, 0}), 0);  // fewer than 2
  // Goals at increasing distance from (0,0); the outcome's error falls with time.
  for (int k = 0; k < 12; ++k) {
    const double err = 0.5 * (11 - k) / 11.0;  // competence -err/5
    m.update(V{0.1 * k, 0}, V{0.1 * k, err}, r);
  }
  // The 10 nearest to (0,0) are goals 0..9; earlier 0..4, later 5..9.
  double early = 0, late = 0;
  for (int k = 0; k < 5; ++k) early += -0.5 * (11 - k) / 11.0 / 5;
  for (int k = 5; k < 10; ++k) late += -0.5 * (11 - k) / 11.0 / 5;
  EXPECT_NEAR(m.local_interest(V{0, 0}), std::abs(late / 5 - early / 5), 1e-15);
  // Around (1.1, 0) the nearest ten are goals 2..11.
  early = late = 0;
  for (int k = 2; k < 7; ++k) early += -0.5 * (11 - k) / 11.0 / 5;
  for (int k = 7; k < 12; ++k) late += -0.5 * (11 - k) / 11.0 / 5;
  EXPECT_NEAR(m.local_interest(V{1.1, 0}), std::abs(late / 5 - early / 5), 1e-15);
}

TEST(ProgressInterest, LocalInterestFallsBackToTheLastWindow) {
  ProgressInterest m(square(), InterestMeasure::progress, 3, 0.1);
  Random r(1);
  for (double err : {5.0, 4.0, 2.0, 1.0}) m.update(V{0, 0}, V{0, err}, r);
  // 4 stored (<= 10): the last 3 competences -0.8, -0.4, -0.2; earlier = first 1.
  EXPECT_NEAR(m.local_interest(V{2, 2}), std::abs((-0.4 - 0.2) / 2 - -0.8), 1e-15);
}

TEST(ProgressInterest, GoalsAreUniformInTheBounds) {
  ProgressInterest m(square(), InterestMeasure::progress, 10, 0.1);
  Random r(2), same(2);
  V g;
  m.sample_goal(r, g);
  EXPECT_EQ(g[0], same.uniform(0, 3));
  EXPECT_EQ(g[1], same.uniform(0, 4));
}

TEST(ProgressInterest, MeasureNames) {
  EXPECT_EQ(parse_interest_measure("deviation"), InterestMeasure::deviation);
  try {
    parse_interest_measure("curiosity");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("progress, deviation"), std::string::npos);
  }
}

TEST(ProgressInterest, DeviationMeasureStoresTheFlooredCompetence) {
  SpaceDef s = square();
  ProgressInterest floored(s, InterestMeasure::deviation, 10, 0.1);
  ProgressInterest plain(s, InterestMeasure::deviation, 10, 0.0);
  const double d = s.diagonal();
  EXPECT_DOUBLE_EQ(floored.competence(V{0, 0}, V{0.03, 0.04}), -0.1 / d);
  EXPECT_DOUBLE_EQ(plain.competence(V{0, 0}, V{0.03, 0.04}), -0.05 / d);
  // The progress measure has no floor whatever the parameter.
  ProgressInterest progress(s, InterestMeasure::progress, 10, 0.1);
  EXPECT_DOUBLE_EQ(progress.competence(V{0, 0}, V{0.03, 0.04}), -0.05 / d);
}

}  // namespace
}  // namespace tooluse::learning
