#pragma once
// What a scene's sensors read during a movement and what its outcome holds
// at the end (docs/scenes.md): the channels sampled at the sample steps
// (hand, gripper, stick ends, objects, with the optional uniform noise),
// then the objects and the box at the end, clipped to the layout's bounds;
// and the final-state columns. Shared by the scene's engines, so that they
// differ only in how the bodies move.
#include <vector>

#include "sim/outcome.h"
#include "sim/scene.h"
#include "sim/scene_random.h"
#include "sim/sensory.h"

namespace tooluse::sim {

class SceneReadout {
 public:
  // `scene` must outlive the readout.
  SceneReadout(const SceneDef& scene, int steps);

  void start() { sample_ = 0; }  // a movement begins
  bool samples_at(int t) const { return t < static_cast<int>(sampled_.size()) && sampled_[t]; }
  // The state at a sample step (noise drawn from `random` if the scene has it).
  void sample(Vec2 hand, double gripper, const std::vector<StickFrame>& sticks,
              const std::vector<Vec2>& objects, SceneRandom& random);
  // The sensory vector and the final-state columns from the last state.
  void finish(Vec2 hand, const std::vector<StickFrame>& sticks, const std::vector<Vec2>& objects,
              Outcome& out) const;
  const SensoryLayout& layout() const { return layout_; }

 private:
  const SceneDef& scene_;
  SensoryLayout layout_;
  std::vector<char> sampled_;                 // per step: a sample step
  std::vector<std::vector<double>> samples_;  // per sample step, the sampled channels
  int sample_ = 0;
};

}  // namespace tooluse::sim
