#include "learning/agents/condition.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>

#include "core/error.h"
#include "core/named_values.h"
#include "core/toml_reader.h"
#include "learning/agents/learning_params.h"
#include "sim/profile.h"

namespace tooluse::learning {

namespace fs = std::filesystem;

namespace {

bool looks_like_path(std::string_view s) {
  return s.find('/') != std::string_view::npos ||
         (s.size() > 5 && s.substr(s.size() - 5) == ".toml");
}

constexpr std::pair<std::string_view, FlatGoals> kGoals[] = {
    {"motor-babbling", FlatGoals::none},
    {"random", FlatGoals::random},
    {"sagg-riac", FlatGoals::sagg_riac},
};

// An architecture by name (assets/architectures/<name>.toml) or by a path,
// relative to the condition file's folder.
std::string architecture_path(const std::string& condition_file, const std::string& value) {
  if (looks_like_path(value)) {
    const fs::path p(value);
    return p.is_absolute() ? value
                           : (fs::path(condition_file).parent_path() / p).lexically_normal().string();
  }
  return sim::assets_dir() + "/architectures/" + value + ".toml";
}

double epsilon_at(core::TableReader& t, std::string_view key) {
  const double e = t.number(key);
  if (!(e >= 0 && e <= 1)) t.fail(key, "must be in [0, 1]");
  return e;
}

struct Builtins {
  std::vector<Condition> all;
  std::map<std::string, std::vector<std::string>> sets;  // kConditionSets
};

Builtins read_builtins(const std::string& dir) {
  Builtins b;
  const std::string sets_file = dir + "/sets.toml";
  auto doc = core::TableReader::parse_file(sets_file);
  core::TableReader sets(*doc, sets_file, "");
  std::vector<std::string> order;
  for (const char* set : kConditionSets) {
    std::vector<std::string>& names = b.sets[set];
    const toml::array* a = sets.raw().get_as<toml::array>(set);
    if (!a) sets.fail(set, "expected an array of condition names");
    for (const auto& n : *a) {
      const auto* s = n.as_string();
      if (!s) sets.fail(set, "expected condition names (strings)");
      names.push_back(s->get());
      if (std::find(order.begin(), order.end(), s->get()) == order.end()) {
        order.push_back(s->get());
      }
    }
  }
  for (auto&& [key, node] : sets.raw()) {
    const std::string k(key.str());
    if (std::find(std::begin(kConditionSets), std::end(kConditionSets), k) ==
        std::end(kConditionSets)) {
      sets.fail(k, "unknown set (known: all, paper, authors, iros2016)");
    }
  }
  // Files not in any set follow, by name.
  std::vector<std::string> others;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string stem = e.path().stem().string();
    if (e.path().extension() == ".toml" && stem != "sets" &&
        std::find(order.begin(), order.end(), stem) == order.end()) {
      others.push_back(stem);
    }
  }
  std::sort(others.begin(), others.end());
  order.insert(order.end(), others.begin(), others.end());
  const auto& authors = b.sets["authors"];
  for (const std::string& name : order) {
    const std::string path = dir + "/" + name + ".toml";
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      throw core::InputError(sets_file + ": condition '" + name + "' has no file " + path);
    }
    Condition c = load_condition(path);
    c.builtin = true;
    c.authors = std::find(authors.begin(), authors.end(), name) != authors.end();
    b.all.push_back(std::move(c));
  }
  return b;
}

const Builtins& builtins() {
  static std::mutex mutex;
  static std::map<std::string, Builtins> cache;  // by assets folder
  const std::string dir = sim::assets_dir() + "/conditions";
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(dir);
  if (it == cache.end()) it = cache.emplace(dir, read_builtins(dir)).first;
  return it->second;
}

}  // namespace

Condition load_condition(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw core::InputError("condition file '" + path + "' does not exist or is not a file");
  }
  auto doc = core::TableReader::parse_file(path);
  core::TableReader t(*doc, path, "");
  // A misspelt key first: the checks below would otherwise speak of the key
  // it was meant to be as missing.
  t.expect_keys({"description", "architecture", "goals", "module_choice", "epsilon", "choice",
                 "choice_epsilon", "equals", "learning"});
  Condition c;
  c.file = path;
  c.name = fs::path(path).stem().string();
  c.description = t.string("description");
  const std::string arch = t.string("architecture");
  const std::string arch_path = architecture_path(path, arch);
  if (!fs::is_regular_file(arch_path, ec)) {
    t.fail("architecture", "no architecture file '" + arch_path + "'");
  }
  c.graph = load_module_graph(arch_path);
  const ModuleGraph& g = *c.graph;
  if (t.has("goals") == t.has("module_choice")) {
    t.fail(t.has("goals") ? "module_choice" : "goals",
           "give exactly one of `goals` (one-module architectures: motor-babbling, random, "
           "sagg-riac) and `module_choice` (epsilon-prop, epsilon-greedy, random)");
  }
  if (t.has("goals")) {
    c.kind = AgentKind::flat;
    c.flat_goals = t.named("goals", [](const std::string& s) {
      return core::parse_named(std::span<const core::NamedValue<FlatGoals>>(kGoals), s, "goals");
    });
    if (g.modules.size() != 1 || g.modules[0].input != "motor") {
      t.fail("goals", "goals `" + std::string(core::name_of(
                          std::span<const core::NamedValue<FlatGoals>>(kGoals), c.flat_goals)) +
                          "` need an architecture of one module whose input is motor; '" +
                          g.file + "' has " + std::to_string(g.modules.size()) + " modules");
    }
    c.flat_space = g.modules[0].output;
    for (const char* k : {"epsilon", "choice", "choice_epsilon"}) {
      if (t.has(k)) t.fail(k, "applies to `module_choice` only");
    }
  } else {
    c.kind = AgentKind::hierarchical;
    c.module_choice = t.named("module_choice", parse_module_choice);
    if (t.has("epsilon")) c.module_epsilon = epsilon_at(t, "epsilon");
    c.choice = g.choice;
    c.choice_epsilon = g.choice_epsilon;
    for (const char* k : {"choice", "choice_epsilon"}) {
      if (t.has(k) && g.choice_space().empty()) {
        t.fail(k, "no space of '" + g.file +
                      "' is produced by several modules, so there is nothing to choose");
      }
    }
    if (t.has("choice")) c.choice = t.named("choice", parse_producer_choice);
    if (t.has("choice_epsilon")) c.choice_epsilon = epsilon_at(t, "choice_epsilon");
  }
  if (t.has("equals")) c.equals = t.string("equals");
  if (t.has("learning")) {
    core::TableReader l = t.table("learning");
    c.learning = read_condition_learning(l, c.kind == AgentKind::hierarchical,
                                         c.kind == AgentKind::flat &&
                                             c.flat_goals == FlatGoals::sagg_riac);
  }
  t.finish();
  return c;
}

const std::vector<Condition>& conditions() { return builtins().all; }

Condition condition(std::string_view name_or_path) {
  const std::string s(name_or_path);
  if (looks_like_path(s)) {
    std::error_code ec;
    for (const Condition& c : conditions()) {
      if (fs::equivalent(c.file, s, ec)) return c;
    }
    return load_condition(s);
  }
  std::string known;
  for (const Condition& c : conditions()) {
    if (c.name == name_or_path) return c;
    known += (known.empty() ? "" : ", ") + c.name;
  }
  throw core::InputError("unknown condition '" + s + "' (known: " + known +
                         "; or the sets all, paper, authors; or a path to a condition file)");
}

std::vector<std::string> condition_names(std::string_view selector) {
  const auto& sets = builtins().sets;
  if (auto it = sets.find(std::string(selector)); it != sets.end()) return it->second;
  condition(selector);  // throws on an unknown name or a bad file
  return {std::string(selector)};
}

}  // namespace tooluse::learning
