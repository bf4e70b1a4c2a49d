// `tooluse conditions`: the built-in conditions with their descriptions and
// sets; with files, checks each condition file (and its architecture) as a
// run would and prints what it resolves to.
#include <algorithm>
#include <iostream>
#include <memory>

#include "apps/commands.h"
#include "apps/environment_options.h"
#include "core/error.h"
#include "core/number_text.h"
#include "core/toml_reader.h"
#include "learning/agents/condition.h"
#include "learning/experiment/trial.h"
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
    for (const char* set : learning::kConditionSets) {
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

void show_modules(const learning::ModuleGraph& g, const sim::Environment& env) {
  const nlohmann::json j = learning::to_json(g, env.layout(), env.motor_dims());
  for (const auto& m : j["modules"]) {
    std::cout << "    " << m["name"].get<std::string>() << ": " << m["input"].get<std::string>()
              << " (" << m["input_columns"].get<std::string>() << ") -> "
              << m["output"].get<std::string>() << " (" << m["output_columns"].get<std::string>()
              << ")" << (m["noise"].get<bool>() ? ", exploration noise" : "");
    if (m.contains("model")) {
      std::cout << ", model " << m["model"].get<std::string>() << " (k " << m["k"].get<int>()
                << ", sigma " << core::format_number(m["sigma"].get<double>()) << ")";
    }
    std::cout << "\n";
  }
}

// "2^15 = 32768 cells" or "3 x 5 = 15 cells", and the bounds when they are
// not the space's own.
void show_grids(const nlohmann::json& grids) {
  for (const auto& g : grids) {
    const std::vector<int> cells = g["cells"].get<std::vector<int>>();
    std::string shape;
    if (std::all_of(cells.begin(), cells.end(), [&](int c) { return c == cells[0]; })) {
      shape = std::to_string(cells[0]) + "^" + std::to_string(cells.size());
    } else {
      for (std::size_t k = 0; k < cells.size(); ++k) {
        shape += (k ? " x " : "") + std::to_string(cells[k]);
      }
    }
    std::cout << "    " << g["space"].get<std::string>() << ": " << shape << " = "
              << g["total"].get<std::int64_t>() << " cells, bounds " << g["bounds"].dump()
              << "\n";
  }
}

// An architecture file (modules, no policy): its graph against the layout.
void show_architecture(const std::string& file, const sim::Environment& env) {
  const auto g = learning::load_module_graph(file);
  learning::check_against(*g, env.layout(), env.motor_dims());
  std::cout << g->name << " (architecture " << g->file << "): " << g->description << "\n";
  show_modules(*g, env);
  if (!g->choice_space().empty()) {
    std::cout << "  several modules produce '" << g->choice_space() << "': chosen by "
              << learning::to_string(g->choice) << ", epsilon " << g->choice_epsilon
              << " (unless a condition sets its own)\n";
  }
  if (!g->grids.empty()) {
    std::cout << "  declared exploration grids (checked with a condition that uses the "
                 "architecture):\n";
    for (const auto& d : g->grids) std::cout << "    " << d.space << "\n";
  }
  std::cout << "  a condition file names it (architecture = \"" << file
            << "\") and adds a policy: docs/experiments.md\n";
}

// Checks a condition against the profile's layout, as a trial would (a
// trial is built, nothing is run), and prints the resolved graph, policy,
// learning values and exploration grids: what config.json would record.
void show(const std::string& file, const ConditionsOptions& o, const sim::Environment& env) {
  const learning::Condition c = learning::condition(file);
  const learning::ModuleGraph& g = *c.graph;
  learning::TrialConfig config;
  config.profile = o.environment.profile;
  config.engine = o.environment.engine;
  config.contact = o.environment.contact;
  config.condition = file;
  config.iterations = 1;
  const learning::Trial trial(config);
  const nlohmann::json r = trial.resolved_json();
  std::cout << c.name << ": " << c.description << "\n  architecture " << g.name << " ("
            << g.file << "): " << g.description << "\n";
  show_modules(g, env);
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
  std::cout << "  learning (profile '" << r["profile"].get<std::string>()
            << "', its defaults under the file's [learning]):\n";
  for (const char* key : {"learning_rule", "interest", "interest_window", "competence_floor",
                          "neighbour_ties", "choice_ties", "motor_clip", "exploration_noise",
                          "bootstrap_iterations", "deviation_neighbours",
                          "local_interest_neighbours", "sagg_riac"}) {
    if (!r[key].is_null()) std::cout << "    " << key << " = " << r[key].dump() << "\n";
  }
  const nlohmann::json& own = r["condition_learning"];
  std::cout << "  set by the file's [learning]: " << (own.empty() ? "nothing" : own.dump())
            << "\n";
  if (!r["exploration_grids"].empty()) {
    std::cout << "  exploration grids beyond hand, stick1, stick2, object, boxes:\n";
    show_grids(r["exploration_grids"]);
  }
}

// An architecture file holds [[module]] tables and no `architecture` key.
bool is_architecture_file(const std::string& file) {
  try {
    const auto doc = core::TableReader::parse_file(file);
    return doc->contains("module") && !doc->contains("architecture");
  } catch (const core::InputError&) {
    return false;  // the condition reader names the syntax error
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
      "columns), policy, every learning value in force (the profile's defaults under the\n"
      "file's [learning]) and exploration grids are printed; an architecture file shows its\n"
      "modules. A mistake is reported as file:line: key: message.\n"
      "Writing conditions and architectures: docs/experiments.md.");
  o->environment.add_to(*cmd);
  cmd->add_option("FILE", o->files, "condition or architecture files (.toml) to check");
  cmd->callback([o] {
    if (o->files.empty()) {
      list_builtins();
      return;
    }
    const sim::Environment env = o->environment.make();
    for (const std::string& f : o->files) {
      if (is_architecture_file(f)) {
        show_architecture(f, env);
      } else {
        show(f, *o, env);
      }
    }
  });
}

}  // namespace tooluse::apps
