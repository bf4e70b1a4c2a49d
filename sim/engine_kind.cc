#include "sim/engine_kind.h"

#include <string>

#include "core/error.h"

namespace tooluse::sim {

EngineKind parse_engine_kind(std::string_view name) {
  if (name == "analytic") return EngineKind::analytic;
  if (name == "box2d") return EngineKind::box2d;
  throw core::InputError("unknown engine '" + std::string(name) + "' (known: analytic, box2d)");
}

ContactMode parse_contact_mode(std::string_view name) {
  if (name == "kinematic") return ContactMode::kinematic;
  if (name == "physical") return ContactMode::physical;
  throw core::InputError("unknown contact mode '" + std::string(name) +
                         "' (known: kinematic, physical)");
}

std::string_view to_string(EngineKind kind) {
  return kind == EngineKind::analytic ? "analytic" : "box2d";
}

std::string_view to_string(ContactMode mode) {
  return mode == ContactMode::kinematic ? "kinematic" : "physical";
}

}  // namespace tooluse::sim
