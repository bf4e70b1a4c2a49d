#include "learning/interest/competence.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace tooluse::learning {
namespace {

using V = std::vector<double>;

TEST(Competence, FlooredAndPlainByHand) {
  // |g - r| = 5 (3-4-5), D = 10.
  EXPECT_DOUBLE_EQ(floored_competence(V{0, 0}, V{3, 4}, 10, 0.1), -0.5);
  EXPECT_DOUBLE_EQ(plain_competence(V{0, 0}, V{3, 4}, 10), -0.5);
  // |g - r| = 0.05 < 0.1: the floor applies to the deviation measure only.
  EXPECT_DOUBLE_EQ(floored_competence(V{0, 0}, V{0.03, 0.04}, 2, 0.1), -0.05);
  EXPECT_DOUBLE_EQ(plain_competence(V{0, 0}, V{0.03, 0.04}, 2), -0.025);
}

TEST(Competence, SaggRiacIsExponentialAndTinyInHighDimensions) {
  EXPECT_DOUBLE_EQ(sagg_competence(V{0, 0}, V{0.3, 0.4}), std::exp(-5.0));
  V g(25, 0.0), r(25, 1.6);  // |g - r| = 8: exp(-80) ~ 1.8e-35, still resolved
  EXPECT_GT(sagg_competence(g, r), 0.0);
  EXPECT_LT(sagg_competence(g, r), 1e-30);
}

TEST(Competence, HalfProgressSplitsOlderFloorHalf) {
  EXPECT_EQ(half_progress(V{}), 0);
  EXPECT_EQ(half_progress(V{1}), 0);
  EXPECT_DOUBLE_EQ(half_progress(V{1, 3}), 2);
  // Odd count: the older half has floor(5/2) = 2 values: mean(1,2) vs mean(3,4,8).
  EXPECT_DOUBLE_EQ(half_progress(V{1, 2, 3, 4, 8}), 5.0 - 1.5);
  EXPECT_DOUBLE_EQ(half_progress(V{4, 4, 0, 0}), 4);  // absolute value
}

TEST(Competence, TheFloorIsAParameter) {
  // The explauto the authors ran (divavrep cbf20ad) had no floor: -d/D.
  EXPECT_DOUBLE_EQ(floored_competence(V{0, 0}, V{0.03, 0.04}, 2, 0.0), -0.025);
  EXPECT_DOUBLE_EQ(floored_competence(V{0, 0}, V{0.03, 0.04}, 2, 0.3), -0.15);
}

}  // namespace
}  // namespace tooluse::learning
