#pragma once
// The closed-form rules of docs/model.md §2.2-2.6, no physics: the reference (oracle)
// and the fastest path.
#include <array>

#include "sim/catch_bound.h"
#include "sim/engine.h"
#include "sim/sensory.h"

namespace tooluse::sim {

class AnalyticEngine final : public Engine {
 public:
  // `env` must outlive the engine (it lives in the shared Profile).
  explicit AnalyticEngine(const EnvironmentDef& env);
  void run(const CommandTrajectory& commands, bool record_states, Outcome& out) override;

 private:
  // The sphere at a step: caught by the first far end within the catch
  // radius (those of sticks marked out of reach are not tested), then
  // carried on it.
  static void sphere_step(const std::array<bool, kSticks>& out_of_reach, double catch2,
                          SceneState& s, const std::array<Vec2, kSticks>& ends);
  // Stick i follows the hand of `pose` (it is held): its handle, angle and far end.
  void move_stick(int i, const ArmPose& pose, SceneState& s, std::array<Vec2, kSticks>& ends) const;

  const EnvironmentDef& env_;
  SensoryLayout layout_;
  CatchBound catch_bound_;
  std::vector<StepObservation> observations_;  // filled at the sampled steps only
  std::vector<char> sampled_;
};

}  // namespace tooluse::sim
