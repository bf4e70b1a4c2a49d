#include "learning/agents/producer_choice.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "learning/interest/progress_interest.h"

namespace tooluse::learning {
namespace {

using V = std::vector<double>;

SpaceDef plane(const std::string& name) {
  SpaceDef s;
  s.name = name;
  s.size = 2;
  s.bounds.assign(2, sim::Interval{-2, 2});
  return s;
}

// The study's case: two modules produce S_Object (mod3 with stick 1, mod6
// with stick 2).
int choose(ProducerChoice c, ChoiceTies ties, const Module& a, const Module& b,
           std::span<const double> point, Random& r) {
  const Module* candidates[] = {&a, &b};
  return choose_producer(c, kProducerEpsilon, ties, candidates, point, r);
}

Module tool(const std::string& name) {
  return Module(name, plane("stick"), plane("object"),
                std::make_unique<ProgressInterest>(plane("object"), InterestMeasure::progress, 1000,
                                                   0.1),
                TieBreaker(NeighbourTies::oldest, 0));
}

TEST(ProducerChoice, ByCompetenceTakesTheNearestOutcomeNeverAtRandom) {
  Module a = tool("mod3"), b = tool("mod6");
  a.model.update(V{0, 0}, V{1, 1});
  b.model.update(V{0, 0}, V{-1, 1});
  Random r(1);
  for (int i = 0; i < 200; ++i) {
    EXPECT_EQ(choose(ProducerChoice::competence, ChoiceTies::random, a, b, V{0.9, 1}, r), 0);
    EXPECT_EQ(choose(ProducerChoice::competence, ChoiceTies::random, a, b, V{-0.5, 1}, r), 1);
  }
  // Equidistant: a tie, at random.
  int first = 0;
  for (int i = 0; i < 2000; ++i) first += choose(ProducerChoice::competence, ChoiceTies::random, a, b, V{0, 1}, r) == 0;
  EXPECT_NEAR(first / 2000.0, 0.5, 0.05);
}

TEST(ProducerChoice, AModuleWithoutDataLosesByCompetence) {
  Module a = tool("mod3"), b = tool("mod6");
  b.model.update(V{0, 0}, V{-1, 1});
  Random r(1);
  EXPECT_EQ(choose(ProducerChoice::competence, ChoiceTies::random, a, b, V{2, 2}, r), 1);
}

TEST(ProducerChoice, ByInterestTakesTheLargerLocalInterestExceptTenPercent) {
  Module a = tool("mod3"), b = tool("mod6");
  Random r(2);
  // a's goals near (1,1) with improving competence; b's flat.
  for (int i = 0; i < 12; ++i) {
    a.interest->update(V{1, 1 + 0.01 * i}, V{1 + 1.0 / (i + 1), 1}, r);
    b.interest->update(V{1, 1 + 0.01 * i}, V{2, 2}, r);
  }
  ASSERT_GT(a.interest->local_interest(V{1, 1}), b.interest->local_interest(V{1, 1}));
  int first = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) first += choose(ProducerChoice::interest, ChoiceTies::random, a, b, V{1, 1}, r) == 0;
  EXPECT_NEAR(first / double(n), 0.9 + 0.05, 0.01);
}

TEST(ProducerChoice, ByCompetenceTiesGoToStickOneWithTheFirstRule) {
  Module a = tool("mod3"), b = tool("mod6");
  a.model.update(V{0, 0}, V{0, 1.2});  // both only ever saw the sphere at rest
  b.model.update(V{0, 0}, V{0, 1.2});
  Random r(3), same(3);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(choose(ProducerChoice::competence, ChoiceTies::first, a, b, V{1.5, -1}, r), 0);
  }
  EXPECT_EQ(r.save(), same.save());  // no draw at all
}

TEST(ProducerChoice, RandomIsUniform) {
  Module a = tool("mod3"), b = tool("mod6");
  a.model.update(V{0, 0}, V{1, 1});
  Random r(5);
  int first = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) first += choose(ProducerChoice::random, ChoiceTies::first, a, b, V{1, 1}, r) == 0;
  EXPECT_NEAR(first / double(n), 0.5, 0.01);
}

// The authors' PGITC: 0.1 random, else prop_choice(interests, eps=0.1).
TEST(ProducerChoice, ByGlobalInterestIsEpsilonThenEpsilonProp) {
  Module a = tool("mod3"), b = tool("mod6");
  Random r(6);
  const int n = 60000;
  auto share_of_first = [&] {
    int first = 0;
    for (int i = 0; i < n; ++i) {
      first += choose(ProducerChoice::global_interest, ChoiceTies::random, a, b, V{0, 0}, r) == 0;
    }
    return first / double(n);
  };
  EXPECT_NEAR(share_of_first(), 0.5, 0.01);  // no interest yet: uniform
  // One goal each, then a second with a competence change: I_a = 0.25/1000,
  // I_b = 0.475/1000 (progress measure, window 1000, D = 4 sqrt 2).
  a.interest->update(V{0, 0}, V{0, 0}, r);
  b.interest->update(V{0, 0}, V{0, 0}, r);
  a.interest->update(V{1, 1}, V{-1, -1}, r);
  b.interest->update(V{1.9, 1.9}, V{-1.9, -1.9}, r);
  const double ia = a.interest->interest(), ib = b.interest->interest();
  ASSERT_GT(ib, ia);
  const double expected = 0.1 * 0.5 + 0.9 * (0.1 * 0.5 + 0.9 * ia / (ia + ib));
  EXPECT_NEAR(share_of_first(), expected, 0.01);
}

TEST(ProducerChoice, AnyNumberOfCandidatesAndTheFilesEpsilon) {
  Module a = tool("a"), b = tool("b"), c = tool("c");
  a.model.update(V{0, 0}, V{1, 1});
  b.model.update(V{0, 0}, V{-1, 1});
  c.model.update(V{0, 0}, V{0, -1});
  const Module* three[] = {&a, &b, &c};
  Random r(7);
  EXPECT_EQ(choose_producer(ProducerChoice::competence, 0.1, ChoiceTies::first, three,
                            V{0.1, -0.9}, r),
            2);
  int counts[3] = {0, 0, 0};
  const int n = 30000;
  for (int i = 0; i < n; ++i) {
    ++counts[choose_producer(ProducerChoice::random, 0.1, ChoiceTies::first, three, V{0, 0}, r)];
  }
  for (int k : counts) EXPECT_NEAR(k / double(n), 1.0 / 3, 0.015);
  // Epsilon 1: always at random, whatever the interests.
  int first = 0;
  for (int i = 0; i < n; ++i) {
    first += choose_producer(ProducerChoice::interest, 1.0, ChoiceTies::first, three, V{1, 1},
                             r) == 0;
  }
  EXPECT_NEAR(first / double(n), 1.0 / 3, 0.015);
}

TEST(ProducerChoice, ByName) {
  EXPECT_EQ(parse_producer_choice("global-interest"), ProducerChoice::global_interest);
  EXPECT_EQ(to_string(ProducerChoice::competence), "competence");
  try {
    parse_producer_choice("tool");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "unknown choice rule 'tool' (known: interest, competence, global-interest, "
                 "random)");
  }
}

}  // namespace
}  // namespace tooluse::learning
