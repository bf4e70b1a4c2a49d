// Per-movement cost of the box2d engine (budgets: kinematic <= 500 us,
// physical <= 600 us per movement on the 2-core reference machine),
// DMP rollout included, on uniform random motor vectors (what motor
// babbling executes) and on movements that grasp a stick (where the physical
// mode's table world has work).
#include <benchmark/benchmark.h>

#include <random>

#include "bench/random_motors.h"
#include "bench/tool_motors.h"
#include "sim/environment.h"

namespace {

using namespace tooluse::sim;

using tooluse::bench::random_motors;
using tooluse::bench::tool_motors;


void BM_Box2d(benchmark::State& state, const char* profile_name, ContactMode contact, bool tools) {
  auto profile = load_profile(profile_name);
  Environment env(profile, EngineKind::box2d, contact);
  const auto motors = tools ? tool_motors(profile, 64) : random_motors(1024, env.motor_dims(), 2);
  Outcome out;
  std::size_t i = 0;
  for (auto _ : state) {
    env.execute(motors[i++ % motors.size()], false, out);
    benchmark::DoNotOptimize(out.sensory.data());
  }
}
BENCHMARK_CAPTURE(BM_Box2d, kinematic_paper, "paper", ContactMode::kinematic, false)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Box2d, kinematic_cogsci2016, "cogsci2016", ContactMode::kinematic, false)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Box2d, physical_paper, "paper", ContactMode::physical, false)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Box2d, physical_cogsci2016, "cogsci2016", ContactMode::physical, false)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Box2d, kinematic_tools_paper, "paper", ContactMode::kinematic, true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Box2d, physical_tools_paper, "paper", ContactMode::physical, true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Box2d, kinematic_tools_cogsci2016, "cogsci2016", ContactMode::kinematic, true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Box2d, physical_tools_cogsci2016, "cogsci2016", ContactMode::physical, true)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
