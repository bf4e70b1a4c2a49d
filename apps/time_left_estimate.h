#pragma once
// How long the rest of a trial will take, when each iteration costs more
// than the one before.
//
// An iteration's cost grows with what the models hold: its exact
// nearest-neighbour searches run over every point stored so far. The
// figures of docs/benchmarks.md ("How the cost grows with the trial's
// length": seconds at 20 000, 100 000, 300 000 and 1 000 000 iterations)
// give the cost of iteration n between those points; it grows like the
// square root of n plus a constant (H1: 9, 12, 16 and 24 us at about 10k,
// 60k, 200k and 650k; H0-TR 8, 12, 21, 35 us), not linearly (that fit
// overestimates what follows by 24-43 %) and not at all (a constant rate,
// what the progress line assumed, said 10-12 s where 17-27 s remained).
// So the cost of iteration n is modelled as
//
//     c(n) = a + b sqrt(n),   a, b >= 0,
//
// and the time of iterations n0..n1 is its integral,
// a (n1 - n0) + (2/3) b (n1^1.5 - n0^1.5). a and b are fitted by least
// squares to the measured stretches (each progress report: iterations
// from..to took so many seconds), non-negative (a cost that falls, or a
// negative constant, is noise: the fit keeps the better of the one-term
// fits then). Fitted on the benchmark's stretches up to 300 000, it predicts
// the time from 300 000 to 1 000 000 within 2 % (H1), 3 % (H0-TR) and 9 %
// (H0-GB, whose cost grows a little faster than a square root).
//
// It extrapolates, so it answers only once enough has been measured: three
// stretches, and the iterations asked about reach no further beyond the
// measured ones than ten times their span (a 2 000 000-iteration trial from
// the start: once about 180 000 are done). Before that the time left is
// unknown.
#include <cstdint>
#include <optional>

namespace tooluse::apps {

class TimeLeftEstimate {
 public:
  // Iterations `from`..`to` (counted from the trial's start, the models'
  // size) took `seconds`. A stretch of no iterations or no time is ignored.
  void add(std::int64_t from, std::int64_t to, double seconds);

  // The seconds iterations `from`..`to` should take, or nullopt while too
  // little has been measured to say.
  std::optional<double> seconds(std::int64_t from, std::int64_t to) const;

  // The fitted cost of iteration n, a + b sqrt(n), in seconds (0 before any
  // stretch); for tests and diagnostics.
  double cost(double n) const;

  // How far beyond the measured iterations an estimate may reach, in spans
  // of them.
  static constexpr double kReach = 10;
  static constexpr int kMinStretches = 3;

 private:
  struct Fit {
    double a = 0, b = 0;
  };
  Fit fit() const;

  // Sums of the least-squares normal equations: the stretch's time t
  // against u = n1 - n0 and v = (2/3) (n1^1.5 - n0^1.5).
  double uu_ = 0, uv_ = 0, vv_ = 0, ut_ = 0, vt_ = 0, tt_ = 0;
  int stretches_ = 0;
  std::int64_t lowest_ = 0, highest_ = 0;  // the measured iterations' range
};

}  // namespace tooluse::apps
