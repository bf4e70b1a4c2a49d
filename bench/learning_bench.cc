// Learning benchmarks: iterations per second of whole trials (analytic
// engine). Figures in docs/benchmarks.md, section "Learning".
#include <benchmark/benchmark.h>

#include "learning/experiment/trial.h"

namespace {

void BM_Trial(benchmark::State& state, const char* condition) {
  for (auto _ : state) {
    tooluse::learning::TrialConfig c;
    c.condition = condition;
    c.iterations = state.range(0);
    c.seed = 1;
    tooluse::learning::Trial t(c);
    while (!t.finished()) t.step();
    benchmark::DoNotOptimize(t.tables().exploration.back().cells[0]);
  }
  state.SetItemsProcessed(state.iterations() * (state.range(0) + 100));
}

BENCHMARK_CAPTURE(BM_Trial, H0_MB, "H0-MB")->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Trial, H0_GB, "H0-GB")->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Trial, H0_TR, "H0-TR")->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Trial, H1, "H1")->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Trial, H1_CL, "H1-CL")->Arg(20000)->Unit(benchmark::kMillisecond);

}  // namespace
