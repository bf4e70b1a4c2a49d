#pragma once
// A condition (docs/model.md §5): an architecture (a module graph, module_graph.h)
// and the policy that explores with it, read from a condition file
// (assets/conditions/*.toml, docs/experiments.md). The built-ins are the
// files of assets/conditions: the seven of the study and the eight the
// authors ran in January 2016 under their own names, with exactly the
// semantics of their saved configurations (assets/reference/authors-2016/
// configs); `sets.toml` there names the sets `all`, `paper` and `authors`.
// A user's condition is a path to such a file.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "learning/agents/condition_learning.h"
#include "learning/agents/module_choice.h"
#include "learning/agents/module_graph.h"
#include "learning/agents/producer_choice.h"

namespace tooluse::learning {

enum class AgentKind {
  flat,          // one module M -> space, goals by `goals`
  hierarchical,  // any module graph, the babbling module chosen by interest
};
enum class FlatGoals {
  none,       // H0-MB: uniform random motor commands
  random,     // H0-GB: uniform goals in the goal space
  sagg_riac,  // H0-TR: SAGG-RIAC goals in the goal space
};

struct Condition {
  std::string name;         // "H1", ...; a file's stem
  std::string description;  // one line, for --help and the docs
  std::string file;         // the condition file it was read from
  bool builtin = false;     // one of assets/conditions (config.json keeps its old keys)
  std::shared_ptr<const ModuleGraph> graph;
  AgentKind kind = AgentKind::hierarchical;
  FlatGoals flat_goals = FlatGoals::none;  // flat only
  // Flat only: the module's output space, where it samples goals and inverts
  // them ("sensory", "hand+stick1", or a space the architecture declares).
  std::string flat_space;
  ModuleChoice module_choice = ModuleChoice::epsilon_prop;  // hierarchical only
  double module_epsilon = kModuleEpsilon;
  // Hierarchical only: among several modules producing one space (the
  // architecture's [choice], or the condition's `choice`).
  ProducerChoice choice = ProducerChoice::interest;
  double choice_epsilon = kProducerEpsilon;
  // The file's [learning] table: its own rule, measure and window over the
  // profile's (run and sweep options still win over the rule and measure),
  // and the learners' knobs.
  ConditionLearning learning;
  bool authors = false;  // one of the authors' eight (--conditions authors)
  std::string equals;    // a built-in with the same semantics (identical CSV files), or ""
};

// The named sets of built-ins (assets/conditions/sets.toml), in order.
inline constexpr const char* kConditionSets[] = {"all", "paper", "authors", "iros2016"};

// All built-ins: the set `all`, then `authors`, then `iros2016`, then any
// other files of assets/conditions by name. Read once per assets folder.
const std::vector<Condition>& conditions();
// A built-in by name, or a condition file by path (anything with a '/' or
// ending in .toml; a path to a built-in's file is that built-in). An
// unknown name throws core::InputError listing the known ones; a bad file
// throws "file:line: key: message".
Condition condition(std::string_view name_or_path);
// "all" (the seven of docs/model.md §5), "paper" (the draft's six), "authors" (the
// authors' eight), "iros2016" (the authors' next study's, on the iros2016
// profile), else one name or path (returned as given).
std::vector<std::string> condition_names(std::string_view selector);
// Reads one condition file.
Condition load_condition(const std::string& path);

}  // namespace tooluse::learning
