#pragma once
// The built-in conditions (SPEC §5): the seven of the study, and the eight
// the authors ran in January 2016 under their own names, with exactly the
// semantics of their saved configurations (assets/reference/authors-2016/
// configs). Three of the authors' equal one of ours (`equals`).
#include <string>
#include <string_view>
#include <vector>

#include "learning/module_choice.h"
#include "learning/tool_choice.h"

namespace tooluse::learning {

enum class Architecture { flat, hierarchical };
enum class FlatGoals {
  none,       // H0-MB: uniform random motor commands
  random,     // H0-GB: uniform goals in the goal space
  sagg_riac,  // H0-TR: SAGG-RIAC goals in the goal space
};

struct Condition {
  std::string name;         // "H1", ...
  std::string description;  // one line, for --help and the docs
  Architecture architecture = Architecture::hierarchical;
  FlatGoals flat_goals = FlatGoals::none;  // flat only
  // Flat only: the module's output space, where it samples goals and
  // inverts them: "sensory" (all 25 dims) or a '+'-joined run of adjacent
  // spaces ("hand+stick1": columns 1-15, the authors' flat goal space).
  std::string flat_space = "sensory";
  ModuleChoice module_choice = ModuleChoice::epsilon_prop;  // hierarchical only
  ToolChoice tool_choice = ToolChoice::interest;            // hierarchical only
  bool authors = false;  // one of the authors' eight (--conditions authors)
  std::string equals;    // a built-in with the same semantics (identical CSV files), or ""
};

// All built-ins: the seven of SPEC §5, then the authors' eight.
const std::vector<Condition>& conditions();
// By name; an unknown name throws core::InputError listing the known ones.
const Condition& condition(std::string_view name);
// "all" (the seven of SPEC §5), "paper" (the draft's six), "authors" (the
// authors' eight), else one name.
std::vector<std::string> condition_names(std::string_view selector);

}  // namespace tooluse::learning
