// A goal set file (learning/evaluation/test_goal_set.h): its keys and
// points, its space resolved against the study's layout and architecture,
// and, when it holds few enough goals, a trial evaluated on it at 0 and 5
// iterations by both answer rules, as `tooluse run --evaluate-at` does.
#include "core/error.h"
#include "fuzz_support.h"
#include "learning/evaluation/competence_evaluation.h"
#include "learning/experiment/trial.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tooluse;
  const std::string path = fuzz::write_file("goals.toml", data, size);
  try {
    auto set = learning::load_test_goal_set(path);
    learning::TrialConfig c;
    c.iterations = 5;
    learning::Trial trial(c);
    learning::resolve_goal_space(*set, *trial.condition().graph, trial.environment().layout(),
                                 trial.environment().motor_dims());
    learning::EvaluationPlan plan;
    plan.at = {0, 5};
    plan.sets = {set};
    plan.rules = {learning::AnswerRule::exploit, learning::AnswerRule::dataset};
    if (set->points.size() <= 200) {
      trial.evaluate(plan);
      while (!trial.finished()) trial.step();
      trial.evaluation()->describe().dump();
    }
  } catch (const core::InputError&) {
  }
  return 0;
}
