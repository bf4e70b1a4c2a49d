#include "learning/evaluation/competence_evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "learning/experiment/trial.h"

namespace tooluse::learning {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TrialConfig config(const std::string& condition, std::int64_t n, const std::string& profile = "paper") {
  TrialConfig c;
  c.profile = profile;
  c.condition = condition;
  c.iterations = n;
  c.seed = 9;
  return c;
}

EvaluationPlan plan(std::vector<std::int64_t> at, const std::string& sets = "",
                    std::vector<AnswerRule> rules = {AnswerRule::exploit}) {
  EvaluationPlan p;
  p.at = std::move(at);
  if (!sets.empty()) p.sets = load_goal_sets(sets);
  p.rules = std::move(rules);
  return p;
}

TEST(CompetenceEvaluation, CheckpointsAreAscendingNonNegativeIntegers) {
  EXPECT_EQ(parse_checkpoints("0,25000,100000", "--at"), (std::vector<std::int64_t>{0, 25000, 100000}));
  EXPECT_EQ(error_of([] { parse_checkpoints("0,100,50", "--at"); }),
            "--at: the iterations must be ascending and distinct (50 after 100)");
  EXPECT_EQ(error_of([] { parse_checkpoints("0,-5", "--at"); }),
            "--at: '-5' is not a number of iterations (a list such as 0,25000,50000)");
  EXPECT_NE(error_of([] { parse_checkpoints("0,,5", "--at"); }), "");
  EXPECT_NE(error_of([] { parse_checkpoints("1e4", "--at"); }), "");
  EXPECT_NE(error_of([] { parse_answer_rules("exploit,exploit"); }).find("given twice"),
            std::string::npos);
}

TEST(CompetenceEvaluation, ACheckpointBeyondTheRunIsRefused) {
  Trial t(config("H1", 1000));
  EXPECT_EQ(error_of([&] { t.evaluate(plan({0, 1500})); }),
            "--evaluate-at: 1500 is beyond the run's 1000 iterations");
}

TEST(CompetenceEvaluation, OneRowPerCheckpointSetRuleAndGoal) {
  Trial t(config("H1", 1000));
  t.evaluate(plan({0, 500, 1000}, "object,hand", {AnswerRule::exploit, AnswerRule::dataset}));
  while (!t.finished()) t.step();
  const auto& rows = t.evaluation()->rows();
  ASSERT_EQ(rows.size(), 3u * 2 * 2 * 1000);
  EXPECT_EQ(rows.front().iteration, 0);
  EXPECT_EQ(rows.back().iteration, 1000);
  EXPECT_EQ(rows[1000].rule, AnswerRule::dataset);
  EXPECT_EQ(rows[2000].set, 1u);
  std::ostringstream csv;
  t.evaluation()->write_csv(csv);
  const std::string text = csv.str();
  EXPECT_EQ(text.substr(0, text.find('\n')), "iteration,set,space,goal,answer,error,module,tool");
  EXPECT_NE(text.find("\n500,hand,hand_end,0,exploit,"), std::string::npos);
  const nlohmann::json d = t.evaluation()->describe();
  EXPECT_EQ(d["evaluate_at"], nlohmann::json({0, 500, 1000}));
  EXPECT_EQ(d["sets"][0]["name"], "object");
  EXPECT_EQ(d["sets"][1]["columns"], nlohmann::json({"hand_x_37", "hand_y_37"}));
}

// Bootstrap-free conditions are evaluated at 0 before their first iteration.
TEST(CompetenceEvaluation, WithoutABootstrapCheckpointZeroIsBeforeTheFirstIteration) {
  const std::string file = ::testing::TempDir() + "/H1-no-bootstrap.toml";
  std::ofstream(file) << "description = \"H1 without bootstrap\"\narchitecture = \"hierarchy\"\n"
                         "module_choice = \"epsilon-prop\"\nepsilon = 0.1\n"
                         "[learning]\nbootstrap_iterations = 0\n";
  Trial t(config(file, 200));
  ASSERT_EQ(t.bootstrap(), 0);
  t.evaluate(plan({0, 200}, "object"));
  while (!t.finished()) t.step();
  const auto& rows = t.evaluation()->rows();
  ASSERT_EQ(rows.size(), 2000u);
  EXPECT_EQ(rows.front().module, -1);  // nothing learnt: the rest command
}

TEST(CompetenceEvaluation, TheTrialIsTheSameWithAndWithoutIt) {
  for (const char* condition : {"H1", "H0-TR", "H1-CL"}) {
    SCOPED_TRACE(condition);
    Trial a(config(condition, 1500)), b(config(condition, 1500));
    a.evaluate(plan({0, 700, 1500}, "", {AnswerRule::exploit, AnswerRule::dataset}));
    while (!a.finished()) a.step(), b.step();
    std::ostringstream sa, sb;
    a.save_state(sa);
    b.save_state(sb);
    EXPECT_EQ(sa.str(), sb.str());
    EXPECT_EQ(a.tables().babbling, b.tables().babbling);
    EXPECT_EQ(a.tables().sphere_positions.size(), b.tables().sphere_positions.size());
  }
}

// A motor babbler keeps no model; asked, it answers as the one it would
// have (every iteration's outcome): the dataset rule's answers.
TEST(CompetenceEvaluation, AMotorBabblerAnswersFromWhatItDid) {
  Trial t(config("H0-MB", 2000));
  t.evaluate(plan({0, 2000}, "object,hand", {AnswerRule::exploit, AnswerRule::dataset}));
  while (!t.finished()) t.step();
  const auto& rows = t.evaluation()->rows();
  ASSERT_EQ(rows.size(), 8000u);
  for (std::size_t i = 0; i < rows.size(); i += 2000) {
    for (std::size_t g = 0; g < 1000; ++g) {
      ASSERT_EQ(rows[i + g].rule, AnswerRule::exploit);
      ASSERT_EQ(rows[i + g].module, 0);
      ASSERT_EQ(rows[i + g].error, rows[i + 1000 + g].error) << i << " " << g;
    }
  }
}

TEST(CompetenceEvaluation, AShippedSetNoModuleHoldsIsLeftOutAndSaid) {
  Trial t(config("F-RGB", 300, "cogsci2016"));
  t.evaluate(plan({300}));
  ASSERT_EQ(t.evaluation()->not_evaluated().size(), 1u);
  EXPECT_NE(t.evaluation()->not_evaluated()[0].find("the set 'object'"), std::string::npos);
  Trial given(config("F-RGB", 300, "cogsci2016"));
  EXPECT_NE(error_of([&] { given.evaluate(plan({300}, "object")); }).find("flat-hand-stick1"),
            std::string::npos);
  // The trial's data hold the object even where no module does.
  Trial data(config("F-RGB", 300, "cogsci2016"));
  data.evaluate(plan({300}, "object", {AnswerRule::dataset}));
  while (!data.finished()) data.step();
  EXPECT_EQ(data.evaluation()->rows().size(), 1000u);
}

// A module learning with LWLR answers by its own optimisation: a flat one
// on the hand's final position (two of its output's columns), a hierarchy
// whose two lowest modules are LWLR on the object through mod3 (nearest
// neighbour) down to them. The trial is the same with and without the
// evaluation.
TEST(CompetenceEvaluation, LwlrModulesAnswerByTheirOptimisation) {
  const std::string dir = std::string(TOOLUSE_SOURCE_DIR) + "/tests/data/conditions/lwlr/";
  Trial flat(config(dir + "F-LWLR.toml", 300)), alone(config(dir + "F-LWLR.toml", 300));
  flat.evaluate(plan({0, 300}, "hand", {AnswerRule::exploit, AnswerRule::dataset}));
  EXPECT_TRUE(flat.evaluation()->not_evaluated().empty());
  while (!flat.finished()) flat.step(), alone.step();
  std::ostringstream sa, sb;
  flat.save_state(sa);
  alone.save_state(sb);
  EXPECT_EQ(sa.str(), sb.str());
  const auto& rows = flat.evaluation()->rows();
  ASSERT_EQ(rows.size(), 4000u);  // 2 checkpoints x 2 rules x 1000 goals
  int better = 0;
  for (std::size_t g = 0; g < 1000; ++g) {
    EXPECT_EQ(rows[g].module, 0);  // checkpoint 0 comes after the bootstrap
    const CompetenceRow& exploit = rows[2000 + g];
    const CompetenceRow& dataset = rows[3000 + g];
    ASSERT_EQ(exploit.rule, AnswerRule::exploit);
    ASSERT_EQ(dataset.rule, AnswerRule::dataset);
    EXPECT_EQ(exploit.module, 0);
    ASSERT_TRUE(std::isfinite(exploit.error));
    better += exploit.error < dataset.error;
  }
  // The optimisation moves the answer off the stored inputs: it differs
  // from the nearest stored one for most goals (it is better for some).
  EXPECT_GT(better, 100);

  Trial h(config(dir + "H-LWLR.toml", 600));
  h.evaluate(plan({600}, "object", {AnswerRule::exploit}));
  while (!h.finished()) h.step();
  int through_stick1 = 0;
  for (const CompetenceRow& r : h.evaluation()->rows()) {
    ASSERT_TRUE(std::isfinite(r.error));
    through_stick1 += r.module == 2;  // mod3: the object by stick 1, above mod2 and mod1
  }
  EXPECT_EQ(h.evaluation()->rows().size(), 1000u);
  EXPECT_GT(through_stick1, 0);
}

}  // namespace
}  // namespace tooluse::learning
