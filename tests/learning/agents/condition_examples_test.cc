// The shipped example conditions (assets/examples/conditions): for one seed,
// the module set, the goal dimensions and the learners of every iteration
// are what their files say.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace tooluse::learning
