#pragma once
// The --profile, --engine and --contact options shared by every command
// that executes movements, and the Environment they describe.
#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "sim/environment.h"

namespace tooluse::apps {

struct EnvironmentOptions {
  std::string profile = "paper";
  std::string engine = "analytic";
  std::string contact;  // empty: none for analytic, kinematic for box2d

  void add_to(CLI::App& command);
  // Loads the profile and builds the engine; throws core::InputError.
  sim::Environment make() const;
  std::optional<sim::ContactMode> contact_mode() const;
};

}  // namespace tooluse::apps
