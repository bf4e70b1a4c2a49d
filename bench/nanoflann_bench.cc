// The nearest-neighbour index beside nanoflann 1.4, the library it replaced
// (README, "Layout"), so that the ratio between them is measured on the
// machine at hand: both built on the same points and timed on the same
// queries, the nearest (k = 1) and the 10 nearest. Figures in
// docs/benchmarks.md, section "The nearest-neighbour index beside nanoflann".
//
// Ours is NearestIndex as a model holds its outcomes (deduplicated, grown
// one point at a time); nanoflann's is its static k-d tree over all dims
// (default leaves of 10), built once on the same distinct points, with the
// metric that gives our distances bit for bit
// (tests/learning/models/nanoflann_rows.h). Both give the same distances
// (tests/learning/models/nearest_index_nanoflann_test.cc); only building is
// left out of the times.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "bench/trial_outcomes.h"
#include "learning/models/nearest_index.h"
#include "learning/models/random.h"
#include "sim/vec2.h"
#include "tests/learning/models/nanoflann_rows.h"

namespace {

using tooluse::learning::NanoflannRows;
using tooluse::learning::NearestIndex;

// Points (in insertion order, copies included) and the queries to time.
struct Workload {
  int dims = 0;
  std::vector<double> points;
  std::vector<std::vector<double>> queries;
};

constexpr int kQueries = 4096;

// The study's shape: a trial's outcomes in one space, queried at uniform
// goals of that space, as an inverse model is.
Workload study(const char* condition, const char* space) {
  const tooluse::bench::SpaceData& d = tooluse::bench::space_data(condition, space);
  Workload w;
  w.dims = d.space.size;
  w.points = d.points;
  tooluse::learning::Random random(7);
  w.queries.resize(kQueries);
  for (auto& q : w.queries) random.uniform_in(d.space.bounds, q);
  return w;
}

// Uniform: 100 000 points and the queries uniform in [-1,1]^dims, where no
// value repeats and bucketing has nothing to key on.
Workload uniform(int dims) {
  Workload w;
  w.dims = dims;
  tooluse::learning::Random random(11);
  w.points.resize(100000 * static_cast<std::size_t>(dims));
  for (double& v : w.points) v = random.uniform(-1, 1);
  const std::vector<tooluse::sim::Interval> box(static_cast<std::size_t>(dims), {-1, 1});
  w.queries.resize(kQueries);
  for (auto& q : w.queries) random.uniform_in(box, q);
  return w;
}

// Each workload is made once for the binary (a study's costs a trial).
const Workload& workload(const std::string& name) {
  static std::map<std::string, Workload> cache;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  const std::size_t colon = name.find(':');
  const std::string source = name.substr(0, colon), space = name.substr(colon + 1);
  Workload w =
      source == "uniform" ? uniform(std::stoi(space)) : study(source.c_str(), space.c_str());
  return cache.emplace(name, std::move(w)).first->second;
}

// The distinct points in first-seen order: what a deduplicated NearestIndex
// holds, given to nanoflann too.
std::vector<double> distinct_rows(const Workload& w) {
  std::set<std::vector<double>> seen;
  std::vector<double> out;
  const auto dims = static_cast<std::size_t>(w.dims);
  for (std::size_t i = 0; i < w.points.size(); i += dims) {
    const auto first = w.points.begin() + static_cast<std::ptrdiff_t>(i);
    if (seen.emplace(first, first + w.dims).second) out.insert(out.end(), first, first + w.dims);
  }
  return out;
}

// The two indexes of a workload, built once for the binary: the benchmark
// functions run several times each, and building is not what is timed.
const NearestIndex& ours(const std::string& name) {
  static std::map<std::string, NearestIndex> cache;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  const Workload& w = workload(name);
  NearestIndex index(w.dims, /*deduplicate=*/true);
  const auto dims = static_cast<std::size_t>(w.dims);
  for (std::size_t i = 0; i < w.points.size(); i += dims) index.add({w.points.data() + i, dims});
  return cache.emplace(name, std::move(index)).first->second;
}

const NanoflannRows& theirs(const std::string& name) {
  static std::map<std::string, std::unique_ptr<NanoflannRows>> cache;
  auto& tree = cache[name];
  if (!tree) {
    tree = std::make_unique<NanoflannRows>(distinct_rows(workload(name)), workload(name).dims);
  }
  return *tree;
}

void set_counters(benchmark::State& state, const Workload& w, std::size_t distinct) {
  state.SetItemsProcessed(state.iterations());  // queries
  state.counters["dims"] = w.dims;
  state.counters["distinct"] = static_cast<double>(distinct);
}

// NearestIndex::knn(), which the nearest-neighbour models call (k = 1 is
// nearest_distinct()'s search for a goal that is not stored).
void BM_NanoflannOurs(benchmark::State& state, const std::string& name) {
  const Workload& w = workload(name);
  const NearestIndex& index = ours(name);
  const int k = static_cast<int>(state.range(0));
  std::vector<tooluse::learning::Neighbour> out;
  std::size_t i = 0;
  for (auto _ : state) {
    index.knn(w.queries[i++ % w.queries.size()], k, out);
    benchmark::DoNotOptimize(out.data());
  }
  set_counters(state, w, index.distinct());
  state.counters["buckets"] = static_cast<double>(index.stats().buckets);
}

// nanoflann's knnSearch() on the same points and queries.
void BM_NanoflannTheirs(benchmark::State& state, const std::string& name) {
  const Workload& w = workload(name);
  const NanoflannRows& tree = theirs(name);
  const auto k = static_cast<std::size_t>(state.range(0));
  std::vector<std::uint32_t> ids;
  std::vector<double> distances;
  std::size_t i = 0;
  for (auto _ : state) {
    tree.knn(w.queries[i++ % w.queries.size()], k, ids, distances);
    benchmark::DoNotOptimize(distances.data());
  }
  set_counters(state, w, tree.size());
}

// BM_NanoflannOurs/<data>/k:1 beside BM_NanoflannTheirs/<data>/k:1, and so on.
const bool registered = [] {
  for (const char* name :
       {"H0-GB:sensory", "H1:hand", "H1:stick1", "uniform:2", "uniform:6", "uniform:25"}) {
    for (auto [label, fn] : {std::pair{"BM_NanoflannOurs/", &BM_NanoflannOurs},
                             std::pair{"BM_NanoflannTheirs/", &BM_NanoflannTheirs}}) {
      benchmark::RegisterBenchmark((std::string(label) + name).c_str(), fn, std::string(name))
          ->ArgName("k")
          ->Arg(1)
          ->Arg(10)
          ->Unit(benchmark::kMicrosecond);
    }
  }
  return true;
}();

}  // namespace
