#include "learning/evaluation/goal_answer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "learning/agents/hierarchical_agent.h"
#include "learning/experiment/trial.h"

namespace tooluse::learning {
namespace {

TrialConfig config(const std::string& condition, std::int64_t n, std::uint64_t seed = 5) {
  TrialConfig c;
  c.condition = condition;
  c.iterations = n;
  c.seed = seed;
  return c;
}

Trial& stepped(Trial& t, std::int64_t to) {
  while (t.completed() < to) t.step();
  return t;
}

SpaceDef space(const Trial& t, const std::string& name) {
  return resolve_space(*t.condition().graph, t.environment().layout(),
                       t.environment().motor_dims(), name, 0);
}

TEST(GoalAnswer, AnswerRulesHaveNames) {
  EXPECT_EQ(parse_answer_rule("exploit"), AnswerRule::exploit);
  EXPECT_EQ(to_string(AnswerRule::dataset), "dataset");
  EXPECT_THROW(parse_answer_rule("greedy"), core::InputError);
}

TEST(GoalAnswer, TheModulesWhoseOutputHoldsTheSpaceAnswer) {
  Trial h(config("H1", 10));
  const ModuleView v = module_view(h.agent());
  ASSERT_EQ(v.modules.size(), 6u);
  EXPECT_EQ(modules_answering(v, space(h, "object")), (std::vector<int>{2, 5}));  // mod3, mod6
  EXPECT_EQ(modules_answering(v, space(h, "hand")), (std::vector<int>{0}));
  EXPECT_TRUE(modules_answering(v, space(h, "sensory")).empty());
  Trial f(config("H0-GB", 10));
  const ModuleView fv = module_view(f.agent());
  EXPECT_EQ(modules_answering(fv, space(f, "object")), (std::vector<int>{0}));
}

// A goal the trial reached is reached again: the answer is the stored
// command of that outcome, executed in a deterministic engine.
TEST(GoalAnswer, AReachedGoalIsReachedExactly) {
  // (H0-MB keeps no model: competence_evaluation_test.cc.)
  for (const char* condition : {"H1", "H0-GB", "H0-TR"}) {
    SCOPED_TRACE(condition);
    Trial t(config(condition, 3000));
    stepped(t, 3100);
    const SpaceDef hand = space(t, "hand");
    std::vector<double> scratch;
    const auto values = hand.values(t.last().production.motor, t.last().sensory, scratch);
    const std::vector<double> goal(values.begin(), values.end());
    const ModuleView v = module_view(t.agent());
    ExploitAnswer exploit(v, hand, t.environment().motor_dims());
    GoalAnswer a;
    exploit.answer(goal, a);
    EXPECT_EQ(a.module, 0);
    EXPECT_EQ(a.tool, -1);
    sim::Environment env(t.environment().shared_profile(), t.environment().engine());
    const sim::Outcome o = env.execute(a.motor);
    EXPECT_EQ(distance(goal, hand.values(a.motor, o.sensory, scratch)), 0.0);
  }
}

TEST(GoalAnswer, AnsweringDrawsNothingAndChangesNoModel) {
  Trial a(config("H1", 4000)), b(config("H1", 4000));
  stepped(a, 2000);
  stepped(b, 2000);
  {
    const ModuleView v = module_view(a.agent());
    ExploitAnswer object(v, space(a, "object"), 12), hand(v, space(a, "hand"), 12);
    GoalAnswer out;
    for (int i = 0; i < 50; ++i) {
      object.answer(std::vector<double>{-1.0 + i * 0.04, 0.3}, out);
      hand.answer(std::vector<double>(9, 0.01 * i), out);
    }
  }
  while (!a.finished()) a.step(), b.step();
  std::ostringstream sa, sb;
  a.save_state(sa);
  b.save_state(sb);
  EXPECT_EQ(sa.str(), sb.str());
  EXPECT_EQ(a.tables().exploration.back().cells, b.tables().exploration.back().cells);
  EXPECT_EQ(a.tables().babbling, b.tables().babbling);
}

TEST(GoalAnswer, TheToolIsTheModuleThatReachedNearest) {
  Trial t(config("H1", 60000, 1));  // a trial in which both sticks moved the sphere
  stepped(t, 60100);
  const ModuleView v = module_view(t.agent());
  const SpaceDef object = space(t, "object");
  ExploitAnswer exploit(v, object, 12);
  // Goals: some outcomes each tool reached (the sphere moved), and points between.
  std::vector<std::vector<double>> goals;
  for (int m : {2, 5}) {
    const NearestNeighbourModel& model = v.modules[m]->model;
    for (std::size_t i = 0, taken = 0; i < model.size() && taken < 15; ++i) {
      const std::vector<double> y = model.y(i);
      if (std::abs(y[0]) > 1e-6 || std::abs(y[1] - 1.2) > 1e-6) goals.push_back(y), ++taken;
    }
  }
  for (int i = 0; i < 20; ++i) goals.push_back({-1.2 + 0.12 * i, 0.2 + 0.05 * i});
  int by_stick2 = 0;
  for (const auto& goal : goals) {
    GoalAnswer a;
    exploit.answer(goal, a);
    ASSERT_TRUE(a.module == 2 || a.module == 5) << a.module;
    EXPECT_EQ(a.tool, a.module);
    const int other = a.module == 2 ? 5 : 2;
    const auto mine = v.modules[a.module]->model.nearest_output_distance(goal);
    const auto theirs = v.modules[other]->model.nearest_output_distance(goal);
    ASSERT_TRUE(mine);
    if (theirs) {
      EXPECT_LE(*mine, *theirs);
    }
    by_stick2 += a.module == 5;
  }
  ASSERT_GT(goals.size(), 20u);
  EXPECT_GT(by_stick2, 0);  // both tools answer some goals in this trial
  EXPECT_LT(by_stick2, static_cast<int>(goals.size()));
}

TEST(GoalAnswer, WithoutDataTheRestCommandAnswers) {
  sim::Environment env(sim::load_profile("paper"), sim::EngineKind::analytic);
  DatasetAnswer d(sensory_space(env.layout(), "object"), 12);
  GoalAnswer a;
  d.answer(std::vector<double>{0.5, 0.5}, a);
  EXPECT_EQ(a.module, -1);
  EXPECT_EQ(a.motor, std::vector<double>(12, 0.0));
  // Of two iterations with one outcome, the first one's command answers.
  const std::vector<double> m1(12, 0.1), m2(12, 0.2);
  const sim::Outcome o = env.execute(std::vector<double>(12, 0.0));
  d.observe(m1, o.sensory);
  d.observe(m2, o.sensory);
  d.answer(std::vector<double>{0.5, 0.5}, a);
  EXPECT_EQ(a.module, 0);
  EXPECT_EQ(a.motor, m1);
}

}  // namespace
}  // namespace tooluse::learning
