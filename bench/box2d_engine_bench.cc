// Per-movement cost of the box2d engine (issue: kinematic <= 500 us,
// physical <= 600 us per movement on the 2-core reference machine),
// DMP rollout included, on uniform random motor vectors (what motor
// babbling executes) and on movements that grasp a stick (where the physical
// mode's table world has work).
#include <benchmark/benchmark.h>

#include <random>

#include "bench/random_motors.h"
#include "sim/environment.h"

namespace {

using namespace tooluse::sim;

using tooluse::bench::random_motors;

// Random motor vectors with which the analytic engine grasps a stick.
std::vector<std::vector<double>> tool_motors(const std::shared_ptr<const Profile>& profile, int n) {
  Environment analytic(profile, EngineKind::analytic);
  std::vector<std::vector<double>> found;
  Outcome o;
  for (unsigned seed = 3; static_cast<int>(found.size()) < n; ++seed) {
    for (const auto& m : random_motors(4096, analytic.motor_dims(), seed)) {
      analytic.execute(m, true, o);
      bool grasped = false;
      for (const SceneState& s : o.states)
        grasped = grasped || s.sticks[0].held || s.sticks[1].held;
      if (grasped && static_cast<int>(found.size()) < n) found.push_back(m);
    }
  }
  return found;
}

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
