#include "learning/models/lwlr_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace tooluse::learning {
namespace {

SpaceDef box(const std::string& name, int dims, double lo, double hi, bool motor = false) {
  SpaceDef s;
  s.name = name;
  s.motor = motor;
  s.size = dims;
  s.bounds.assign(dims, sim::Interval{lo, hi});
  return s;
}

// --- Edge cases ------------------------------------------------------------------------

// One neighbour, weight 1: the minimum-norm fit of one row (1, x1) gives
// y1 (1 + x.x1) / (1 + |x1|^2), not y1 (explauto's pseudo-inverse).
TEST(LwlrModel, FewerPairsThanKUseThemAll) {
  LwlrModel one(box("m", 2, -1, 1, true), box("s", 1, -10, 10), false, 10, 0.1);
  one.update(std::vector<double>{0.5, -0.25}, std::vector<double>{2.0});
  const double dot = 1 + 0.3 * 0.5 + 0.1 * -0.25, norm = 1 + 0.25 + 0.0625;
  EXPECT_NEAR(one.forward(std::vector<double>{0.3, 0.1})[0], 2.0 * dot / norm, 1e-15);
  EXPECT_NEAR(one.forward(std::vector<double>{0.5, -0.25})[0], 2.0, 1e-15);
  EXPECT_FALSE(one.answers());  // explauto's bootstrap: fewer than k pairs
}

// Copies of an input are separate rows: at that input the fit is their mean.
TEST(LwlrModel, DuplicateInputsAverage) {
  LwlrModel model(box("m", 2, -1, 1, true), box("s", 1, -10, 10), false, 2, 0.1);
  model.update(std::vector<double>{0.2, 0.2}, std::vector<double>{1.0});
  model.update(std::vector<double>{0.2, 0.2}, std::vector<double>{3.0});
  model.update(std::vector<double>{0.9, 0.9}, std::vector<double>{50.0});  // not among the 2
  EXPECT_NEAR(model.forward(std::vector<double>{0.2, 0.2})[0], 2.0, 1e-14);
}

// All weights underflow to 0: explauto then weighs the neighbours equally,
// an ordinary least-squares fit, exact on a plane.
TEST(LwlrModel, FarQueriesWeighTheNeighboursEqually) {
  LwlrModel model(box("m", 2, -100, 100, true), box("s", 1, -1e3, 1e3), false, 4, 0.1);
  for (auto [a, b] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}})
    model.update(std::vector<double>{a, b}, std::vector<double>{1 + 2 * a - 3 * b});
  EXPECT_NEAR(model.forward(std::vector<double>{40, 30})[0], 1 + 80 - 90, 1e-9);
}

// A dimension of zero width: constant in the data (a column collinear with
// the intercept, which the pseudo-inverse drops), fixed in the inverse, and
// no noise drawn for it.
TEST(LwlrModel, ZeroWidthDimensionIsFixedAndDrawsNoNoise) {
  SpaceDef motor = box("m", 3, -1, 1, true);
  motor.bounds[2] = {0.5, 0.5};
  LwlrModel model(motor, box("s", 1, -10, 10), /*explore=*/true, 3, 1.0);
  model.set_noise_fraction(0.1);
  for (int i = 0; i < 6; ++i) {
    const double a = 0.1 * i, b = 0.05 * i * i;
    model.update(std::vector<double>{a, b, 0.5}, std::vector<double>{a + b});
  }
  EXPECT_NEAR(model.forward(std::vector<double>{0.2, 0.3, 0.5})[0], 0.5, 1e-12);
  std::vector<double> x;
  model.optimise(std::vector<double>{0.7}, x);
  EXPECT_EQ(x[2], 0.5);
  EXPECT_NEAR(model.error(x, std::vector<double>{0.7}), 0.0, 1e-12);
  Random r(7), same(7);
  model.inverse(std::vector<double>{0.7}, r, x);
  same.normal();
  same.normal();  // two dims of nonzero width: two draws
  EXPECT_EQ(r.uniform01(), same.uniform01());
  EXPECT_EQ(x[2], 0.5);
}

// explauto's NonParametric answers only once it holds k pairs and an
// outcome has differed from the one before it; until then a uniform input.
TEST(LwlrModel, InverseIsUniformUntilBootstrapped) {
  LwlrModel model(box("m", 2, 2, 4, true), box("s", 1, -10, 10), true, 2, 0.1);
  Random r(3), same(3);
  std::vector<double> x, expected;
  model.update(std::vector<double>{3, 3}, std::vector<double>{1});
  model.update(std::vector<double>{3.5, 3}, std::vector<double>{1});
  EXPECT_FALSE(model.answers());  // k pairs, one outcome
  model.inverse(std::vector<double>{1}, r, x);
  same.uniform_in(model.input().bounds, expected);
  EXPECT_EQ(x, expected);
  model.update(std::vector<double>{2.5, 3}, std::vector<double>{0});
  EXPECT_TRUE(model.answers());
  model.update(std::vector<double>{2.5, 3}, std::vector<double>{0});
  EXPECT_TRUE(model.answers());  // stays so
}

// The inverse starts from the input of the nearest stored outcome and only
// improves on it when the optimiser accepts steps.
TEST(LwlrModel, InverseReachesALinearTarget) {
  LwlrModel model(box("m", 2, -1, 1, true), box("s", 2, -10, 10), false, 6, 2.0);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const double a = -1 + 0.5 * i, b = -1 + 0.5 * j;
      model.update(std::vector<double>{a, b}, std::vector<double>{a + b, a - b});
    }
  std::vector<double> x;
  model.optimise(std::vector<double>{0.3, 0.1}, x);
  EXPECT_NEAR(x[0], 0.2, 1e-5);
  EXPECT_NEAR(x[1], 0.1, 1e-5);
}

}  // namespace
}  // namespace tooluse::learning
