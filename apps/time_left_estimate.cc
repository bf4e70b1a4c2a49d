#include "apps/time_left_estimate.h"

#include <algorithm>
#include <cmath>

namespace tooluse::apps {

namespace {

// The integral of sqrt(n) from n0 to n1.
double root_integral(double n0, double n1) {
  return 2.0 / 3.0 * (n1 * std::sqrt(n1) - n0 * std::sqrt(n0));
}

}  // namespace

void TimeLeftEstimate::add(std::int64_t from, std::int64_t to, double seconds) {
  if (to <= from || from < 0 || !(seconds > 0) || !std::isfinite(seconds)) return;
  const double u = double(to - from);
  const double v = root_integral(double(from), double(to));
  uu_ += u * u;
  uv_ += u * v;
  vv_ += v * v;
  ut_ += u * seconds;
  vt_ += v * seconds;
  tt_ += seconds * seconds;
  lowest_ = stretches_ == 0 ? from : std::min(lowest_, from);
  highest_ = stretches_ == 0 ? to : std::max(highest_, to);
  ++stretches_;
}

TimeLeftEstimate::Fit TimeLeftEstimate::fit() const {
  if (stretches_ == 0) return {};
  // The sum of squared residuals of (a, b), from the sums alone.
  auto residual = [&](const Fit& f) {
    return tt_ - 2 * (f.a * ut_ + f.b * vt_) + f.a * f.a * uu_ + 2 * f.a * f.b * uv_ +
           f.b * f.b * vv_;
  };
  // Unconstrained least squares, if the two terms can be told apart (a short
  // stretch far into a trial grows almost linearly: sqrt(n) is then nearly
  // a constant, and the solution of the normal equations is noise).
  const double det = uu_ * vv_ - uv_ * uv_;
  if (det > 1e-9 * uu_ * vv_) {
    const Fit both{(ut_ * vv_ - vt_ * uv_) / det, (vt_ * uu_ - ut_ * uv_) / det};
    if (both.a >= 0 && both.b >= 0) return both;
  }
  // Else the better of the two one-term fits (each >= 0 as the sums are).
  const Fit constant{ut_ / uu_, 0};
  const Fit root{0, vv_ > 0 ? vt_ / vv_ : 0};
  return residual(constant) <= residual(root) ? constant : root;
}

std::optional<double> TimeLeftEstimate::seconds(std::int64_t from, std::int64_t to) const {
  if (stretches_ < kMinStretches) return std::nullopt;
  if (to <= from) return 0.0;
  const double span = double(highest_ - lowest_);
  if (double(to) > double(highest_) + kReach * span) return std::nullopt;
  const Fit f = fit();
  const double n0 = double(std::max<std::int64_t>(from, 0)), n1 = double(to);
  return f.a * (n1 - n0) + f.b * root_integral(n0, n1);
}

double TimeLeftEstimate::cost(double n) const {
  const Fit f = fit();
  return f.a + f.b * std::sqrt(std::max(n, 0.0));
}

}  // namespace tooluse::apps
