#include "learning/agents/module_choice.h"

#include <array>
#include <vector>

#include <gtest/gtest.h>

namespace tooluse::learning {
namespace {

std::array<double, 3> frequencies(ModuleChoice c, std::vector<double> interests, int n = 60000,
                                  ChoiceTies ties = ChoiceTies::random) {
  Random r(17);
  std::array<double, 3> f{};
  for (int i = 0; i < n; ++i) f[choose_module(c, interests, ties, r)] += 1.0 / n;
  return f;
}

TEST(ModuleChoice, EpsilonPropIsTenPercentUniformPlusProportional) {
  const auto f = frequencies(ModuleChoice::epsilon_prop, {1, 3, 0});
  EXPECT_NEAR(f[0], 0.1 / 3 + 0.9 * 0.25, 0.006);
  EXPECT_NEAR(f[1], 0.1 / 3 + 0.9 * 0.75, 0.006);
  EXPECT_NEAR(f[2], 0.1 / 3, 0.004);
}

TEST(ModuleChoice, EpsilonPropIsUniformWhenNoInterest) {
  const auto f = frequencies(ModuleChoice::epsilon_prop, {0, 0, 0});
  for (double x : f) EXPECT_NEAR(x, 1.0 / 3, 0.008);
}

TEST(ModuleChoice, EpsilonGreedyTakesTheArgmaxTiesAtRandom) {
  auto f = frequencies(ModuleChoice::epsilon_greedy, {1, 3, 2});
  EXPECT_NEAR(f[1], 0.9 + 0.1 / 3, 0.006);
  EXPECT_NEAR(f[0], 0.1 / 3, 0.004);
  f = frequencies(ModuleChoice::epsilon_greedy, {3, 3, 0});
  EXPECT_NEAR(f[0], 0.45 + 0.1 / 3, 0.008);
  EXPECT_NEAR(f[2], 0.1 / 3, 0.004);
}

TEST(ModuleChoice, RandomIsUniform) {
  const auto f = frequencies(ModuleChoice::random, {0, 100, 0});
  for (double x : f) EXPECT_NEAR(x, 1.0 / 3, 0.008);
}

TEST(ModuleChoice, EpsilonGreedyTiesToTheFirstWithTheFirstRule) {
  auto f = frequencies(ModuleChoice::epsilon_greedy, {3, 3, 0}, 60000, ChoiceTies::first);
  EXPECT_NEAR(f[0], 0.9 + 0.1 / 3, 0.006);
  EXPECT_NEAR(f[1], 0.1 / 3, 0.004);
  f = frequencies(ModuleChoice::epsilon_greedy, {0, 0, 0}, 60000, ChoiceTies::first);
  EXPECT_NEAR(f[0], 0.9 + 0.1 / 3, 0.006);
}

TEST(ModuleChoice, ArgmaxTies) {
  Random r(4), same(4);
  const std::vector<double> v = {1, 5, 5, 2};
  EXPECT_EQ(argmax(v, ChoiceTies::first, r), 1);
  EXPECT_EQ(r.save(), same.save());  // no draw
  const int k = argmax(v, ChoiceTies::random, r);
  EXPECT_EQ(k, 1 + same.index(2));
  EXPECT_EQ(argmax(std::vector<double>{0, 7, 1}, ChoiceTies::random, r), 1);
}

}  // namespace
}  // namespace tooluse::learning
