#include "learning/agents/choice_ties.h"

#include <array>

#include "core/named_values.h"

namespace tooluse::learning {

namespace {
constexpr std::array<core::NamedValue<ChoiceTies>, 2> kNames = {{
    {"random", ChoiceTies::random},
    {"first", ChoiceTies::first},
}};
}  // namespace

ChoiceTies parse_choice_ties(std::string_view name) {
  return core::parse_named<ChoiceTies>(kNames, name, "choice tie rule");
}

std::string_view to_string(ChoiceTies t) { return core::name_of<ChoiceTies>(kNames, t); }

}  // namespace tooluse::learning
