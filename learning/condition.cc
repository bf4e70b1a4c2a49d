#include "learning/condition.h"

#include "core/error.h"

namespace tooluse::learning {

namespace {

Condition flat(std::string name, std::string description, FlatGoals goals,
               std::string space = "sensory") {
  Condition c;
  c.name = std::move(name);
  c.description = std::move(description);
  c.architecture = Architecture::flat;
  c.flat_goals = goals;
  c.flat_space = std::move(space);
  return c;
}

Condition hierarchy(std::string name, std::string description, ModuleChoice modules,
                    ToolChoice tools) {
  Condition c;
  c.name = std::move(name);
  c.description = std::move(description);
  c.module_choice = modules;
  c.tool_choice = tools;
  return c;
}

Condition authors(Condition c, std::string equals = "") {
  c.authors = true;
  c.equals = std::move(equals);
  return c;
}

}  // namespace

const std::vector<Condition>& conditions() {
  using MC = ModuleChoice;
  using TC = ToolChoice;
  static const std::vector<Condition> all = {
      flat("H0-MB", "flat, random motor babbling: uniform motor commands", FlatGoals::none),
      flat("H0-GB", "flat M -> S (25-D), random goal babbling", FlatGoals::random),
      flat("H0-TR", "flat M -> S (25-D), SAGG-RIAC active goal babbling", FlatGoals::sagg_riac),
      hierarchy("H1", "six modules, epsilon-prop module choice, tool by local interest",
                MC::epsilon_prop, TC::interest),
      hierarchy("H1-GR", "six modules, epsilon-greedy module choice, tool by local interest",
                MC::epsilon_greedy, TC::interest),
      hierarchy("H1-CL", "six modules, epsilon-prop module choice, tool by local competence",
                MC::epsilon_prop, TC::competence),
      hierarchy("H1-RMB", "six modules, random module choice, tool by local competence (extra)",
                MC::random, TC::competence),
      // The authors' January 2016 conditions (their configs/*.json).
      authors(flat("F-RmB", "authors': flat, random motor babbling", FlatGoals::none), "H0-MB"),
      authors(flat("F-RGB", "authors': flat M -> hand+stick1 (columns 1-15), random goals",
                   FlatGoals::random, "hand+stick1")),
      authors(flat("F-AGB", "authors': flat M -> hand+stick1 (columns 1-15), SAGG-RIAC goals",
                   FlatGoals::sagg_riac, "hand+stick1")),
      authors(hierarchy("H-RGB-P-AMB",
                        "authors': six modules, epsilon-prop module choice, tool by local "
                        "competence",
                        MC::epsilon_prop, TC::competence),
              "H1-CL"),
      authors(hierarchy("H-RGB-GR-AMB",
                        "authors': six modules, epsilon-greedy module choice, tool by local "
                        "competence",
                        MC::epsilon_greedy, TC::competence)),
      authors(hierarchy("H-RGB-RMB",
                        "authors': six modules, random module choice, tool by local competence",
                        MC::random, TC::competence),
              "H1-RMB"),
      authors(hierarchy("H-RGB-P-AMB-PGITC",
                        "authors': six modules, epsilon-prop module choice, tool epsilon-prop on "
                        "the tool modules' interests",
                        MC::epsilon_prop, TC::global_interest)),
      authors(hierarchy("H-RGB-P-AMB-RTC",
                        "authors': six modules, epsilon-prop module choice, random tool",
                        MC::epsilon_prop, TC::random)),
  };
  return all;
}

const Condition& condition(std::string_view name) {
  std::string known;
  for (const Condition& c : conditions()) {
    if (c.name == name) return c;
    known += (known.empty() ? "" : ", ") + c.name;
  }
  throw core::InputError("unknown condition '" + std::string(name) + "' (known: " + known +
                         "; or the sets all, paper, authors)");
}

std::vector<std::string> condition_names(std::string_view selector) {
  std::vector<std::string> names;
  if (selector == "all" || selector == "paper" || selector == "authors") {
    for (const Condition& c : conditions()) {
      if ((selector == "authors") != c.authors) continue;
      if (selector == "paper" && c.name == "H1-RMB") continue;
      names.push_back(c.name);
    }
    return names;
  }
  names.push_back(condition(selector).name);
  return names;
}

}  // namespace tooluse::learning
