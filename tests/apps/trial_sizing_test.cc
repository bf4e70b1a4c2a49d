#include "apps/trial_sizing.h"

#include <gtest/gtest.h>

namespace tooluse::apps {
namespace {

TEST(SlurmTime, FormatsDaysHoursMinutes) {
  EXPECT_EQ(slurm_time(6), "0-00:06:00");
  EXPECT_EQ(slurm_time(125), "0-02:05:00");
  EXPECT_EQ(slurm_time(1440 + 61), "1-01:01:00");
}

TEST(TaskResources, TakesTheLargestEstimateWithTheMargin) {
  TrialSizing a, b;
  a.estimated_seconds = 90;   // x 2 = 3 min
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
