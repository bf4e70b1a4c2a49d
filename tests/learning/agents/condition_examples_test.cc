// The shipped example conditions (assets/examples/conditions): for one seed,
// the module set, the goal dimensions and the learners of every iteration
// are what their files say.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>

#include "learning/agents/condition.h"
#include "learning/experiment/trial.h"
#include "sim/profile.h"

namespace tooluse::learning {
namespace {

TrialConfig example(const std::string& name, std::int64_t n) {
  TrialConfig c;
  c.profile = "cogsci2016";  // the `chain` learning rule
  c.condition = sim::assets_dir() + "/examples/conditions/" + name + ".toml";
  c.iterations = n;
  c.seed = 1;
  return c;
}

struct Expected {
  std::vector<std::string> modules;
  std::vector<std::size_t> goal_dims;           // per module
  std::map<int, std::uint32_t> chain_learners;  // babbling module -> learners (chain rule)
};

void check(const std::string& name, const Expected& e) {
  SCOPED_TRACE(name);
  Trial t(example(name, 3000));
  EXPECT_EQ(t.module_names(), e.modules);
  std::map<int, int> babbled;
  while (!t.finished()) {
    t.step();
    const IterationRecord& r = t.last();
    if (r.bootstrap) {
      EXPECT_EQ(t.agent().learners(), (1u << e.modules.size()) - 1);
      continue;
    }
    const Production& p = r.production;
    ASSERT_GE(p.babbling, 0);
    ASSERT_LT(p.babbling, int(e.modules.size()));
    ++babbled[p.babbling];
    EXPECT_EQ(p.goal.size(), e.goal_dims[p.babbling]);
    EXPECT_EQ(p.choice, -1);  // neither file has a space two modules feed a third from
    EXPECT_EQ(t.agent().learners(), e.chain_learners.at(p.babbling)) << "babbling " << p.babbling;
  }
  EXPECT_EQ(babbled.size(), e.modules.size());  // every module babbled at least once
  EXPECT_TRUE(t.tables().choices.empty());
  EXPECT_EQ(t.resolved_json()["architecture"]["modules"].size(), e.modules.size());
}

TEST(ConditionExamples, HierarchyWithoutMod4BabblesObjectGoalsInTheToolModules) {
  // mod1 hand (9), mod2 stick1 (6), mod3 object (2), mod5 stick2 (6), mod6 object (2).
  // Chain rule: the production chain plus every module using the babbler's output.
  check("H1-no-mod4", {{"mod1", "mod2", "mod3", "mod5", "mod6"},
                       {9, 6, 2, 6, 2},
                       {{0, 0b11111}, {1, 0b00111}, {2, 0b00111}, {3, 0b11001}, {4, 0b11001}}});
}

TEST(ConditionExamples, OneToolHierarchyHasNoToolChoice) {
  check("H1-one-tool",
        {{"mod1", "mod2", "mod3", "mod4"}, {9, 6, 2, 2}, {{0, 0xf}, {1, 0xf}, {2, 0xf}, {3, 0xf}}});
}

TEST(ConditionExamples, FlatOnDeclaredColumnsIsTheAuthorsFRGB) {
  Trial mine(example("F-RGB-15", 3000));
  TrialConfig builtin = example("F-RGB-15", 3000);
  builtin.condition = "F-RGB";
  Trial theirs(builtin);
  while (!mine.finished()) {
    mine.step();
    theirs.step();
    if (!mine.last().bootstrap) {
      EXPECT_EQ(mine.last().production.goal.size(), 15u);
    }
    ASSERT_EQ(mine.last().production.motor, theirs.last().production.motor);
  }
  EXPECT_EQ(mine.tables().exploration.back().cells, theirs.tables().exploration.back().cells);
  EXPECT_EQ(mine.resolved_json()["architecture"]["modules"][0]["output_columns"], "1-15");
}

TEST(ConditionExamples, MoreNoiseScalesTheNoiseOfEachCommandAndIsRecorded) {
  // The example with sigma 0.05, H1 (0.01), and the same with no noise (the
  // nearest neighbour's command itself): the same seed makes the same
  // choices and normal draws at the first iterations after the bootstrap,
  // so each command is x + sigma * 2 * n (a motor dimension's range is 2).
  TrialConfig more = example("H1-more-noise", 50);
  more.profile = "paper";
  TrialConfig study = more;
  study.condition = "H1";
  TrialConfig none = more;
  const std::string quiet = ::testing::TempDir() + "/H1-no-noise.toml";
  {
    std::ifstream in(more.condition);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    text.replace(text.find("exploration_noise = 0.05"), 24, "exploration_noise = 0.0");
    text.replace(text.find("architecture = \"hierarchy\""), 26,
                 "architecture = \"" + sim::assets_dir() + "/architectures/hierarchy.toml\"");
    std::ofstream(quiet) << text;
  }
  none.condition = quiet;
  Trial a(more), b(study), c(none);
  EXPECT_EQ(a.resolved_json()["exploration_noise"], 0.05);
  EXPECT_EQ(a.resolved_json()["condition_learning"], (nlohmann::json{{"exploration_noise", 0.05}}));
  EXPECT_EQ(b.resolved_json()["exploration_noise"], 0.01);
  EXPECT_NE(a.resolved_json()["condition_fingerprint"], b.resolved_json()["condition_fingerprint"]);
  int compared = 0;
  while (!a.finished()) {
    a.step();
    b.step();
    c.step();
    const auto& ma = a.last().production.motor;
    const auto& mb = b.last().production.motor;
    const auto& mc = c.last().production.motor;
    if (a.last().bootstrap) {
      ASSERT_EQ(ma, mb);  // random commands: the knob does not touch them
      continue;
    }
    if (a.last().iteration > 1) break;  // later, what each learnt differs
    for (std::size_t j = 0; j < ma.size(); ++j) {
      if (std::abs(ma[j]) >= 1 || std::abs(mb[j]) >= 1) continue;  // clipped
      EXPECT_NEAR(ma[j] - mc[j], 5 * (mb[j] - mc[j]), 1e-12) << j;
      EXPECT_NE(ma[j], mb[j]);
      ++compared;
    }
  }
  EXPECT_GT(compared, 6);
  // The rest of the trials differ too: every main iteration's command.
  int same = 0;
  while (!a.finished()) {
    a.step();
    b.step();
    same += a.last().production.motor == b.last().production.motor;
  }
  EXPECT_EQ(same, 0);
}

TEST(ConditionExamples, TheBootstrapLengthIsAKnob) {
  for (int n : {0, 10}) {
    SCOPED_TRACE(n);
    const std::string path = ::testing::TempDir() + "/H1-bootstrap-" + std::to_string(n) + ".toml";
    std::ofstream(path) << "description = \"H1, bootstrap " << n << "\"\narchitecture = \""
                        << sim::assets_dir()
                        << "/architectures/hierarchy.toml\"\nmodule_choice = \"epsilon-prop\"\n"
                           "[learning]\nbootstrap_iterations = "
                        << n << "\n";
    TrialConfig config = example("H1-more-noise", 300);
    config.condition = path;
    Trial t(config);
    EXPECT_EQ(t.bootstrap(), n);
    EXPECT_EQ(t.total(), 300 + n);
    int bootstrap = 0;
    while (!t.finished()) {
      t.step();
      bootstrap += t.last().bootstrap;
    }
    EXPECT_EQ(bootstrap, n);
    const TrialTables& tab = t.tables();
    ASSERT_GE(tab.exploration.size(), 2u);
    EXPECT_EQ(tab.exploration.front().iteration, 0);  // iteration 0's rows, bootstrap or not
    EXPECT_EQ(tab.interests.front().iteration, 0);
    EXPECT_EQ(tab.exploration.back().iteration, 300);
    EXPECT_EQ(tab.babbling.size(), 300u);
    EXPECT_EQ(t.resolved_json()["bootstrap_iterations"], n);
    if (n == 0) {
      EXPECT_EQ(tab.exploration.front().cells[0], 0);  // nothing reached before the first
      EXPECT_TRUE(tab.behaviours.front().bootstrap == false);
    }
  }
}

}  // namespace
}  // namespace tooluse::learning
