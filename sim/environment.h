#pragma once
// The Box2D-free face of the simulator: motor vector in, outcome out.
// One Environment per thread (an engine keeps scratch state and a world).
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/dmp.h"
#include "sim/engine_kind.h"
#include "sim/outcome.h"
#include "sim/profile.h"
#include "sim/sensory.h"

namespace tooluse::sim {

// Throws InputError if `motor` has the wrong length or a NaN or infinite
// value, naming the index and the value.
void validate_motor(std::span<const double> motor, int dims);

class Engine;
class SceneRunner;

class Environment {
 public:
  // `contact` must be empty for analytic (it has none: an error otherwise);
  // for box2d it defaults to kinematic.
  Environment(std::shared_ptr<const Profile> profile, EngineKind engine,
              std::optional<ContactMode> contact = std::nullopt);
  ~Environment();
  Environment(Environment&&) noexcept;
  Environment& operator=(Environment&&) noexcept;

  // Validates, clips to [-1,1], rolls out the DMP and executes.
  Outcome execute(std::span<const double> motor, bool record_states = false);
  // Same, reusing `out`'s storage (the learning loop's path).
  void execute(std::span<const double> motor, bool record_states, Outcome& out);
  // Executes a command trajectory directly (tests: degenerate commands).
  // It must have exactly `steps` rows of finite values.
  Outcome execute_commands(const CommandTrajectory& commands, bool record_states = false);
  // The same for an arm of any number of DOFs: `steps` rows of dofs()
  // finite values, row-major (DOF d of step k at k * dofs() + d), as
  // Dmp::rollout_flat gives them (the Python module's step-by-step driving).
  Outcome execute_flat_commands(std::span<const double> commands, bool record_states = false);

  CommandTrajectory commands(std::span<const double> motor) const;  // the DMP rollout (4 DOFs)

  // The names of the final-state columns and their values in `out`: the
  // classic scene's ten, or another scene's (scene_final_column_names).
  std::vector<std::string> final_column_names() const;
  std::vector<double> final_columns(const Outcome& out) const;

  // A scene that draws (a random walk, a noisy stick, sensory noise) draws
  // from this stream: the same seed gives the same outcomes. Executions go on
  // along it; its state saves to text and back. No-ops in a scene without
  // draws.
  void seed(std::uint64_t seed);
  std::string random_state() const;
  void set_random_state(const std::string& state);
  const Profile& profile() const { return *profile_; }
  std::shared_ptr<const Profile> shared_profile() const { return profile_; }
  const SensoryLayout& layout() const { return layout_; }
  int motor_dims() const { return profile_->environment.dmp.motor_dims(); }
  int dofs() const { return profile_->environment.dmp.dofs; }  // columns of a command row
  EngineKind engine() const { return kind_; }
  std::optional<ContactMode> contact() const { return contact_; }

 private:
  std::shared_ptr<const Profile> profile_;
  EngineKind kind_;
  std::optional<ContactMode> contact_;
  SensoryLayout layout_;
  Dmp dmp_;
  std::unique_ptr<Engine> engine_;             // the classic scene
  std::unique_ptr<SceneRunner> scene_engine_;  // any other scene
  CommandTrajectory scratch_;
  std::vector<double> flat_;
};

}  // namespace tooluse::sim
