#pragma once
// Seeded random motor vectors with which the analytic engine grasps a stick:
// the benchmarks' tool-using movements (uniform ones seldom grasp).
#include <memory>
#include <vector>

#include "bench/random_motors.h"
#include "sim/environment.h"

namespace tooluse::bench {

inline std::vector<std::vector<double>> tool_motors(
    const std::shared_ptr<const sim::Profile>& profile, int n) {
  sim::Environment analytic(profile, sim::EngineKind::analytic);
  std::vector<std::vector<double>> found;
  sim::Outcome o;
  for (unsigned seed = 3; static_cast<int>(found.size()) < n; ++seed) {
    for (const auto& m : random_motors(4096, analytic.motor_dims(), seed)) {
      analytic.execute(m, true, o);
      bool grasped = false;
      for (const sim::SceneState& s : o.states)
        grasped = grasped || s.sticks[0].held || s.sticks[1].held;
      if (grasped && static_cast<int>(found.size()) < n) found.push_back(m);
    }
  }
  return found;
}

}  // namespace tooluse::bench
