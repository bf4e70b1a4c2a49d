#pragma once
// The engine of any scene (docs/scenes.md): the closed-form rules of the
// classic analytic engine, for an arm of any number of links, any number of
// sticks whose far ends are of a kind, objects caught by the ends of the
// kinds that move them, distractors on a random walk, immovable objects and
// boxes. On the classic scene it gives the classic analytic engine's
// outcome bit for bit (tested); that engine stays the classic scene's path
// because it skips the steps nothing can happen at.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sim/outcome.h"
#include "sim/scene.h"
#include "sim/scene_random.h"
#include "sim/scene_readout.h"
#include "sim/scene_runner.h"

namespace tooluse::sim {

class SceneEngine final : public SceneRunner {
 public:
  // `scene` must outlive the engine (it lives in the shared Profile).
  // `seed`: the stream of its random draws (walks, stick and sensory noise);
  // a scene that draws nothing never uses it.
  SceneEngine(const SceneDef& scene, int steps, std::uint64_t seed = 0);

  // `commands`: steps x dofs, row-major, not clipped. Fills out.sensory,
  // out.final_columns and, if record_states, out.frames (the rest, then one
  // per step).
  void run(std::span<const double> commands, bool record_states, Outcome& out) override;

  // The random stream: restarted from a seed, or saved and restored as text
  // (a resumed trial goes on with the same draws).
  void seed(std::uint64_t seed) override { random_.seed(seed); }
  std::string random_state() const override { return random_.state(); }
  void set_random_state(const std::string& state) override { random_.set_state(state); }

 private:
  const SceneDef& scene_;
  SceneReadout readout_;
  SceneRandom random_;
  std::vector<double> joints_;
  std::vector<Vec2> points_;
  std::vector<StickFrame> sticks_;
  std::vector<Vec2> objects_;
  std::vector<int> caught_by_;
  double gripper_state_ = 0;
};

// The scene before step 0.
SceneFrame scene_rest_frame(const SceneDef& scene);

// The names of a scene's final-state columns: the hand, each stick's far
// end, each object, the sticks held (bit i: stick i + 1), and the box
// holding the boxed object if there are boxes. The classic scene's are
// final_state_column_names().
std::vector<std::string> scene_final_column_names(const SceneDef& scene);

}  // namespace tooluse::sim
