#include "apps/trial_sizing.h"

#include <malloc.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace tooluse::apps {

namespace {

double heap_bytes() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd);
}

}  // namespace

TrialSizing size_trial(const learning::TrialConfig& config, std::int64_t max_iterations,
                       double budget_seconds) {
  using Clock = std::chrono::steady_clock;
  const double heap0 = heap_bytes();
  learning::Trial trial(config);
  TrialSizing s;
  s.condition = config.condition;
  const std::int64_t limit = std::min(max_iterations, trial.total());
  // The time every 64 iterations: the extrapolation reads the cost of any
  // stretch of the measurement from these.
  const auto t0 = Clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  std::vector<std::pair<std::int64_t, double>> marks = {{0, 0.0}};
  while (trial.completed() < limit) {
    trial.step();
    if (trial.completed() % 64 == 0 || trial.completed() == limit) {
      const double t = seconds();
      marks.emplace_back(trial.completed(), t);
      if (t > budget_seconds) break;
    }
  }
  s.measured_iterations = trial.completed();
  s.measured_seconds = seconds();
  s.measured_bytes = std::max(0.0, heap_bytes() - heap0);
  if (marks.back().first != s.measured_iterations) {
    marks.emplace_back(s.measured_iterations, s.measured_seconds);
  } else {
    marks.back().second = s.measured_seconds;
  }

  const double n = static_cast<double>(s.measured_iterations);
  const double total = static_cast<double>(trial.total());
  if (n >= total || n <= 0) {  // measured whole (or a trial of nothing): nothing to extrapolate
    s.estimated_seconds = s.measured_seconds;
    s.estimated_bytes = s.measured_bytes;
    return s;
  }
  s.estimated_seconds = extrapolate_seconds(marks, total);
  s.estimated_bytes = s.measured_bytes * total / n;
  return s;
}

double extrapolate_seconds(const std::vector<std::pair<std::int64_t, double>>& marks,
                           double total) {
  if (marks.size() < 2 || marks.back().first <= 0) return 0;  // nothing measured
  const double n = static_cast<double>(marks.back().first);
  const double measured = marks.back().second;
  // T(k) between marks, linearly. (When n is under 16 x 64 iterations, the
  // sixteenths are finer than the marks and the growth is underestimated:
  // that takes iterations of 4 ms and more, for the 4 s budget to stop a
  // sizing so early.)
  std::size_t i = 1;
  auto time_at = [&](double k) {  // k increasing from call to call
    while (i + 1 < marks.size() && static_cast<double>(marks[i].first) < k) ++i;
    const double a = static_cast<double>(marks[i - 1].first);
    const double b = static_cast<double>(marks[i].first);
    const double f = b > a ? std::clamp((k - a) / (b - a), 0.0, 1.0) : 1.0;
    return marks[i - 1].second + f * (marks[i].second - marks[i - 1].second);
  };
  constexpr int kParts = 16;
  std::array<double, kParts> cost{};  // per iteration, in each sixteenth
  double before = 0;
  for (int p = 0; p < kParts; ++p) {
    const double t = time_at(n * (p + 1) / kParts);
    cost[p] = (t - before) / (n / kParts);
    before = t;
  }
  // The slope: the median of the slopes between every two sixteenths
  // (Theil and Sen's estimator). It is b itself when the cost grows
  // linearly, and a lump in a sixteenth or two moves it little, where it
  // moved a comparison of the two halves' means by as much as the growth.
  std::vector<double> slopes;
  slopes.reserve(kParts * (kParts - 1) / 2);
  for (int p = 0; p < kParts; ++p) {
    for (int q = p + 1; q < kParts; ++q)
      slopes.push_back((cost[q] - cost[p]) / ((q - p) * n / kParts));
  }
  std::sort(slopes.begin(), slopes.end());
  const std::size_t m = slopes.size() / 2;  // 120 slopes: the mean of the middle two
  const double b = std::max(0.0, (slopes[m - 1] + slopes[m]) / 2);
  // a n + b n^2 / 2 = T(n); the estimate is a total + b total^2 / 2.
  return measured * total / n + b * total * (total - n) / 2;
}

TaskResources task_resources(const std::vector<TrialSizing>& sizings) {
  double seconds = 0, bytes = 0;
  for (const TrialSizing& s : sizings) {
    seconds = std::max(seconds, s.estimated_seconds);
    bytes = std::max(bytes, s.estimated_bytes);
  }
  TaskResources r;
  r.minutes = static_cast<std::int64_t>(std::ceil((2 * seconds) / 60)) + 5;
  const double mb = 1.5 * bytes / (1024.0 * 1024.0) + 128;
  r.megabytes = static_cast<std::int64_t>(std::ceil(mb / 64)) * 64;
  return r;
}

std::string slurm_time(std::int64_t minutes) {
  char b[48];
  std::snprintf(b, sizeof b, "%lld-%02lld:%02lld:00", static_cast<long long>(minutes / 1440),
                static_cast<long long>(minutes / 60 % 24), static_cast<long long>(minutes % 60));
  return b;
}

}  // namespace tooluse::apps
