#include "learning/agents/hierarchical_agent.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/environment.h"

namespace tooluse::learning {
namespace {

namespace fs = std::filesystem;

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

// 800 trials (100 of bootstrap) from seed `seed`; per module, the input of
// each pair it learnt, as given to it (not read back from the model).
std::vector<std::vector<std::vector<double>>> learn_recording_inputs(HierarchicalAgent& agent,
                                                                     sim::Environment& env,
                                                                     std::uint64_t seed) {
  Random r(seed);
  Production p;
  sim::Outcome o;
  std::vector<std::vector<std::vector<double>>> inputs(agent.modules());
  std::vector<double> scratch;
  for (int i = 0; i < 800; ++i) {
    agent.produce(i < 100, r, p);
    env.execute(p.motor, false, o);
    agent.perceive(p, o.sensory, i < 100, r);
    for (int k = 0; k < agent.modules(); ++k) {
      if (!(agent.learners() & (1u << k))) continue;
      const std::span<const double> v = agent.module(k).input().values(p.motor, o.sensory, scratch);
      inputs[k].emplace_back(v.begin(), v.end());
    }
  }
  return inputs;
}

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
// that module's copy of the value, when both learnt from the trial and the
// copy is the input bit for bit (NearestNeighbourModel::update()): the
// producer's pair that an inverse of the link takes must have the trial's
// input as its output, or the inverses down the chain would take another
// command. Under each learning rule; the inputs are recorded as learnt, not
// read back from the models.
TEST(HierarchicalAgent, LinksNameTheProducersCopyOfEachInput) {
  for (LearningRule rule : {LearningRule::informative, LearningRule::chain, LearningRule::all}) {
    Fixture f(rule);
    const auto inputs = learn_recording_inputs(*f.agent, f.env, 4);
    int linked = 0;
    for (int k = 0; k < f.agent->modules(); ++k) {
      const NearestNeighbourModel& model = f.agent->module(k).model;
      const std::vector<int>& from = f.agent->producers(k);
      ASSERT_EQ(model.size(), inputs[k].size());
      for (std::uint32_t pair = 0; pair < model.size(); ++pair) {
        const std::uint32_t link = model.input_link(pair);
        if (link == NearestNeighbourModel::kNoLink) continue;
        ASSERT_EQ(from.size(), 1u) << "mod" << k + 1 << ": one producer, or no link";
        const NearestNeighbourModel& producer = f.agent->module(from[0]).model;
        Random unused(0);
        std::vector<double> x;
        std::uint32_t producer_pair = NearestNeighbourModel::kNoPair;
        ASSERT_TRUE(producer.inverse_of_value(link, unused, x, producer_pair));
        ASSERT_EQ(producer.y(producer_pair), inputs[k][pair]) << "mod" << k + 1 << " pair " << pair;
        ++linked;
      }
    }
    EXPECT_GT(linked, 1000) << to_string(rule);
  }
}

// Each pair gives back the input it was learnt from, bit for bit, however
// the file orders the modules: learn() updates each producer before the
// modules that read their inputs from it, so with the modules listed users
// first the inputs are still read from the producers (linked), not kept.
TEST(HierarchicalAgent, InputsComeBackAsLearntWhateverTheFileOrder) {
  const fs::path dir = fs::path(testing::TempDir()) / ("reversed_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "reversed.toml";
  {
    std::ofstream out(file);
    out << "description = \"the study's six modules, users first\"\n\n";
    for (const char* m : {"mod6 stick2 object", "mod5 hand stick2", "mod4 object boxes",
                          "mod3 stick1 object", "mod2 hand stick1", "mod1 motor hand"}) {
      std::istringstream words(m);
      std::string name, input, output;
      words >> name >> input >> output;
      out << "[[module]]\nname = \"" << name << "\"\ninput = \"" << input
          << "\"\noutput = \"" << output << "\"\n"
          << (name == "mod1" ? "noise = true\n" : "") << "\n";
    }
  }
  sim::Environment env(sim::load_profile("paper"), sim::EngineKind::analytic);
  LearningParams params;
  const std::vector<double> rest = env.execute(std::vector<double>(env.motor_dims(), 0.0)).sensory;
  Condition c = condition("H1");
  c.graph = load_module_graph(file.string());
  fs::remove_all(dir);
  HierarchicalAgent agent(c, params, env.motor_dims(), env.layout(), rest, 1);
  ASSERT_EQ(agent.module(5).name, "mod1");
  const auto inputs = learn_recording_inputs(agent, env, 5);
  int linked = 0;
  for (int k = 0; k < 6; ++k) {
    const NearestNeighbourModel& model = agent.module(k).model;
    ASSERT_EQ(model.size(), inputs[k].size());
    for (std::uint32_t pair = 0; pair < model.size(); ++pair) {
      const std::vector<double> x = model.x(pair);
      ASSERT_EQ(x.size(), inputs[k][pair].size());
      ASSERT_EQ(std::memcmp(x.data(), inputs[k][pair].data(), x.size() * sizeof(double)), 0)
          << agent.module(k).name << " pair " << pair;
      linked += model.input_link(pair) != NearestNeighbourModel::kNoLink;
    }
  }
  EXPECT_GT(linked, 1600) << "mod2 and mod5 read their 700 hand values from mod1";
}

// An architecture whose mod1 and mod2 learn with the LWLR model
// (tests/data/conditions/lwlr): an LWLR module reading an LWLR module's
// outputs, nearest-neighbour modules reading an LWLR module's. Each learns
// the values it was given, bit for bit, and the same seed gives the same
// commands: every draw comes from the trial's generator.
TEST(HierarchicalAgent, LwlrModulesLearnAndInvertDeterministically) {
  const Condition c =
      condition(std::string(TOOLUSE_SOURCE_DIR) + "/tests/data/conditions/lwlr/H-LWLR.toml");
  sim::Environment env(sim::load_profile("paper"), sim::EngineKind::analytic);
  LearningParams params;
  params.rule = LearningRule::informative;
  const std::vector<double> rest = env.execute(std::vector<double>(env.motor_dims(), 0.0)).sensory;
  std::vector<std::vector<double>> motors[2];
  for (int run = 0; run < 2; ++run) {
    HierarchicalAgent agent(c, params, env.motor_dims(), env.layout(), rest, 1);
    ASSERT_FALSE(agent.module(0).nearest_neighbour());
    ASSERT_FALSE(agent.module(1).nearest_neighbour());
    EXPECT_EQ(agent.module(1).lwlr->k(), 20);
    EXPECT_EQ(agent.module(1).lwlr->sigma(), 0.2);
    EXPECT_TRUE(agent.module(0).explores());
    EXPECT_FALSE(agent.module(1).explores());
    for (int k = 2; k < 6; ++k) EXPECT_TRUE(agent.module(k).nearest_neighbour());
    Random r(9);
    Production p;
    sim::Outcome o;
    std::vector<double> scratch;
    std::vector<std::vector<std::vector<double>>> inputs(6);
    int babbled_lwlr = 0;
    for (int i = 0; i < 400; ++i) {
      agent.produce(i < 100, r, p);
      for (double m : p.motor) ASSERT_TRUE(m >= -1 && m <= 1) << "iteration " << i;
      motors[run].push_back(p.motor);
      babbled_lwlr += p.babbling == 0 || p.babbling == 1;
      env.execute(p.motor, false, o);
      agent.perceive(p, o.sensory, i < 100, r);
      for (int k = 0; k < 6; ++k) {
        if (!(agent.learners() & (1u << k))) continue;
        const auto v = agent.module(k).input().values(p.motor, o.sensory, scratch);
        inputs[k].emplace_back(v.begin(), v.end());
      }
    }
    EXPECT_GT(babbled_lwlr, 50);
    for (int k = 0; k < 6; ++k) {
      const Module& m = agent.module(k);
      ASSERT_EQ(m.size(), inputs[k].size()) << m.name;
      for (std::size_t i = 0; i < m.size(); ++i) {
        const std::vector<double> x = m.lwlr ? m.lwlr->x(i) : m.model.x(i);
        ASSERT_EQ(x, inputs[k][i]) << m.name << " pair " << i;
      }
    }
    EXPECT_EQ(agent.module(0).model.size(), 0u);  // an LWLR module's nn model stays empty
  }
  EXPECT_EQ(motors[0], motors[1]);
}

}  // namespace
}  // namespace tooluse::learning
