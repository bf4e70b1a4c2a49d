#include "learning/models/lbfgsb_minimizer.h"

#include <gtest/gtest.h>

namespace tooluse::learning {
namespace {

double rosenbrock(std::span<const double> x) {
  double f = 0;
  for (int i = 0; i < 3; ++i) {
    const double a = x[i + 1] - x[i] * x[i], b = 1 - x[i];
    f += 100 * a * a + b * b;
  }
  return f;
}

// The same iterates as scipy 0.15.1's driver over the same L-BFGS-B, bit for
// bit: the expected values are what that driver's loop (scipy 0.15.1's
// _minimize_lbfgsb, run over this machine's scipy _lbfgsb.setulb, which
// calls the same liblbfgsb) gives on this function; the arithmetic of both
// is the same IEEE operations.
TEST(LbfgsbMinimizer, FollowsScipy0151BitForBit) {
  const std::vector<sim::Interval> bounds(4, sim::Interval{-2, 0.5});
  std::vector<double> x{-1.2, 1, -1.2, 1};
  LbfgsbMinimizer minimizer;  // maxfun 200, ftol = gtol = 0
  LbfgsbResult r = minimizer.minimize(rosenbrock, bounds, x);
  EXPECT_EQ(
      x, (std::vector<double>{0.5, 0.2622131957160202, 0.07797599411546226, 0.00608025077518115}));
  EXPECT_EQ(r.evaluations, 175);
  EXPECT_EQ(r.iterations, 27);
  EXPECT_EQ(r.task, "CONVERGENCE: REL_REDUCTION_OF_F_<=_FACTR*EPSMCH");
}

// Past maxfun, before the next evaluation asked for, the run stops at the
// point asked for, not evaluated (scipy 0.15.1's rule): 35 = 1 + 4 + ... > 30.
TEST(LbfgsbMinimizer, StopsAtTheBudgetBeforeAnEvaluation) {
  const std::vector<sim::Interval> bounds(4, sim::Interval{-2, 0.5});
  std::vector<double> x{-1.2, 1, -1.2, 1};
  LbfgsbOptions options;
  options.maxfun = 30;
  LbfgsbMinimizer minimizer(options);
  int calls = 0;
  LbfgsbResult r = minimizer.minimize(
      [&](std::span<const double> v) {
        ++calls;
        return rosenbrock(v);
      },
      bounds, x);
  EXPECT_EQ(x, (std::vector<double>{-0.3153991043616071, 0.11973359510076567, 0.055486199635963025,
                                    -0.049413847285330936}));
  EXPECT_EQ(r.evaluations, 35);
  EXPECT_EQ(calls, 35);
  EXPECT_EQ(r.iterations, 4);
  EXPECT_EQ(r.task, "STOP: TOTAL NO. of f AND g EVALUATIONS EXCEEDS LIMIT");
}

// A start outside the box is projected into it first (L-BFGS-B's own rule).
TEST(LbfgsbMinimizer, StaysInTheBox) {
  const std::vector<sim::Interval> bounds{{0, 1}, {-1, -0.5}};
  std::vector<double> x{3, 3};
  LbfgsbMinimizer minimizer;
  minimizer.minimize([](std::span<const double> v) { return v[0] * v[0] + v[1] * v[1]; }, bounds,
                     x);
  EXPECT_EQ(x[0], 0.0);
  EXPECT_EQ(x[1], -0.5);
}

}  // namespace
}  // namespace tooluse::learning
