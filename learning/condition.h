#pragma once
// The seven conditions of the study (SPEC §5), each a named configuration.
#include <string>
#include <string_view>
#include <vector>

#include "learning/module_choice.h"
#include "learning/tool_choice.h"

namespace tooluse::learning {

enum class Architecture { flat, hierarchical };
enum class FlatGoals {
  none,       // H0-MB: uniform random motor commands
  random,     // H0-GB: uniform goals in S
  sagg_riac,  // H0-TR: SAGG-RIAC goals in S
};

struct Condition {
  std::string name;         // "H1", ...
  std::string description;  // one line, for --help and the docs
  Architecture architecture = Architecture::hierarchical;
  FlatGoals flat_goals = FlatGoals::none;             // flat only
  ModuleChoice module_choice = ModuleChoice::epsilon_prop;  // hierarchical only
  ToolChoice tool_choice = ToolChoice::interest;            // hierarchical only
};

// All seven, in the order of SPEC §5.
const std::vector<Condition>& conditions();
// By name; an unknown name throws core::InputError listing the known ones.
const Condition& condition(std::string_view name);
// "all" (the seven) or "paper" (the draft's six), else one name.
std::vector<std::string> condition_names(std::string_view selector);

}  // namespace tooluse::learning
