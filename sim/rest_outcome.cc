#include "sim/rest_outcome.h"

#include "sim/scene_readout.h"

namespace tooluse::sim {

Outcome rest_outcome(const SceneDef& scene, const SceneFrame& rest, int steps) {
  // The scene engines' readout, sampled at every sample step from the rest
  // frame: the outcome of a movement in a scene that stays still. Noise is
  // off, so the readout never draws (the stream below is never used).
  SceneDef quiet = scene;
  quiet.sensory.uniform_noise = 0;
  Outcome out;
  out.frames = {rest};
  const Vec2 hand = rest.arm.back();
  SceneReadout readout(quiet, steps);
  SceneRandom unused;
  readout.start();
  for (int t = 0; t < steps; ++t) {
    if (readout.samples_at(t))
      readout.sample(hand, rest.gripper, rest.sticks, rest.objects, unused);
  }
  readout.finish(hand, rest.sticks, rest.objects, out);
  return out;
}

}  // namespace tooluse::sim
