#pragma once
// Competence on test goals during a trial (docs/competence.md): at each
// checkpoint, every goal of every set is answered by the learner as it is
// then (goal_answer.h), the answer executed in an environment of the
// evaluation's own, and the distance from the goal to what it reached
// recorded. Nothing is drawn from the trial's random stream, nothing is
// stored in a model and no interest changes: the trial's own files are the
// same with and without it.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "learning/agents/agent.h"
#include "learning/agents/condition.h"
#include "learning/evaluation/goal_answer.h"
#include "learning/evaluation/test_goal_set.h"
#include "sim/environment.h"

namespace tooluse::learning {

// What to evaluate, as the command line says it.
struct EvaluationPlan {
  std::vector<std::int64_t> at;  // main iterations, ascending and distinct (0: after the bootstrap)
  // The sets; empty: the shipped ones (default_test_goal_sets()) that the
  // condition can be asked.
  std::vector<std::shared_ptr<const TestGoalSet>> sets;
  // The answer rules, each a row per goal (competence.csv's `answer`).
  std::vector<AnswerRule> rules{AnswerRule::exploit};
  std::string option = "--evaluate-at";  // the checkpoints' option, for messages
};

// "0,25000,50000": InputError naming `option` on anything else than
// ascending distinct non-negative integers.
std::vector<std::int64_t> parse_checkpoints(std::string_view text, std::string_view option);
// "object,mine.toml": each a shipped set's name or a file.
std::vector<std::shared_ptr<const TestGoalSet>> load_goal_sets(std::string_view list);
// "exploit,dataset": distinct rules, in the order given.
std::vector<AnswerRule> parse_answer_rules(std::string_view list);

struct CompetenceRow {
  std::int64_t iteration = 0;
  std::uint32_t set = 0;  // index into the sets evaluated
  std::uint32_t goal = 0;
  AnswerRule rule = AnswerRule::exploit;
  double error = 0;
  std::int16_t module = -1;  // -1 none, else a module index (the dataset: 0)
  std::int16_t tool = -1;    // the module chosen among several (its input: the tool), -1 none
};

class CompetenceEvaluation {
 public:
  // Checks the plan against the trial: a checkpoint beyond `iterations`, a
  // set whose space the run does not have, or (a set given by name or file)
  // that no module of the condition can be asked by the exploit rule:
  // InputError. A shipped set the condition's modules cannot be asked is
  // left out of that rule and said (not_evaluated()).
  CompetenceEvaluation(const EvaluationPlan& plan, const Condition& condition,
                       const sim::Environment& environment, const Agent& agent,
                       std::int64_t iterations);
  ~CompetenceEvaluation();

  // Every iteration, bootstrap included, in order (the dataset rule's data).
  void observe(std::span<const double> motor, std::span<const double> sensory);
  // After `main_iteration` main iterations: the goals' rows if it is a
  // checkpoint (each once).
  void reached(std::int64_t main_iteration);

  const std::vector<CompetenceRow>& rows() const { return rows_; }
  // competence.csv's text and competence.json's contents.
  void write_csv(std::ostream& out) const;
  nlohmann::json describe() const;
  // Shipped sets left out, each with the reason.
  const std::vector<std::string>& not_evaluated() const { return not_evaluated_; }

 private:
  struct Set;
  EvaluationPlan plan_;
  ModuleView view_;
  std::vector<std::string> module_names_;
  std::vector<std::string> tool_names_;  // per module: its input space, the tool it stands for
  sim::Environment environment_;
  std::vector<std::unique_ptr<Set>> sets_;
  std::vector<std::string> not_evaluated_;
  std::size_t next_ = 0;  // the next checkpoint
  std::vector<CompetenceRow> rows_;
  sim::Outcome outcome_;
  std::vector<double> scratch_;
};

}  // namespace tooluse::learning
