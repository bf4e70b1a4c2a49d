// Per-movement cost of each engine (budget: analytic <= 5 us including the DMP).
#include <benchmark/benchmark.h>

#include <random>

#include "bench/random_motors.h"
#include "bench/tool_motors.h"
#include "sim/environment.h"

namespace {

using namespace tooluse::sim;

using tooluse::bench::random_motors;
using tooluse::bench::tool_motors;

void BM_Dmp(benchmark::State& state, const char* profile) {
  Dmp dmp(load_profile(profile)->environment.dmp);
  auto motors = random_motors(1024, dmp.def().motor_dims(), 1);
  CommandTrajectory q;
  std::size_t i = 0;
  for (auto _ : state) {
    dmp.rollout(motors[i++ & 1023], q);
    benchmark::DoNotOptimize(q.data());
  }
}
BENCHMARK_CAPTURE(BM_Dmp, paper, "paper");
BENCHMARK_CAPTURE(BM_Dmp, cogsci2016, "cogsci2016");

// `tools`: 64 movements that grasp a stick (bench/tool_motors.h), where
// the analytic engine skips most carried steps (sim/catch_bound.h).
void BM_Execute(benchmark::State& state, const char* profile, EngineKind kind,
                std::optional<ContactMode> contact, bool tools = false) {
  Environment env(load_profile(profile), kind, contact);
  const auto motors =
      tools ? tool_motors(env.shared_profile(), 64) : random_motors(1024, env.motor_dims(), 2);
  Outcome out;
  std::size_t i = 0;
  for (auto _ : state) {
    env.execute(motors[i++ % motors.size()], false, out);
    benchmark::DoNotOptimize(out.sensory.data());
  }
}
BENCHMARK_CAPTURE(BM_Execute, analytic_paper, "paper", EngineKind::analytic, std::nullopt);
BENCHMARK_CAPTURE(BM_Execute, analytic_cogsci2016, "cogsci2016", EngineKind::analytic,
                  std::nullopt);
BENCHMARK_CAPTURE(BM_Execute, analytic_tools_paper, "paper", EngineKind::analytic, std::nullopt,
                  true);
BENCHMARK_CAPTURE(BM_Execute, analytic_tools_cogsci2016, "cogsci2016", EngineKind::analytic,
                  std::nullopt, true);

}  // namespace
