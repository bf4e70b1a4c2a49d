#include "learning/experiment/run_evaluation.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "core/error.h"
#include "learning/experiment/experiment.h"
#include "tests/tree_snapshot.h"

namespace tooluse::learning {
namespace {

namespace fs = std::filesystem;
using test_tree::tree_snapshot;

fs::path fresh(const std::string& name) {
  fs::path p = fs::path(::testing::TempDir()) / ("run_evaluation_test_" + name);
  fs::remove_all(p);
  return p;
}

EvaluationPlan plan(std::vector<std::int64_t> at) {
  EvaluationPlan p;
  p.at = std::move(at);
  p.rules = {AnswerRule::exploit, AnswerRule::dataset};
  return p;
}

RunOptions options(const fs::path& out, const std::string& condition, bool evaluate) {
  RunOptions o;
  o.trial.condition = condition;
  o.trial.iterations = 2000;
  o.trial.seed = 3;
  o.trial.measure_every = 500;
  o.checkpoint_every = 300;
  o.out = out;
  if (evaluate) o.evaluation = plan({0, 1000, 2000});
  return o;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

std::string error_of(const RunEvaluationOptions& o) {
  try {
    evaluate_run(o);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

// The run's own files, with and without evaluation, and the evaluation of
// a run after the fact, which gives the numbers written during it.
TEST(RunEvaluation, AfterTheFactGivesTheNumbersOfTheRun) {
  for (const char* condition : {"H1", "H0-GB"}) {
    SCOPED_TRACE(condition);
    const fs::path with = fresh(std::string("with_") + condition);
    const fs::path without = fresh(std::string("without_") + condition);
    run_experiment(options(with, condition, true));
    run_experiment(options(without, condition, false));
    for (const auto& e : fs::directory_iterator(without)) {
      const std::string name = e.path().filename().string();
      if (name == "provenance.json") continue;
      EXPECT_EQ(slurp(with / name), slurp(e.path())) << name;
    }
    ASSERT_TRUE(fs::exists(with / "competence.csv"));
    EXPECT_FALSE(fs::exists(without / "competence.csv"));
    RunEvaluationOptions e;
    e.run = without;
    e.plan = plan({0, 1000, 2000});
    const RunEvaluationResult r = evaluate_run(e);
    EXPECT_FALSE(r.already_written);
    EXPECT_EQ(slurp(without / "competence.csv"), slurp(with / "competence.csv"));
    EXPECT_EQ(slurp(without / "competence.json"), slurp(with / "competence.json"));
    // Again: nothing to do.
    EXPECT_TRUE(evaluate_run(e).already_written);
  }
}

TEST(RunEvaluation, AResumedRunWritesTheSameRows) {
  const fs::path whole = fresh("whole"), killed = fresh("killed");
  run_experiment(options(whole, "H1", true));
  RunOptions o = options(killed, "H1", true);
  o.stop_after = 1400;  // as if killed between two checkpoints
  run_experiment(o);
  o.stop_after = 0;
  o.resume = true;
  EXPECT_GT(run_experiment(o).resumed_from, 0);
  EXPECT_EQ(slurp(killed / "competence.csv"), slurp(whole / "competence.csv"));
}

TEST(RunEvaluation, AFinishedRunResumedWithAnEvaluationIsEvaluated) {
  const fs::path out = fresh("finished_then");
  run_experiment(options(out, "H1", false));
  RunOptions o = options(out, "H1", true);
  o.resume = true;
  const RunResult r = run_experiment(o);
  EXPECT_TRUE(r.already_complete);
  EXPECT_TRUE(r.evaluated_after);
  const fs::path ref = fresh("finished_ref");
  run_experiment(options(ref, "H1", true));
  EXPECT_EQ(slurp(out / "competence.csv"), slurp(ref / "competence.csv"));
}

TEST(RunEvaluation, WhatCannotBeEvaluatedIsRefusedAndNothingWritten) {
  const fs::path unfinished = fresh("unfinished");
  RunOptions o = options(unfinished, "H1", false);
  o.stop_after = 700;
  run_experiment(o);
  RunEvaluationOptions e;
  e.run = unfinished;
  e.plan = plan({0, 1000});
  auto before = tree_snapshot(unfinished);
  EXPECT_NE(error_of(e).find("is unfinished"), std::string::npos) << error_of(e);
  EXPECT_EQ(tree_snapshot(unfinished), before);

  const fs::path done = fresh("done");
  run_experiment(options(done, "H1", false));
  before = tree_snapshot(done);
  e.run = done;
  e.plan = plan({0, 3000});
  EXPECT_EQ(error_of(e), "--evaluate-at: 3000 is beyond the run's 2000 iterations");
  EXPECT_EQ(tree_snapshot(done), before);

  // A table that is not what the configuration gives: not this run's models.
  {
    std::ofstream f(done / "babbling.csv", std::ios::app);
    f << "2001,mod1\n";
  }
  before = tree_snapshot(done);
  e.plan = plan({0, 1000});
  EXPECT_NE(error_of(e).find("its babbling.csv differs"), std::string::npos) << error_of(e);
  EXPECT_EQ(tree_snapshot(done), before);

  e.run = fresh("nothing");
  fs::create_directories(e.run);
  EXPECT_NE(error_of(e).find("holds no config.json"), std::string::npos);
}

TEST(RunEvaluation, AFileItDidNotWriteIsNotReplaced) {
  const fs::path done = fresh("foreign");
  run_experiment(options(done, "H1", false));
  std::ofstream(done / "competence.csv") << "my own notes\n";
  const auto before = tree_snapshot(done);
  RunEvaluationOptions e;
  e.run = done;
  e.plan = plan({0});
  EXPECT_NE(error_of(e).find("is not a competence table tooluse wrote"), std::string::npos)
      << error_of(e);
  EXPECT_EQ(tree_snapshot(done), before);
}

}  // namespace
}  // namespace tooluse::learning
