// The LWLR sensorimotor model (learning/models/lwlr_model.h): the cost of one
// forward prediction and of one inverse (L-BFGS-B, maxfun 200) as the model
// grows, in the study's shape: 12-D motor, 6-D outcome, k = 10, sigma = 0.1.
// Figures in docs/benchmarks.md, section "LWLR model".
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <vector>

#include "learning/models/lwlr_model.h"
#include "learning/models/random.h"

namespace {

using tooluse::learning::LwlrModel;
using tooluse::learning::Random;
using tooluse::learning::SpaceDef;

constexpr int kMotor = 12, kOutcome = 6;

SpaceDef box(const char* name, int dims, double lo, double hi, bool motor) {
  SpaceDef s;
  s.name = name;
  s.motor = motor;
  s.size = dims;
  s.bounds.assign(dims, tooluse::sim::Interval{lo, hi});
  return s;
}

// A smooth outcome of the command (a fixed random quadratic map): what the
// model learns does not change its cost, only how many points it holds.
std::vector<double> outcome(const std::vector<double>& m) {
  std::vector<double> y(kOutcome);
  for (int j = 0; j < kOutcome; ++j) {
    double s = 0;
    for (int i = 0; i < kMotor; ++i) {
      s += std::sin(1.0 + i + 7.0 * j) * m[i] + 0.25 * m[i] * m[(i + j + 1) % kMotor];
    }
    y[j] = std::tanh(s / 3);
  }
  return y;
}

// Half the points uniform, half in clusters of 20 around 0.1 (like goal
// babbling's exploitation around what was reached), built once per size.
const LwlrModel& model(int points) {
  static std::map<int, std::unique_ptr<LwlrModel>> cache;
  auto& m = cache[points];
  if (m) return *m;
  m = std::make_unique<LwlrModel>(box("motor", kMotor, -1, 1, true),
                                  box("outcome", kOutcome, -1, 1, false), false);
  Random random(1);
  std::vector<double> x(kMotor), centre(kMotor);
  for (int p = 0; p < points; ++p) {
    if (p < points / 2) {
      for (double& v : x) v = random.uniform(-1, 1);
    } else {
      if ((p - points / 2) % 20 == 0)
        for (double& v : centre) v = random.uniform(-0.8, 0.8);
      for (int i = 0; i < kMotor; ++i) x[i] = centre[i] + random.uniform(-0.1, 0.1);
    }
    m->update(x, outcome(x));
  }
  return *m;
}

void BM_LwlrForward(benchmark::State& state) {
  const LwlrModel& m = model(static_cast<int>(state.range(0)));
  Random random(2);
  std::vector<std::vector<double>> queries(64, std::vector<double>(kMotor));
  for (auto& q : queries)
    for (double& v : q) v = random.uniform(-1, 1);
  std::vector<double> y;
  std::size_t i = 0;
  for (auto _ : state) {
    m.forward(queries[i++ % queries.size()], y);
    benchmark::DoNotOptimize(y.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LwlrForward)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

void BM_LwlrInverse(benchmark::State& state) {
  const LwlrModel& m = model(static_cast<int>(state.range(0)));
  Random random(3);
  std::vector<std::vector<double>> goals(16, std::vector<double>(kOutcome));
  for (auto& g : goals)
    for (double& v : g) v = random.uniform(-0.5, 0.5);
  std::vector<double> x;
  std::size_t i = 0;
  int evaluations = 0;
  for (auto _ : state) {
    evaluations += m.optimise(goals[i++ % goals.size()], x).evaluations;
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["evaluations"] =
      benchmark::Counter(evaluations, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_LwlrInverse)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
