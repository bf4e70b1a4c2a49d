#pragma once
// The closed-form rules of SPEC §2.2-2.6, no physics: the reference (oracle)
// and the fastest path.
#include <array>

#include "sim/engine.h"
#include "sim/sensory.h"

namespace tooluse::sim {

class AnalyticEngine final : public Engine {
 public:
  // `env` must outlive the engine (it lives in the shared Profile).
  explicit AnalyticEngine(const EnvironmentDef& env);
  void run(const CommandTrajectory& commands, bool record_states, Outcome& out) override;

 private:
  const EnvironmentDef& env_;
  SensoryLayout layout_;
  std::vector<StepObservation> observations_;  // filled at the sampled steps only
  std::vector<char> sampled_;
};

}  // namespace tooluse::sim
