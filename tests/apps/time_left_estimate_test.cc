#include "apps/time_left_estimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace tooluse::apps {
namespace {

// The seconds of iterations n0..n1 at a cost of a + b sqrt(n) each.
double integral(double a, double b, double n0, double n1) {
  return a * (n1 - n0) + 2.0 / 3.0 * b * (std::pow(n1, 1.5) - std::pow(n0, 1.5));
}

// Progress reports every `step` iterations from `from` to `to`, as a run
// makes them, with their exact times under that cost.
TimeLeftEstimate measured(double a, double b, std::int64_t from, std::int64_t to,
                          std::int64_t step) {
  TimeLeftEstimate e;
  for (std::int64_t n = from; n < to; n += step) {
    const std::int64_t next = std::min(n + step, to);
    e.add(n, next, integral(a, b, double(n), double(next)));
  }
  return e;
}

TEST(TimeLeftEstimate, RecoversACostThatGrowsAsTheSquareRoot) {
  const double a = 6e-6, b = 2e-8;
  const TimeLeftEstimate e = measured(a, b, 256, 200'000, 5'000);
  const auto left = e.seconds(200'000, 1'000'100);
  ASSERT_TRUE(left);
  EXPECT_NEAR(*left, integral(a, b, 200'000, 1'000'100), 1e-9 * *left);
  EXPECT_NEAR(e.cost(1e6), a + b * 1e3, 1e-12);
}

TEST(TimeLeftEstimate, ACostThatDoesNotGrowGivesTheRate) {
  const TimeLeftEstimate e = measured(1e-5, 0, 100, 50'000, 1'000);
  const auto left = e.seconds(50'000, 150'000);
  ASSERT_TRUE(left);
  EXPECT_NEAR(*left, 1.0, 1e-9);
}

// The figures of docs/benchmarks.md ("How the cost grows with the trial's
// length", c24676a): stepping seconds at 20 000, 100 000 and 300 000
// iterations, and what the last 700 000 of a 1 000 000-iteration trial took.
// A constant rate would say 10.2, 11.1 and 12.1 s.
TEST(TimeLeftEstimate, PredictsTheBenchmarkedTrialsFromTheirFirstThirtyPercent) {
  struct Case {
    const char* condition;
    double at20k, at100k, at300k, at1m;
    double tolerance;
  };
  for (const Case& c :
       {Case{"H1", 0.18, 1.15, 4.38, 21.01, 0.05}, Case{"H0-GB", 0.13, 0.90, 4.75, 31.41, 0.10},
        Case{"H0-TR", 0.16, 1.08, 5.18, 29.37, 0.05}}) {
    SCOPED_TRACE(c.condition);
    TimeLeftEstimate e;
    e.add(0, 20'000, c.at20k);
    e.add(20'000, 100'000, c.at100k - c.at20k);
    e.add(100'000, 300'000, c.at300k - c.at100k);
    const auto left = e.seconds(300'000, 1'000'000);
    ASSERT_TRUE(left);
    const double actual = c.at1m - c.at300k;
    EXPECT_NEAR(*left, actual, c.tolerance * actual);
  }
}

TEST(TimeLeftEstimate, UnknownUntilEnoughIsMeasured) {
  TimeLeftEstimate e;
  EXPECT_FALSE(e.seconds(0, 1000));
  e.add(256, 10'000, 0.1);
  e.add(10'000, 20'000, 0.1);
  EXPECT_FALSE(e.seconds(20'000, 30'000)) << "two stretches";
  e.add(20'000, 30'000, 0.1);
  EXPECT_TRUE(e.seconds(30'000, 40'000));
  // Measured: 256..30 000; ten times that span beyond it is 327 440.
  EXPECT_TRUE(e.seconds(30'000, 327'440));
  EXPECT_FALSE(e.seconds(30'000, 327'441)) << "too far to extrapolate";
  EXPECT_TRUE(e.seconds(0, 300'000)) << "a trial from its start, within reach";
  EXPECT_EQ(*e.seconds(5'000, 5'000), 0);
}

// A resumed trial measures from where it resumed: the iterations before
// count for the models' size, not as measured time.
TEST(TimeLeftEstimate, AResumedTrialIsMeasuredFromItsResumePoint) {
  const double a = 6e-6, b = 2e-8;
  const TimeLeftEstimate e = measured(a, b, 1'500'000, 1'560'000, 4'000);
  const auto left = e.seconds(1'560'000, 2'000'100);
  ASSERT_TRUE(left);
  EXPECT_NEAR(*left, integral(a, b, 1'560'000, 2'000'100), 1e-6 * *left);
}

// Noise that makes the cost fall, or the constant negative, is not
// extrapolated into a negative time: each term stays >= 0.
TEST(TimeLeftEstimate, ACostThatSeemsToFallIsNotExtrapolatedBelowZero) {
  TimeLeftEstimate falling;
  falling.add(0, 10'000, 0.3);
  falling.add(10'000, 20'000, 0.2);
  falling.add(20'000, 30'000, 0.1);
  const auto left = falling.seconds(30'000, 100'000);
  ASSERT_TRUE(left);
  EXPECT_GT(*left, 0);
  EXPECT_GE(falling.cost(100'000), 0);
  EXPECT_GE(falling.cost(0), 0);

  // Steeper than a square root: the constant would be negative.
  TimeLeftEstimate steep;
  for (int k = 0; k < 10; ++k) {
    const double n0 = k * 10'000.0, n1 = n0 + 10'000;
    steep.add(std::int64_t(n0), std::int64_t(n1), 1e-13 * (n1 * n1 - n0 * n0));
  }
  EXPECT_GE(steep.cost(0), 0);
  EXPECT_GT(*steep.seconds(100'000, 200'000), *steep.seconds(0, 100'000));
}

TEST(TimeLeftEstimate, StretchesOfNothingAreIgnored) {
  TimeLeftEstimate e;
  e.add(100, 100, 0.5);  // no iterations (the last report repeats the one before)
  e.add(100, 200, 0);    // no time
  e.add(300, 200, 1);    // backwards
  EXPECT_FALSE(e.seconds(200, 300));
  EXPECT_EQ(e.cost(1000), 0);
}

}  // namespace
}  // namespace tooluse::apps
