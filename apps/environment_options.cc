#include "apps/environment_options.h"

namespace tooluse::apps {

void EnvironmentOptions::add_to(CLI::App& command) {
  command
      .add_option("--profile", profile,
                  "profile name (paper, cogsci2016) or path to a profile .toml file")
      ->capture_default_str();
  command.add_option("--engine", engine, "analytic (closed form, the reference) or box2d")
      ->capture_default_str();
  command.add_option("--contact", contact,
                     "box2d contact mode: kinematic (default) or physical; not with analytic");
}

std::optional<sim::ContactMode> EnvironmentOptions::contact_mode() const {
  if (contact.empty()) return std::nullopt;
  return sim::parse_contact_mode(contact);
}

sim::Environment EnvironmentOptions::make() const {
  sim::EngineKind kind = sim::parse_engine_kind(engine);
  std::optional<sim::ContactMode> mode = contact_mode();
  return sim::Environment(sim::load_profile(profile), kind, mode);
}

}  // namespace tooluse::apps
