// `tooluse conditions`: the built-in conditions with their descriptions and
// sets; with files, checks each condition file (and its architecture) as a
// run would and prints what it resolves to.
#include <iostream>
#include <memory>

#include "apps/commands.h"
#include "apps/environment_options.h"
#include "learning/agents/condition.h"
#include "sim/environment.h"

namespace tooluse::apps {

namespace {

struct ConditionsOptions {
  EnvironmentOptions environment;
  std::vector<std::string> files;
};

void list_builtins() {
  std::size_t width = 0;
  for (const auto& c : learning::conditions()) width = std::max(width, c.name.size());
  for (const auto& c : learning::conditions()) {
    std::string sets;
    for (const char* set : {"all", "paper", "authors"}) {
      for (const std::string& n : learning::condition_names(set)) {
        if (n == c.name) sets += std::string(sets.empty() ? "" : ", ") + set;
      }
    }
    std::cout << c.name << std::string(width + 2 - c.name.size(), ' ') << c.description;
    if (!c.equals.empty()) std::cout << " (= " << c.equals << ")";
    if (!sets.empty()) std::cout << " [" << sets << "]";
    std::cout << "\n";
  }
}

// Checks a condition against the profile's layout, as a trial would, and
// prints the resolved graph.
void show(const std::string& file, const sim::Environment& env) {
  const learning::Condition c = learning::condition(file);
  const learning::ModuleGraph& g = *c.graph;
  learning::check_against(g, env.layout(), env.motor_dims());
  const nlohmann::json j = learning::to_json(g, env.layout(), env.motor_dims());
  std::cout << c.name << ": " << c.description << "\n  architecture " << g.name << " ("
            << g.file << "): " << g.description << "\n";
  for (const auto& m : j["modules"]) {
    std::cout << "    " << m["name"].get<std::string>() << ": " << m["input"].get<std::string>()
              << " (" << m["input_columns"].get<std::string>() << ") -> "
              << m["output"].get<std::string>() << " (" << m["output_columns"].get<std::string>()
              << ")" << (m["noise"].get<bool>() ? ", exploration noise" : "") << "\n";
  }
  if (c.kind == learning::AgentKind::flat) {
    static const char* goals[] = {"motor babbling", "random goals", "SAGG-RIAC goals"};
    std::cout << "  policy: " << goals[static_cast<int>(c.flat_goals)] << "\n";
  } else {
    std::cout << "  policy: module choice " << learning::to_string(c.module_choice)
              << ", epsilon " << c.module_epsilon << "\n";
    if (!g.choice_space().empty()) {
      std::cout << "  several modules produce '" << g.choice_space() << "': chosen by "
                << learning::to_string(c.choice) << ", epsilon " << c.choice_epsilon << "\n";
    }
  }
}

}  // namespace

void add_conditions_command(CLI::App& app) {
  auto o = std::make_shared<ConditionsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "conditions", "List the built-in conditions, or check condition files and show them");
  cmd->footer(
      "Without FILE: each built-in condition, its description and its sets (--conditions\n"
      "all, paper, authors). With FILEs: each condition file is read and checked against the\n"
      "profile's sensory layout, as a run would, and its modules, spaces (1-based sensory\n"
      "columns) and policy are printed; a mistake is reported as file:line: key: message.\n"
      "Writing conditions and architectures: docs/experiments.md.");
  o->environment.add_to(*cmd);
  cmd->add_option("FILE", o->files, "condition files (.toml) to check");
  cmd->callback([o] {
    if (o->files.empty()) {
      list_builtins();
      return;
    }
    const sim::Environment env = o->environment.make();
    for (const std::string& f : o->files) show(f, env);
  });
}

}  // namespace tooluse::apps
