// Learning benchmarks: iterations per second of whole trials (analytic
// engine). Figures in docs/benchmarks.md, section "Learning".
#include <benchmark/benchmark.h>

#include <vector>

#include "bench/trial_outcomes.h"
#include "learning/experiment/trial.h"
#include "learning/models/nearest_index.h"
#include "learning/models/random.h"
#include "learning/models/row_distances.h"
#include "learning/models/space.h"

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

// The nearest-neighbour index alone (learning/models/nearest_index.h): the
// outcomes of a real trial's first 100 000 iterations in one space, indexed
// as a model indexes its outputs (deduplicated), then queried at uniform
// goals of that space, as an inverse is. Figures in docs/benchmarks.md,
// section "Learning: the nearest-neighbour index".
namespace {

using tooluse::bench::SpaceData;
using tooluse::bench::space_data;

tooluse::learning::NearestIndex build_index(const SpaceData& d) {
  tooluse::learning::NearestIndex index(d.space.size, /*deduplicate=*/true);
  for (std::size_t i = 0; i < d.count; ++i) {
    index.add({d.points.data() + i * d.space.size, std::size_t(d.space.size)});
  }
  return index;
}

// Adding every outcome: hashing, bucketing, tree merges.
void BM_NearestIndexAdd(benchmark::State& state, const char* condition, const char* space) {
  const SpaceData& d = space_data(condition, space);
  for (auto _ : state) {
    tooluse::learning::NearestIndex index = build_index(d);
    benchmark::DoNotOptimize(index.distinct());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(d.count));
}

// nearest_distinct() at 4096 uniform goals of the space, cycled.
void BM_NearestIndexQuery(benchmark::State& state, const char* condition, const char* space) {
  const SpaceData& d = space_data(condition, space);
  const tooluse::learning::NearestIndex index = build_index(d);
  tooluse::learning::Random random(7);
  std::vector<std::vector<double>> goals(4096);
  for (auto& g : goals) random.uniform_in(d.space.bounds, g);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(index.nearest_distinct(goals[i++ % goals.size()]));
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["distinct"] = static_cast<double>(index.distinct());
  state.counters["buckets"] = static_cast<double>(index.stats().buckets);
}

// The scans' kernel alone (learning/models/row_distances.h): a leaf of 64
// rows of `dims` values in blocks of four, in cache, against a query; the
// plain C++ kernel (`scalar`) and what squared_distances_below() runs on
// this machine (four AVX2 lanes where it has them; the label says which).
void BM_SquaredDistances(benchmark::State& state, bool scalar) {
  const auto dims = static_cast<std::size_t>(state.range(0));
  constexpr std::size_t kRows = 64;
  std::vector<double> rows(kRows * dims), query(dims, 2.0), out(kRows);
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = double(i % 97) / 97.0;
  tooluse::learning::to_blocks(rows.data(), kRows, dims);
  constexpr std::size_t kBlocks = kRows / tooluse::learning::kBlockRows;
  for (auto _ : state) {
    if (scalar) {
      benchmark::DoNotOptimize(tooluse::learning::squared_distances_below_scalar(
          query.data(), rows.data(), kBlocks, dims, 1.0, out.data()));
    } else {
      benchmark::DoNotOptimize(tooluse::learning::squared_distances_below(
          query.data(), rows.data(), kBlocks, dims, 1.0, out.data()));
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kRows);  // rows
  if (!scalar) {
    state.SetLabel(tooluse::learning::squared_distances_vectorised() ? "avx2" : "scalar");
  }
}

BENCHMARK_CAPTURE(BM_SquaredDistances, scalar, true)->Arg(2)->Arg(6)->Arg(9)->Arg(25);
BENCHMARK_CAPTURE(BM_SquaredDistances, dispatched, false)->Arg(2)->Arg(6)->Arg(9)->Arg(25);

BENCHMARK_CAPTURE(BM_NearestIndexAdd, H1_hand, "H1", "hand")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_NearestIndexAdd, H1_stick1, "H1", "stick1")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_NearestIndexAdd, H0_GB_sensory, "H0-GB", "sensory")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_NearestIndexQuery, H1_hand, "H1", "hand")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_NearestIndexQuery, H1_stick1, "H1", "stick1")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_NearestIndexQuery, H0_GB_sensory, "H0-GB", "sensory")
    ->Unit(benchmark::kMicrosecond);

}  // namespace
