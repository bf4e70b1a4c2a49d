#include "sim/scene_readout.h"

namespace tooluse::sim {

SceneReadout::SceneReadout(const SceneDef& scene, int steps) : scene_(scene), layout_(scene) {
  sampled_.assign(steps, 0);
  for (int t : scene.sensory.sample_steps) {
    if (t < steps) sampled_[t] = 1;
  }
  samples_.resize(scene.sensory.sample_steps.size());
}

void SceneReadout::sample(Vec2 hand, double gripper, const std::vector<StickFrame>& sticks,
                          const std::vector<Vec2>& objects, SceneRandom& random) {
  const SceneSensory& sens = scene_.sensory;
  std::vector<double>& v = samples_[sample_++];
  v.clear();
  if (sens.sample_hand) {
    v.push_back(hand.x);
    v.push_back(hand.y);
  }
  if (sens.sample_gripper) v.push_back(gripper);
  if (sens.sample_sticks) {
    for (const StickFrame& s : sticks) {
      v.push_back(s.end.x);
      v.push_back(s.end.y);
    }
  }
  if (sens.sample_objects) {
    for (const Vec2 o : objects) {
      v.push_back(o.x);
      v.push_back(o.y);
    }
  }
  if (sens.uniform_noise > 0) {
    for (double& x : v) x += random.uniform(sens.uniform_noise);
  }
}

void SceneReadout::finish(Vec2 hand, const std::vector<StickFrame>& sticks,
                          const std::vector<Vec2>& objects, Outcome& out) const {
  const SceneSensory& sens = scene_.sensory;
  // The vector: each sampled channel's samples together, then the end.
  const int k = static_cast<int>(sens.sample_steps.size());
  out.sensory.resize(layout_.dims());
  const std::size_t channels = k > 0 && sample_ == k ? samples_[0].size() : 0;
  std::size_t i = 0;
  for (std::size_t c = 0; c < channels; ++c) {
    for (int s = 0; s < k; ++s) out.sensory[i++] = samples_[s][c];
  }
  if (sens.end_objects) {
    for (const Vec2 o : objects) {
      out.sensory[i++] = o.x;
      out.sensory[i++] = o.y;
    }
  }
  if (sens.end_boxes) {
    const Vec2 p = objects[scene_.boxes.object];
    out.sensory[i++] = box_containing(scene_.boxes.side, scene_.boxes.centres, p);
    out.sensory[i++] = box_distance(scene_.boxes.distance_cap, scene_.boxes.centres, p);
  }
  const auto& bounds = layout_.bounds();
  for (std::size_t j = 0; j < out.sensory.size(); ++j) out.sensory[j] = bounds[j].clip(out.sensory[j]);

  std::vector<double>& f = out.final_columns;
  f.clear();
  f.push_back(hand.x);
  f.push_back(hand.y);
  int held = 0;
  for (std::size_t s = 0; s < sticks.size(); ++s) {
    f.push_back(sticks[s].end.x);
    f.push_back(sticks[s].end.y);
    if (sticks[s].held) held |= 1 << s;
  }
  for (const Vec2 o : objects) {
    f.push_back(o.x);
    f.push_back(o.y);
  }
  f.push_back(held);
  if (scene_.boxes.object >= 0) {
    f.push_back(box_containing(scene_.boxes.side, scene_.boxes.centres, objects[scene_.boxes.object]));
  }
}

}  // namespace tooluse::sim
