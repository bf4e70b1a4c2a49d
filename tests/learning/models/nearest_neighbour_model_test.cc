#include "learning/models/nearest_neighbour_model.h"

#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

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

TEST(NearestNeighbourModel, ForwardAndInverseUseTheNearestPairOldestOnTies) {
  NearestNeighbourModel m(box("a", 2, -1, 1), box("b", 1, 0, 10), false);
  m.update(std::vector<double>{0, 0}, std::vector<double>{5});
  m.update(std::vector<double>{1, 0}, std::vector<double>{7});
  m.update(std::vector<double>{0.5, 0.5}, std::vector<double>{5});  // same y as pair 0
  EXPECT_EQ(m.forward(std::vector<double>{0.9, 0.1})[0], 7);
  EXPECT_EQ(m.forward(std::vector<double>{0.5, 0.4})[0], 5);  // pair 2
  Random r(1);
  std::vector<double> x;
  m.inverse(std::vector<double>{5.2}, r, x);  // y = 5 twice: the oldest pair
  EXPECT_EQ(x, (std::vector<double>{0, 0}));
  m.inverse(std::vector<double>{6.0}, r, x);  // 5 and 7 tie: the oldest
  EXPECT_EQ(x, (std::vector<double>{0, 0}));
  m.inverse(std::vector<double>{6.5}, r, x);
  EXPECT_EQ(x, (std::vector<double>{1, 0}));
}

TEST(NearestNeighbourModel, EmptyInverseIsUniformInTheInputBounds) {
  NearestNeighbourModel m(box("a", 3, 2, 4), box("b", 1, 0, 1), false);
  Random r(3), same(3);
  std::vector<double> x;
  m.inverse(std::vector<double>{0.5}, r, x);
  ASSERT_EQ(x.size(), 3u);
  for (double v : x) {
    EXPECT_EQ(v, same.uniform(2, 4));  // one draw per dim, in order
  }
}

TEST(NearestNeighbourModel, MotorNoiseHasTwoPercentSigmaAndIsClipped) {
  NearestNeighbourModel m(box("motor", 12, -1, 1, true), box("b", 1, 0, 1), true);
  std::vector<double> x0(12, 0.0);
  x0[0] = 1.0;  // at the bound: half the noisy values are clipped
  m.update(x0, std::vector<double>{0.5});
  Random r(5);
  std::vector<double> x;
  double sum = 0, sum2 = 0;
  int clipped = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    m.inverse(std::vector<double>{0.5}, r, x);
    sum += x[1];
    sum2 += x[1] * x[1];
    EXPECT_LE(x[0], 1.0);
    clipped += x[0] == 1.0;
  }
  const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sd, 0.02, 0.001);
  EXPECT_NEAR(sum / n, 0.0, 0.001);
  EXPECT_NEAR(double(clipped) / n, 0.5, 0.02);
}

TEST(NearestNeighbourModel, SensoryInputModulesReturnTheirNeighbourUnchanged) {
  NearestNeighbourModel m(box("hand", 2, -1, 1), box("b", 1, 0, 1), false);
  m.update(std::vector<double>{0.25, -0.5}, std::vector<double>{0.5});
  Random r(5);
  std::vector<double> x;
  m.inverse(std::vector<double>{0.9}, r, x);
  EXPECT_EQ(x, (std::vector<double>{0.25, -0.5}));
  EXPECT_EQ(*m.nearest_output_distance(std::vector<double>{0.9}), 0.9 - 0.5);
}

TEST(NearestNeighbourModel, MatchesBruteForceWithManyDuplicates) {
  NearestNeighbourModel m(box("x", 3, -1, 1), box("y", 2, -2, 2), false);
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> c(-3, 3);
  std::vector<std::vector<double>> ys;
  Random r(1);
  std::vector<double> x;
  for (int i = 0; i < 3000; ++i) {
    std::vector<double> y = (i % 3) ? std::vector<double>{0, 1.2}
                                    : std::vector<double>{c(rng) * 0.5, c(rng) * 0.5};
    ys.push_back(y);
    m.update(std::vector<double>{double(i), 0, 0}, y);
    if (i % 50 == 0) {
      std::vector<double> g{c(rng) * 0.25, c(rng) * 0.25};
      std::size_t best = 0;
      for (std::size_t j = 1; j < ys.size(); ++j) {
        if (squared_distance(g, ys[j]) < squared_distance(g, ys[best])) best = j;
      }
      m.inverse(g, r, x);
      EXPECT_EQ(x[0], double(best));
    }
  }
}

TEST(NearestNeighbourModel, RebuildTiesReturnTheCopyTheTieBreakerChooses) {
  const TieBreaker ties(NeighbourTies::rebuild, 3);
  NearestNeighbourModel m(box("a", 1, 0, 1000), box("b", 1, 0, 10), false, ties);
  NearestNeighbourModel oldest(box("a", 1, 0, 1000), box("b", 1, 0, 10), false);
  // 600 pairs: x = i, y = 5 (a rest value) except every 7th, y = 9.
  std::vector<std::uint32_t> copies;
  for (int i = 0; i < 600; ++i) {
    const double y = i % 7 == 0 ? 9 : 5;
    if (y == 5) copies.push_back(static_cast<std::uint32_t>(i));
    m.update(std::vector<double>{double(i)}, std::vector<double>{y});
    oldest.update(std::vector<double>{double(i)}, std::vector<double>{y});
  }
  Random r(1);
  std::vector<double> x, x_oldest;
  m.inverse(std::vector<double>{4.0}, r, x);
  oldest.inverse(std::vector<double>{4.0}, r, x_oldest);
  EXPECT_EQ(x_oldest[0], 1);  // the first pair with y = 5
  // y = 5 is the model's second distinct output (after y = 9 of pair 0).
  EXPECT_EQ(x[0], ties.choose(copies, 600, 1));
  EXPECT_LT(x[0], 400);  // stored before the last rebuild (at 400)
  m.inverse(std::vector<double>{8.0}, r, x);  // y = 9: distinct value 0, many copies too
  EXPECT_EQ(int(x[0]) % 7, 0);
}

// The authors' explauto added the exploration noise and returned it as it
// was: only the execution clips (MotorClip::execution).
TEST(NearestNeighbourModel, NoiseMayLeaveTheBoundsWhenOnlyTheExecutionClips) {
  NearestNeighbourModel clipped(box("motor", 12, -1, 1, true), box("b", 1, 0, 1), true);
  NearestNeighbourModel free(box("motor", 12, -1, 1, true), box("b", 1, 0, 1), true,
                             {NeighbourTies::oldest, 0}, false);
  const std::vector<double> x0(12, 1.0);  // every dim at the bound
  clipped.update(x0, std::vector<double>{0.5});
  free.update(x0, std::vector<double>{0.5});
  Random r(4), same(4);
  std::vector<double> a, b;
  int outside = 0;
  for (int i = 0; i < 200; ++i) {
    clipped.inverse(std::vector<double>{0.5}, r, a);
    free.inverse(std::vector<double>{0.5}, same, b);  // the same draws
    for (int j = 0; j < 12; ++j) {
      EXPECT_LE(a[j], 1.0);
      EXPECT_EQ(a[j], std::min(b[j], 1.0));
      outside += b[j] > 1.0;
    }
  }
  EXPECT_NEAR(outside / 2400.0, 0.5, 0.05);
}


// A value the model stored, asked for by its index: what inverse() of the
// value gives, noise draws included, under both tie rules.
TEST(NearestNeighbourModel, InverseOfAStoredValueIsTheInverseOfThatValue) {
  for (NeighbourTies rule : {NeighbourTies::oldest, NeighbourTies::rebuild}) {
    NearestNeighbourModel m(box("motor", 4, -1, 1, true), box("hand", 2, -1, 1), true,
                            {rule, 9});
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<std::vector<double>> ys;
    std::vector<std::uint32_t> values;
    for (int i = 0; i < 1500; ++i) {
      // Many copies of a few values, and distinct ones.
      const std::vector<double> y = i % 2 ? std::vector<double>{0.5 * (i % 5), -0.25}
                                          : std::vector<double>{u(rng), u(rng)};
      const std::uint32_t pair = m.update(std::vector<double>{u(rng), u(rng), u(rng), u(rng)}, y);
      EXPECT_EQ(pair, static_cast<std::uint32_t>(i));
      ys.push_back(y);
      values.push_back(m.output_value(pair));
    }
    for (int i = 0; i < 1500; i += 7) {
      Random a(i), b(i);
      std::vector<double> by_value, by_search;
      std::uint32_t pair = NearestNeighbourModel::kNoPair;
      ASSERT_TRUE(m.inverse_of_value(values[i], a, by_value, pair));
      EXPECT_EQ(pair, m.inverse(ys[i], b, by_search)) << "pair " << i;
      EXPECT_EQ(by_value, by_search);
      EXPECT_EQ(a.uniform01(), b.uniform01()) << "the same draws";
    }
  }
}

// A stored value of magnitude below 2^-480 ends the hash's answers
// (NearestIndex), and with them the shortcut: the caller must search.
TEST(NearestNeighbourModel, NoInverseOfAValueOnceTheHashCannotAnswer) {
  NearestNeighbourModel m(box("a", 1, -1, 1), box("b", 1, -1, 1), false);
  const std::uint32_t first = m.update(std::vector<double>{0.5}, std::vector<double>{0.25});
  Random r(1);
  std::vector<double> x;
  std::uint32_t pair = NearestNeighbourModel::kNoPair;
  EXPECT_TRUE(m.inverse_of_value(m.output_value(first), r, x, pair));
  EXPECT_EQ(x, std::vector<double>{0.5});
  m.update(std::vector<double>{0.75}, std::vector<double>{1e-200});
  EXPECT_FALSE(m.inverse_of_value(m.output_value(first), r, x, pair));
}

TEST(NearestNeighbourModel, NoLinksWithoutAProducer) {
  NearestNeighbourModel m(box("a", 1, -1, 1), box("b", 1, -1, 1), false);
  for (int i = 0; i < 5; ++i) m.update(std::vector<double>{0.1 * i}, std::vector<double>{0.0});
  for (std::uint32_t pair = 0; pair < 5; ++pair) {
    EXPECT_EQ(m.input_link(pair), NearestNeighbourModel::kNoLink);
    EXPECT_EQ(m.x(pair), std::vector<double>{0.1 * pair});
  }
}

// A model that reads its inputs from a producer (HierarchicalAgent: mod2
// from mod1) keeps no copy of an input the producer stored bit for bit in
// the same trial, links it, and gives it back exactly; any other input it
// keeps itself, unlinked: one the producer did not learn, and one the
// producer holds only as an earlier copy of another sign of zero.
TEST(NearestNeighbourModel, InputsReadFromTheProducerComeBackBitForBit) {
  NearestNeighbourModel producer(box("m", 1, -1, 1), box("hand", 2, -1, 1), false);
  NearestNeighbourModel user(box("hand", 2, -1, 1), box("stick", 1, -1, 1), false);
  user.read_inputs_from(producer);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::vector<double>> inputs;
  for (int t = 0; t < 300; ++t) {
    std::vector<double> hand = {u(rng), u(rng)};
    if (t == 200) hand = {0.0, 0.5};
    if (t == 250) hand = {-0.0, 0.5};  // a copy of t = 200's value for the producer
    std::uint32_t producer_pair = NearestNeighbourModel::kNoPair;
    if (t % 7 != 3) producer_pair = producer.update(std::vector<double>{u(rng)}, hand);
    const std::uint32_t pair = user.update(hand, std::vector<double>{u(rng)}, producer_pair);
    ASSERT_EQ(pair, inputs.size());
    inputs.push_back(hand);
  }
  int linked = 0;
  for (std::uint32_t pair = 0; pair < inputs.size(); ++pair) {
    const std::vector<double> x = user.x(pair);
    ASSERT_EQ(x.size(), 2u);
    ASSERT_EQ(std::memcmp(x.data(), inputs[pair].data(), sizeof(double) * 2), 0) << pair;
    const std::uint32_t link = user.input_link(pair);
    const bool learnt = pair % 7 != 3;
    if (pair == 250 || !learnt) {
      EXPECT_EQ(link, NearestNeighbourModel::kNoLink) << pair;
      continue;
    }
    ASSERT_NE(link, NearestNeighbourModel::kNoLink) << pair;
    std::vector<double> value;
    producer.output_of_value(link, value);
    EXPECT_EQ(value, inputs[pair]) << pair;
    ++linked;
  }
  EXPECT_EQ(linked, 300 - 43 - 1);
  EXPECT_TRUE(std::signbit(user.x(250)[0]));
  EXPECT_FALSE(std::signbit(user.x(200)[0]));
  // An inverse takes the same inputs: at a stored output, that pair's (the
  // outputs are distinct draws: no other pair is as near).
  for (std::uint32_t pair : {0u, 3u, 200u, 250u, 299u}) {
    Random r(1);
    std::vector<double> x;
    ASSERT_EQ(user.inverse(user.y(pair), r, x), pair);
    EXPECT_EQ(std::memcmp(x.data(), inputs[pair].data(), sizeof(double) * 2), 0) << pair;
  }
}

}  // namespace
}  // namespace tooluse::learning
