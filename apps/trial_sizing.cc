#include "apps/trial_sizing.h"

#include <malloc.h>

#include <algorithm>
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
  // Times at every 1/8 of the way, to fit the growth on halves of the run.
  const auto t0 = Clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  std::vector<std::pair<std::int64_t, double>> marks = {{0, 0.0}};
  while (trial.completed() < limit) {
    trial.step();
    if (trial.completed() % 64 == 0 || trial.completed() == limit) {
      const double t = seconds();
      if (trial.completed() >= marks.back().first + std::max<std::int64_t>(limit / 8, 1)) {
        marks.emplace_back(trial.completed(), t);
      }
      if (t > budget_seconds) break;
    }
  }
  s.measured_iterations = trial.completed();
  s.measured_seconds = seconds();
  s.measured_bytes = std::max(0.0, heap_bytes() - heap0);
  if (marks.back().first != s.measured_iterations) {
    marks.emplace_back(s.measured_iterations, s.measured_seconds);
  }

  const double n = static_cast<double>(s.measured_iterations);
  const double total = static_cast<double>(trial.total());
  if (n >= total) {  // measured whole: nothing to extrapolate
    s.estimated_seconds = s.measured_seconds;
    s.estimated_bytes = s.measured_bytes;
    return s;
  }
  // Mean cost per iteration on each half, at the halves' midpoints n/4 and 3n/4.
  auto time_at = [&](double k) {  // linear interpolation between marks
    for (std::size_t i = 1; i < marks.size(); ++i) {
      if (static_cast<double>(marks[i].first) >= k) {
        const double a = static_cast<double>(marks[i - 1].first);
        const double b = static_cast<double>(marks[i].first);
        const double f = b > a ? (k - a) / (b - a) : 1;
        return marks[i - 1].second + f * (marks[i].second - marks[i - 1].second);
      }
    }
    return marks.back().second;
  };
  const double half = time_at(n / 2);
  const double c1 = half / (n / 2);
  const double c2 = (s.measured_seconds - half) / (n / 2);
  const double slope = std::max(0.0, (c2 - c1) / (n / 2));  // cost(k) = c0 + slope * k
  const double c0 = std::max(0.0, c1 - slope * n / 4);
  s.estimated_seconds = c0 * total + slope * total * total / 2;
  s.estimated_seconds = std::max(s.estimated_seconds, s.measured_seconds * total / n);
  s.estimated_bytes = s.measured_bytes * total / n;
  return s;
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
