#pragma once
// What runs a movement in a scene that is not the classic one (docs/scenes.md):
// the analytic SceneEngine or the Box2D one. Commands are steps x dofs,
// row-major, not clipped; out.sensory and out.final_columns are filled and,
// if record_states, out.frames (the rest, then one per step). A scene that
// draws (walks, noise) draws from the runner's stream.
#include <cstdint>
#include <span>
#include <string>

#include "sim/outcome.h"

namespace tooluse::sim {

class SceneRunner {
 public:
  virtual ~SceneRunner() = default;
  virtual void run(std::span<const double> commands, bool record_states, Outcome& out) = 0;
  // The random stream: restarted from a seed, or saved and restored as text.
  virtual void seed(std::uint64_t seed) = 0;
  virtual std::string random_state() const = 0;
  virtual void set_random_state(const std::string& state) = 0;  // InputError if malformed
};

}  // namespace tooluse::sim
