#include "sim/environment.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/toml_reader.h"
#include "sim/analytic_engine.h"
#include "sim/box2d_engine.h"
#include "sim/box2d_scene_engine.h"
#include "sim/scene_engine.h"

namespace tooluse::sim {

using core::InputError;

void validate_motor(std::span<const double> motor, int dims) {
  if (static_cast<int>(motor.size()) != dims) {
    throw InputError("motor vector has " + std::to_string(motor.size()) + " values, expected " +
                     std::to_string(dims));
  }
  for (std::size_t i = 0; i < motor.size(); ++i) {
    if (!std::isfinite(motor[i])) {
      std::ostringstream m;
      m << "motor value " << i + 1 << " of " << dims << " is " << motor[i]
        << " (must be a finite number)";
      throw InputError(m.str());
    }
  }
}

Environment::Environment(std::shared_ptr<const Profile> profile, EngineKind engine,
                         std::optional<ContactMode> contact)
    : profile_(std::move(profile)),
      kind_(engine),
      contact_(contact),
      layout_(profile_->scene),
      dmp_(profile_->environment.dmp) {
  if (!profile_->scene.classic) {
    const int steps = profile_->environment.dmp.steps;
    if (kind_ == EngineKind::analytic) {
      if (contact_) {
        throw InputError("the analytic engine has no contact mode (got '" +
                         std::string(to_string(*contact_)) + "'); use --engine box2d");
      }
      scene_engine_ = std::make_unique<SceneEngine>(profile_->scene, steps);
      return;
    }
    if (!contact_) contact_ = ContactMode::kinematic;
    const Box2dSettings& box2d = profile_->environment.box2d;
    if (const Box2dSceneRefusal r = box2d_scene_refusal(profile_->scene, box2d, *contact_);
        !r.why.empty()) {
      // Named where the element is: the profile's file and line.
      bool defaulted = false;
      if (profile_->document) {
        core::TableReader env =
            core::TableReader(*profile_->document, profile_->source, "").table("environment");
        if (r.index < 0 && env.has(r.elements)) env.table(r.elements).fail(r.key, r.why);
        if (r.index >= 0) env.tables(r.elements).at(static_cast<std::size_t>(r.index)).fail(r.key, r.why);
        defaulted = r.index < 0;
      }
      const std::string where = profile_->source.empty() ? "profile '" + profile_->name + "'"
                                                         : profile_->source;
      std::string key = "environment." + r.elements;
      if (r.index >= 0) key += "[" + std::to_string(r.index) + "]";
      key += "." + r.key;
      if (defaulted) key += " (the default, no [environment." + r.elements + "] table)";
      throw InputError(where + ": " + key + ": " + r.why);
    }
    scene_engine_ = make_box2d_scene_engine(profile_->scene, box2d, profile_->environment.dmp.dt,
                                            steps, *contact_);
    return;
  }
  if (kind_ == EngineKind::analytic) {
    if (contact_) {
      throw InputError("the analytic engine has no contact mode (got '" +
                       std::string(to_string(*contact_)) + "'); use --engine box2d");
    }
    engine_ = std::make_unique<AnalyticEngine>(profile_->environment);
  } else {
    if (!contact_) contact_ = ContactMode::kinematic;
    if (*contact_ == ContactMode::physical && profile_->document) {
      // The same check as make_box2d_engine's, named where the value is:
      // the profile's file and line.
      if (const std::string why = walls_within_reach(profile_->environment); !why.empty()) {
        core::TableReader(*profile_->document, profile_->source, "")
            .table("environment")
            .table("box2d")
            .fail("wall_half_extent", why + " under physical contact");
      }
    }
    engine_ = make_box2d_engine(profile_->environment, *contact_);
  }
}

Environment::~Environment() = default;
Environment::Environment(Environment&&) noexcept = default;
Environment& Environment::operator=(Environment&&) noexcept = default;

CommandTrajectory Environment::commands(std::span<const double> motor) const {
  validate_motor(motor, motor_dims());
  if (profile_->environment.dmp.dofs != kDofs) {
    throw InputError("the command trajectory of a 4-DOF arm was asked; this arm has " +
                     std::to_string(profile_->environment.dmp.dofs) + " DOFs");
  }
  return dmp_.rollout(motor);
}

Outcome Environment::execute(std::span<const double> motor, bool record_states) {
  Outcome out;
  execute(motor, record_states, out);
  return out;
}

void Environment::execute(std::span<const double> motor, bool record_states, Outcome& out) {
  validate_motor(motor, motor_dims());
  if (scene_engine_) {
    dmp_.rollout_flat(motor, flat_);
    scene_engine_->run(flat_, record_states, out);
    return;
  }
  dmp_.rollout(motor, scratch_);
  engine_->run(scratch_, record_states, out);
}

Outcome Environment::execute_commands(const CommandTrajectory& commands, bool record_states) {
  const int steps = profile_->environment.dmp.steps;
  if (static_cast<int>(commands.size()) != steps) {
    throw InputError("command trajectory has " + std::to_string(commands.size()) +
                     " rows, expected " + std::to_string(steps));
  }
  for (std::size_t t = 0; t < commands.size(); ++t) {
    for (int d = 0; d < kDofs; ++d) {
      if (!std::isfinite(commands[t][d])) {
        throw InputError("command trajectory row " + std::to_string(t) + " column " +
                         std::to_string(d + 1) + " is not finite");
      }
    }
  }
  Outcome out;
  if (scene_engine_) {
    if (profile_->environment.dmp.dofs != kDofs) {
      throw InputError("a command trajectory has 4 columns; this arm has " +
                       std::to_string(profile_->environment.dmp.dofs) + " DOFs");
    }
    std::vector<double> flat;
    for (const CommandRow& row : commands) flat.insert(flat.end(), row.begin(), row.end());
    scene_engine_->run(flat, record_states, out);
    return out;
  }
  engine_->run(commands, record_states, out);
  return out;
}

Outcome Environment::execute_flat_commands(std::span<const double> commands, bool record_states) {
  const int steps = profile_->environment.dmp.steps;
  const int columns = dofs();
  if (commands.size() != static_cast<std::size_t>(steps) * columns) {
    throw InputError("command trajectory has " + std::to_string(commands.size()) +
                     " values, expected " + std::to_string(steps) + " rows of " +
                     std::to_string(columns));
  }
  for (std::size_t i = 0; i < commands.size(); ++i) {
    if (!std::isfinite(commands[i])) {
      throw InputError("command trajectory row " + std::to_string(i / columns) + " column " +
                       std::to_string(i % columns + 1) + " is not finite");
    }
  }
  Outcome out;
  if (scene_engine_) {
    scene_engine_->run(commands, record_states, out);
    return out;
  }
  // The classic engines take rows of the classic arm's four DOFs.
  CommandTrajectory rows(static_cast<std::size_t>(steps));
  for (int t = 0; t < steps; ++t) {
    for (int d = 0; d < kDofs; ++d) rows[t][d] = commands[static_cast<std::size_t>(t) * kDofs + d];
  }
  engine_->run(rows, record_states, out);
  return out;
}

std::vector<std::string> Environment::final_column_names() const {
  if (scene_engine_) return scene_final_column_names(profile_->scene);
  const auto& names = final_state_column_names();
  return {names.begin(), names.end()};
}

std::vector<double> Environment::final_columns(const Outcome& out) const {
  if (scene_engine_) return out.final_columns;
  const auto c = final_state_columns(out.final);
  return {c.begin(), c.end()};
}

void Environment::seed(std::uint64_t seed) {
  if (scene_engine_) scene_engine_->seed(seed);
}

std::string Environment::random_state() const {
  return scene_engine_ ? scene_engine_->random_state() : std::string();
}

void Environment::set_random_state(const std::string& state) {
  if (scene_engine_) scene_engine_->set_random_state(state);
}

}  // namespace tooluse::sim
