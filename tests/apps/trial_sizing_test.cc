#include "apps/trial_sizing.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace tooluse::apps {
namespace {

TEST(SlurmTime, FormatsDaysHoursMinutes) {
  EXPECT_EQ(slurm_time(6), "0-00:06:00");
  EXPECT_EQ(slurm_time(125), "0-02:05:00");
  EXPECT_EQ(slurm_time(1440 + 61), "1-01:01:00");
}

TEST(TaskResources, TakesTheLargestEstimateWithTheMargin) {
  TrialSizing a, b;
  a.estimated_seconds = 90;  // x 2 = 3 min
  a.estimated_bytes = 100.0 * 1024 * 1024;
  b.estimated_seconds = 30;
  b.estimated_bytes = 300.0 * 1024 * 1024;  // x 1.5 + 128 = 578 MB -> 640 MB
  const TaskResources r = task_resources({a, b});
  EXPECT_EQ(r.minutes, 3 + 5);
  EXPECT_EQ(r.megabytes, 640);
  const TaskResources none = task_resources({});
  EXPECT_EQ(none.minutes, 5);
  EXPECT_EQ(none.megabytes, 128);
}

// The marks of a measurement of n iterations whose k-th iteration costs
// a + b k seconds, plus `lump` seconds at iteration `at` (an index that
// reorganises itself), one mark every 64 iterations as size_trial() takes them.
std::vector<std::pair<std::int64_t, double>> marks_of(std::int64_t n, double a, double b,
                                                      std::int64_t at = -1, double lump = 0) {
  std::vector<std::pair<std::int64_t, double>> m = {{0, 0.0}};
  for (std::int64_t k = 64; k <= n; k += 64) {
    const double x = static_cast<double>(k);
    m.emplace_back(k, a * x + b * x * x / 2 + (at >= 0 && k > at ? lump : 0));
  }
  return m;
}

TEST(ExtrapolateSeconds, IsExactForACostThatGrowsLinearly) {
  const double a = 5e-6, b = 1e-10, total = 300100;
  const double estimate = extrapolate_seconds(marks_of(60032, a, b), total);
  EXPECT_NEAR(estimate, a * total + b * total * total / 2, 1e-6 * estimate);
  EXPECT_NEAR(extrapolate_seconds(marks_of(60032, a, 0), total), a * total, 1e-9);
}

TEST(ExtrapolateSeconds, ALumpInTheFirstHalfDoesNotHideTheGrowth) {
  // H0-GB's index places its points anew when their count doubles: a lump as
  // large as the growth of the whole measurement made the two halves' mean
  // costs equal, and the trial was sized as if it never slowed down.
  const std::int64_t n = 60032;
  const double a = 5e-6, b = 1e-10, total = 3000100;
  const double x = static_cast<double>(n);
  const double lump = b * x * x / 2;
  const double estimate = extrapolate_seconds(marks_of(n, a, b, n / 8, lump), total);
  EXPECT_GE(estimate, a * total + b * total * total / 2 + lump);
}

TEST(ExtrapolateSeconds, ALumpInTheSecondHalfIsNotTakenForGrowth) {
  const std::int64_t n = 60032;
  const double a = 5e-6, total = 3000100;
  const double lump = 0.5 * a * static_cast<double>(n);
  const double estimate = extrapolate_seconds(marks_of(n, a, 0, 3 * n / 4, lump), total);
  // Proportional, the lump amortised: not a growth that squares with N.
  EXPECT_NEAR(estimate, (a * static_cast<double>(n) + lump) * total / static_cast<double>(n), 1e-9);
}

TEST(ExtrapolateSeconds, NothingMeasuredIsNothing) {
  EXPECT_EQ(extrapolate_seconds({{0, 0.0}}, 1000), 0);
}

TEST(SizeTrial, AWholeShortTrialIsMeasuredNotExtrapolated) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan replaces malloc: glibc's mallinfo2, which sizes the heap, reads 0 (and "
                  "the sanitized trial is 2-5 times slower than the one being sized)";
#endif
  learning::TrialConfig c;
  c.condition = "H1";
  c.iterations = 300;
  c.seed = 3;
  const TrialSizing s = size_trial(c, 100000, 60);
  EXPECT_EQ(s.condition, "H1");
  EXPECT_EQ(s.measured_iterations, 400);
  EXPECT_DOUBLE_EQ(s.estimated_seconds, s.measured_seconds);
  EXPECT_DOUBLE_EQ(s.estimated_bytes, s.measured_bytes);
  EXPECT_GT(s.measured_bytes, 0) << "the datasets take heap";
}

TEST(SizeTrial, ALongTrialIsExtrapolatedFromAPart) {
  learning::TrialConfig c;
  c.condition = "H0-GB";
  c.iterations = 100000;
  c.seed = 3;
  const TrialSizing s = size_trial(c, 2000, 60);
  EXPECT_EQ(s.measured_iterations, 2000);
  // At least proportional: an iteration never gets cheaper as the data grow.
  EXPECT_GE(s.estimated_seconds, s.measured_seconds * 100100.0 / 2000 * 0.999);
  EXPECT_NEAR(s.estimated_bytes, s.measured_bytes * 100100.0 / 2000, 1);
}

TEST(SizeTrial, StopsAtTheTimeBudget) {
  learning::TrialConfig c;
  c.condition = "H0-GB";
  c.iterations = 1000000;
  const TrialSizing s = size_trial(c, 1000000, 0.05);
  EXPECT_LT(s.measured_iterations, 1000000);
  EXPECT_GT(s.measured_iterations, 0);
  EXPECT_GT(s.estimated_seconds, s.measured_seconds);
}

}  // namespace
}  // namespace tooluse::apps
