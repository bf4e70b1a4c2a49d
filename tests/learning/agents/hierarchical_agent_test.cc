#include "learning/agents/hierarchical_agent.h"

#include <gtest/gtest.h>

#include "sim/environment.h"

namespace tooluse::learning {
namespace {

struct Fixture {
  explicit Fixture(LearningRule rule, const char* profile = "paper")
      : env(sim::load_profile(profile), sim::EngineKind::analytic) {
    params.rule = rule;
    rest = env.execute(std::vector<double>(env.motor_dims(), 0.0)).sensory;
    agent = std::make_unique<HierarchicalAgent>(condition("H1"), params, env.motor_dims(),
                                                env.layout(), rest, 1);
  }
  sim::Environment env;
  LearningParams params;
  std::vector<double> rest;
  std::unique_ptr<HierarchicalAgent> agent;
};

constexpr std::uint32_t bit(int module_number) { return 1u << (module_number - 1); }

TEST(HierarchicalAgent, ChainRuleLearnsTheProductionChainAndItsUsers) {
  Fixture f(LearningRule::chain);
  Production p;
  p.motor.assign(f.env.motor_dims(), 0.0);
  const std::vector<double>& s = f.rest;
  EXPECT_EQ(f.agent->learner_mask(p, s, true), 0x3fu);  // bootstrap: all
  p.babbling = 0;  // mod1: every module uses S_Hand transitively
  EXPECT_EQ(f.agent->learner_mask(p, s, false), 0x3fu);
  p.babbling = 1;  // mod2: chain 2,1; users 3, then 4
  EXPECT_EQ(f.agent->learner_mask(p, s, false), bit(1) | bit(2) | bit(3) | bit(4));
  p.babbling = 4;  // mod5: chain 5,1; users 6, 4
  EXPECT_EQ(f.agent->learner_mask(p, s, false), bit(1) | bit(5) | bit(6) | bit(4));
  p.babbling = 3;  // mod4 through stick 2: 4,6,5,1; nobody uses S_Boxes
  p.choice = 1;
  EXPECT_EQ(f.agent->learner_mask(p, s, false), bit(4) | bit(6) | bit(5) | bit(1));
  p.choice = 0;
  EXPECT_EQ(f.agent->learner_mask(p, s, false), bit(4) | bit(3) | bit(2) | bit(1));
}

TEST(HierarchicalAgent, AllRuleLearnsEveryModuleFromEveryTrial) {
  Fixture f(LearningRule::all);
  Production p;
  p.motor.assign(f.env.motor_dims(), 0.0);
  for (int babbling = 0; babbling < 6; ++babbling) {
    p.babbling = babbling;
    p.choice = babbling == 3 ? 1 : -1;
    EXPECT_EQ(f.agent->learner_mask(p, f.rest, false), 0x3fu) << "mod" << babbling + 1;
  }
}

TEST(HierarchicalAgent, InformativeRuleLearnsWhereTheInputLeftRest) {
  Fixture f(LearningRule::informative);
  Production p;
  p.motor.assign(f.env.motor_dims(), 0.0);
  std::vector<double> s = f.rest;
  EXPECT_EQ(f.agent->learner_mask(p, s, false), bit(1));  // nothing moved: mod1 only
  const auto& layout = f.env.layout();
  s[layout.space("hand").offset] += 1e-3;
  EXPECT_EQ(f.agent->learner_mask(p, s, true), bit(1) | bit(2) | bit(5));
  s[layout.space("stick2").offset] += 1e-3;
  EXPECT_EQ(f.agent->learner_mask(p, s, false), bit(1) | bit(2) | bit(5) | bit(6));
  s[layout.space("object").offset] += 1e-3;
  EXPECT_EQ(f.agent->learner_mask(p, s, false), bit(1) | bit(2) | bit(5) | bit(6) | bit(4));
  s = f.rest;
  s[layout.space("stick1").offset + 1] += 1e-10;  // within 1e-9: at rest
  EXPECT_EQ(f.agent->learner_mask(p, s, false), bit(1));
  s[layout.space("stick1").offset + 1] += 1e-8;
  EXPECT_EQ(f.agent->learner_mask(p, s, false), bit(1) | bit(3));
}

TEST(HierarchicalAgent, ProducesAMotorCommandInBoundsDownTheChain) {
  Fixture f(LearningRule::informative);
  Random r(3);
  Production p;
  sim::Outcome o;
  int tools = 0;
  for (int i = 0; i < 600; ++i) {
    const bool boot = i < 100;
    f.agent->produce(boot, r, p);
    ASSERT_EQ(p.motor.size(), 12u);
    for (double m : p.motor) {
      ASSERT_GE(m, -1.0);
      ASSERT_LE(m, 1.0);
    }
    if (!boot) {
      ASSERT_GE(p.babbling, 0);
      ASSERT_EQ(p.goal.size(), std::size_t(f.agent->module(p.babbling).output().size));
      if (p.babbling == 3) {
        ++tools;
        EXPECT_GE(p.choice, 0);
        EXPECT_EQ(p.choice_point.size(), 2u);
      } else {
        EXPECT_EQ(p.choice, -1);
      }
    }
    f.env.execute(p.motor, false, o);
    f.agent->perceive(p, o.sensory, boot, r);
  }
  EXPECT_GT(tools, 0);
  EXPECT_EQ(f.agent->module(0).model.size(), 600u);  // mod1 learns from every trial
}

// A module whose input one module produces links each pair it learns to
// that module's copy of the value, when both learnt from the trial
// (HierarchicalAgent::learn): the link must name the same values, or the
// inverses down the chain would take another command.
TEST(HierarchicalAgent, LinksNameTheProducersCopyOfEachInput) {
  for (LearningRule rule : {LearningRule::informative, LearningRule::chain, LearningRule::all}) {
    Fixture f(rule);
    Random r(4);
    Production p;
    sim::Outcome o;
    for (int i = 0; i < 800; ++i) {
      f.agent->produce(i < 100, r, p);
      f.env.execute(p.motor, false, o);
      f.agent->perceive(p, o.sensory, i < 100, r);
    }
    int linked = 0;
    for (int k = 0; k < f.agent->modules(); ++k) {
      const NearestNeighbourModel& model = f.agent->module(k).model;
      const std::vector<int>& from = f.agent->producers(k);
      for (std::uint32_t pair = 0; pair < model.size(); ++pair) {
        const std::uint32_t link = model.input_link(pair);
        if (link == NearestNeighbourModel::kNoLink) continue;
        ASSERT_EQ(from.size(), 1u) << "mod" << k + 1 << ": one producer, or no link";
        const NearestNeighbourModel& producer = f.agent->module(from[0]).model;
        Random unused(0);
        std::vector<double> x;
        std::uint32_t producer_pair = NearestNeighbourModel::kNoPair;
        ASSERT_TRUE(producer.inverse_of_value(link, unused, x, producer_pair));
        const std::span<const double> input = model.x(pair);
        ASSERT_EQ(producer.y(producer_pair), std::vector<double>(input.begin(), input.end()))
            << "mod" << k + 1 << " pair " << pair;
        ++linked;
      }
    }
    EXPECT_GT(linked, 1000) << to_string(rule);
  }
}

}  // namespace
}  // namespace tooluse::learning
