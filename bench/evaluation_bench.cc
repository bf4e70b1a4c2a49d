// Competence on test goals (learning/evaluation/): the cost of one
// checkpoint of a set of 1000 goals, against the trial it measures. An H1
// trial is run to 300 000 iterations once; each benchmark iteration then
// evaluates one checkpoint from scratch: the answering modules' outcomes
// indexed on the goals' columns (a whole run's catching up at once), 1000
// answers and 1000 executions. Figures in docs/benchmarks.md, section
// "Competence on test goals". BM_TrialEvaluated: whole trials with and
// without it.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "learning/evaluation/competence_evaluation.h"
#include "learning/experiment/trial.h"

namespace {

using namespace tooluse::learning;

Trial& trained(const char* condition) {
  static std::map<std::string, std::unique_ptr<Trial>> cache;
  auto& t = cache[condition];
  if (!t) {
    TrialConfig c;
    c.condition = condition;
    c.iterations = 300000;
    c.seed = 0;
    t = std::make_unique<Trial>(c);
    while (!t->finished()) t->step();
  }
  return *t;
}

void BM_CompetenceCheckpoint(benchmark::State& state, const char* condition, const char* set) {
  Trial& t = trained(condition);
  EvaluationPlan plan;
  plan.at = {300000};
  plan.sets = load_goal_sets(set);
  for (auto _ : state) {
    CompetenceEvaluation e(plan, t.condition(), t.environment(), t.agent(), 300000);
    e.reached(300000);
    benchmark::DoNotOptimize(e.rows().back().error);
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}

BENCHMARK_CAPTURE(BM_CompetenceCheckpoint, H1_object, "H1", "object")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CompetenceCheckpoint, H1_hand, "H1", "hand")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CompetenceCheckpoint, H0_GB_object, "H0-GB", "object")
    ->Unit(benchmark::kMillisecond);

// A whole 300 000-iteration H1 trial, without and with competence at five
// checkpoints (0, 75 000, ..., 300 000) of a shipped set, or both: the
// difference is what the evaluation costs, incremental indexing included.
void BM_TrialEvaluated(benchmark::State& state, const char* sets) {
  for (auto _ : state) {
    TrialConfig c;
    c.condition = "H1";
    c.iterations = 300000;
    c.seed = 0;
    Trial t(c);
    if (*sets) {
      EvaluationPlan plan;
      plan.at = {0, 75000, 150000, 225000, 300000};
      plan.sets = load_goal_sets(sets);
      t.evaluate(plan);
    }
    while (!t.finished()) t.step();
    benchmark::DoNotOptimize(t.tables().exploration.back().cells[0]);
  }
}

BENCHMARK_CAPTURE(BM_TrialEvaluated, none, "")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_TrialEvaluated, object, "object")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_TrialEvaluated, hand, "hand")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_TrialEvaluated, object_hand, "object,hand")
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
