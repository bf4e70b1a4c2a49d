#pragma once
// The engine and contact-mode choices, by name as on the command line.
#include <string_view>

namespace tooluse::sim {

enum class EngineKind { analytic, box2d };
enum class ContactMode { kinematic, physical };

// Unknown names throw core::InputError listing the known ones.
EngineKind parse_engine_kind(std::string_view name);
ContactMode parse_contact_mode(std::string_view name);
std::string_view to_string(EngineKind kind);
std::string_view to_string(ContactMode mode);

}  // namespace tooluse::sim
