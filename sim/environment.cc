#include "sim/environment.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/toml_reader.h"
#include "sim/analytic_engine.h"
#include "sim/box2d_engine.h"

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
      layout_(profile_->environment),
      dmp_(profile_->environment.dmp) {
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
  return dmp_.rollout(motor);
}

Outcome Environment::execute(std::span<const double> motor, bool record_states) {
  Outcome out;
  execute(motor, record_states, out);
  return out;
}

void Environment::execute(std::span<const double> motor, bool record_states, Outcome& out) {
  validate_motor(motor, motor_dims());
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
  engine_->run(commands, record_states, out);
  return out;
}

}  // namespace tooluse::sim
