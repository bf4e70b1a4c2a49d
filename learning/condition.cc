#include "learning/condition.h"

#include "core/error.h"

namespace tooluse::learning {

const std::vector<Condition>& conditions() {
  static const std::vector<Condition> all = {
      {"H0-MB", "flat, random motor babbling: uniform motor commands", Architecture::flat,
       FlatGoals::none, ModuleChoice::random, ToolChoice::interest},
      {"H0-GB", "flat M -> S (25-D), random goal babbling", Architecture::flat, FlatGoals::random,
       ModuleChoice::random, ToolChoice::interest},
      {"H0-TR", "flat M -> S (25-D), SAGG-RIAC active goal babbling", Architecture::flat,
       FlatGoals::sagg_riac, ModuleChoice::random, ToolChoice::interest},
      {"H1", "six modules, epsilon-prop module choice, tool by local interest",
       Architecture::hierarchical, FlatGoals::none, ModuleChoice::epsilon_prop,
       ToolChoice::interest},
      {"H1-GR", "six modules, epsilon-greedy module choice, tool by local interest",
       Architecture::hierarchical, FlatGoals::none, ModuleChoice::epsilon_greedy,
       ToolChoice::interest},
      {"H1-CL", "six modules, epsilon-prop module choice, tool by local competence",
       Architecture::hierarchical, FlatGoals::none, ModuleChoice::epsilon_prop,
       ToolChoice::competence},
      {"H1-RMB", "six modules, random module choice, tool by local competence (extra)",
       Architecture::hierarchical, FlatGoals::none, ModuleChoice::random, ToolChoice::competence},
  };
  return all;
}

const Condition& condition(std::string_view name) {
  std::string known;
  for (const Condition& c : conditions()) {
    if (c.name == name) return c;
    known += (known.empty() ? "" : ", ") + c.name;
  }
  throw core::InputError("unknown condition '" + std::string(name) + "' (known: " + known + ")");
}

std::vector<std::string> condition_names(std::string_view selector) {
  std::vector<std::string> names;
  if (selector == "all" || selector == "paper") {
    for (const Condition& c : conditions()) {
      if (selector == "paper" && c.name == "H1-RMB") continue;
      names.push_back(c.name);
    }
    return names;
  }
  names.push_back(condition(selector).name);
  return names;
}

}  // namespace tooluse::learning
