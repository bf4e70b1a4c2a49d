#include "learning/agents/module_graph.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <set>

#include "core/error.h"
#include "core/toml_reader.h"

namespace tooluse::learning {

namespace {

[[noreturn]] void fail_at(const ModuleGraph& g, int line, const std::string& key,
                          const std::string& message) {
  throw core::InputError(g.file + ":" + std::to_string(line) + ": " + key + ": " + message);
}

// "1-15", "1-6, 10-12", "19": 1-based columns, ascending and distinct.
std::vector<int> parse_columns(core::TableReader& t, const std::string& key) {
  const std::string text = t.string(key);
  std::vector<int> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    std::string part = text.substr(start, comma == std::string::npos ? std::string::npos
                                                                     : comma - start);
    part.erase(0, part.find_first_not_of(' '));
    part.erase(part.find_last_not_of(' ') + 1);
    auto number = [&](const std::string& s) {
      if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 6) {
        t.fail(key, "'" + text + "' is not a list of columns such as \"1-15\" or \"1-6, 10-12\"");
      }
      const int v = std::stoi(s);
      if (v < 1) t.fail(key, "columns count from 1, got " + s);
      return v;
    };
    const std::size_t dash = part.find('-');
    const int lo = number(dash == std::string::npos ? part : part.substr(0, dash));
    const int hi = dash == std::string::npos ? lo : number(part.substr(dash + 1));
    if (hi < lo) t.fail(key, "range " + part + " runs backwards");
    for (int c = lo; c <= hi; ++c) {
      if (!out.empty() && c <= out.back()) {
        t.fail(key, "columns must be ascending and distinct ('" + text + "' repeats or goes back at " +
                        std::to_string(c) + ")");
      }
      out.push_back(c);
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

bool valid_name(const std::string& n) {
  return !n.empty() && std::all_of(n.begin(), n.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

void derive_producers(ModuleGraph& g) {
  const int n = static_cast<int>(g.modules.size());
  g.producers.assign(n, {});
  for (int k = 0; k < n; ++k) {
    const ModuleSpec& m = g.modules[k];
    if (m.input == "motor") continue;
    for (int j = 0; j < n; ++j) {
      if (g.modules[j].output == m.input) g.producers[k].push_back(j);
    }
    if (g.producers[k].empty()) {
      fail_at(g, m.line, "module[" + std::to_string(k) + "].input",
              "no module produces space '" + m.input +
                  "' (and it is not motor): this module's goals cannot reach the motor space");
    }
  }
  // Cycles: a module must not (transitively) produce its own input.
  std::vector<int> state(n, 0);  // 0 new, 1 on the path, 2 done
  std::function<void(int)> visit = [&](int k) {
    state[k] = 1;
    for (int j : g.producers[k]) {
      if (state[j] == 1) {
        fail_at(g, g.modules[k].line, "module[" + std::to_string(k) + "].input",
                "a cycle: '" + g.modules[j].name + "' produces '" + g.modules[k].input +
                    "' and depends on '" + g.modules[k].name + "'");
      }
      if (state[j] == 0) visit(j);
    }
    state[k] = 2;
  };
  for (int k = 0; k < n; ++k) {
    if (state[k] == 0) visit(k);
  }
  std::set<std::string> shared;
  for (int k = 0; k < n; ++k) {
    if (g.producers[k].size() > 1) shared.insert(g.modules[k].input);
  }
  if (shared.size() > 1) {
    fail_at(g, g.choice_line, "choice",
            "several modules produce each of " + std::to_string(shared.size()) +
                " spaces; one such space per architecture is supported");
  }
}

}  // namespace

std::string ModuleGraph::choice_space() const {
  for (std::size_t k = 0; k < modules.size(); ++k) {
    if (producers[k].size() > 1) return modules[k].input;
  }
  return "";
}

std::shared_ptr<const ModuleGraph> load_module_graph(const std::string& path) {
  namespace fs = std::filesystem;
  auto doc = core::TableReader::parse_file(path);
  core::TableReader root(*doc, path, "");
  auto g = std::make_shared<ModuleGraph>();
  g->file = path;
  g->name = fs::path(path).stem().string();
  g->description = root.string("description");
  if (root.has("spaces")) {
    core::TableReader spaces = root.table("spaces");
    for (auto&& [key, node] : spaces.raw()) {
      const std::string name(key.str());
      if (!valid_name(name)) {
        spaces.fail(name, "a space name is letters, digits, '_' and '-' only");
      }
      if (name == "motor" || name == "sensory") spaces.fail(name, "'" + name + "' is built in");
      g->spaces.push_back({name, parse_columns(spaces, name), spaces.line(name)});
    }
    spaces.finish();
  }
  if (root.has("grids")) {
    core::TableReader grids = root.table("grids");
    for (auto&& [key, node] : grids.raw()) {
      const std::string name(key.str());
      core::TableReader t = grids.table(name);
      DeclaredGrid d{name, {}, {}, grids.line(name), t.line("cells"), t.line("bounds")};
      if (!t.has("cells")) t.fail("cells", "missing: the cells per dimension (one count, or one each)");
      if (t.raw().get("cells")->is_integer()) {
        d.cells.push_back(static_cast<int>(t.integer_in("cells", 1, 1000000)));
      } else {
        for (std::int64_t c : t.integers("cells")) {
          if (c < 1 || c > 1000000) {
            t.fail("cells", "each count must be in 1..1000000, got " + std::to_string(c));
          }
          d.cells.push_back(static_cast<int>(c));
        }
      }
      if (t.has("bounds")) {
        for (const auto& row : t.number_rows("bounds", 2)) {
          if (!(row[0] < row[1])) t.fail("bounds", "each [min, max] needs min < max");
          d.bounds.emplace_back(row[0], row[1]);
        }
      }
      t.finish();
      g->grids.push_back(std::move(d));
    }
    grids.finish();
  }
  std::set<std::string> names;
  std::vector<core::TableReader> module_tables = root.tables("module");
  if (module_tables.empty() || module_tables.size() > kMaxModules) {
    root.fail("module", "an architecture has 1 to " + std::to_string(kMaxModules) +
                            " modules ([[module]] tables), this one " +
                            std::to_string(module_tables.size()));
  }
  for (core::TableReader& m : module_tables) {
    ModuleSpec s;
    s.line = m.line("name");
    s.name = m.string("name");
    if (!valid_name(s.name)) m.fail("name", "a module name is letters, digits, '_' and '-' only");
    if (!names.insert(s.name).second) m.fail("name", "two modules are named '" + s.name + "'");
    s.input = m.string("input");
    s.output = m.string("output");
    if (s.output == "motor") m.fail("output", "a module's output is a sensory space, not motor");
    if (s.output == s.input) m.fail("output", "the input and the output are one space");
    s.noise = m.has("noise") ? m.boolean("noise") : s.input == "motor";
    if (m.has("model")) s.model.kind = m.named("model", parse_model_kind);
    if (s.model.kind == ModelKind::lwlr) {
      if (m.has("k")) {
        const std::int64_t k = m.integer("k");
        if (k < 1 || k > 1000000) m.fail("k", "must be in 1..1000000, got " + std::to_string(k));
        s.model.k = static_cast<int>(k);
      }
      if (m.has("sigma")) {
        s.model.sigma = m.number("sigma");
        if (!(s.model.sigma > 0) || !std::isfinite(s.model.sigma)) {
          m.fail("sigma", "must be a finite number > 0");
        }
      }
    } else {
      for (const char* key : {"k", "sigma"}) {
        if (m.has(key)) {
          m.fail(key, "applies to model = \"lwlr\" only; this module's model is \"" +
                          std::string(to_string(s.model.kind)) + "\"");
        }
      }
    }
    m.finish();
    g->modules.push_back(std::move(s));
  }
  g->choice_line = root.line("choice");
  if (root.has("choice")) {
    core::TableReader c = root.table("choice");
    g->choice = c.named("rule", parse_producer_choice);
    if (c.has("epsilon")) {
      g->choice_epsilon = c.number("epsilon");
      if (!(g->choice_epsilon >= 0 && g->choice_epsilon <= 1)) {
        c.fail("epsilon", "must be in [0, 1]");
      }
    }
    c.finish();
  }
  root.finish();
  derive_producers(*g);
  if (root.has("choice") && g->choice_space().empty()) {
    fail_at(*g, g->choice_line, "choice",
            "no space is produced by several modules here, so there is nothing to choose; "
            "remove [choice]");
  }
  return g;
}

SpaceDef resolve_space(const ModuleGraph& g, const sim::SensoryLayout& layout, int motor_dims,
                       const std::string& name, int line) {
  if (name == "motor") return motor_space(motor_dims);
  for (const DeclaredSpace& d : g.spaces) {
    if (d.name != name) continue;
    std::vector<int> zero_based;
    for (int c : d.columns) {
      if (c > layout.dims()) {
        fail_at(g, d.line, "spaces." + name,
                "column " + std::to_string(c) + " is out of range: the sensory vector has " +
                    std::to_string(layout.dims()) + " columns");
      }
      zero_based.push_back(c - 1);
    }
    return sensory_columns(layout, name, zero_based);
  }
  try {
    return sensory_space(layout, name);
  } catch (const core::InputError& e) {
    fail_at(g, line, "space '" + name + "'",
            std::string(e.what()) + "; or declare it under [spaces]");
  }
}

void check_against(const ModuleGraph& g, const sim::SensoryLayout& layout, int motor_dims) {
  for (const DeclaredSpace& d : g.spaces) {
    for (const sim::Space& s : layout.spaces()) {
      if (s.name == d.name) {
        fail_at(g, d.line, "spaces." + d.name, "'" + d.name + "' is the layout's own space");
      }
    }
    resolve_space(g, layout, motor_dims, d.name, d.line);
  }
  for (std::size_t k = 0; k < g.modules.size(); ++k) {
    const ModuleSpec& m = g.modules[k];
    const SpaceDef in = resolve_space(g, layout, motor_dims, m.input, m.line);
    const SpaceDef out = resolve_space(g, layout, motor_dims, m.output, m.line);
    if (in.motor) continue;
    const std::vector<int> a = in.columns(), b = out.columns();
    for (int c : a) {
      if (std::find(b.begin(), b.end(), c) != b.end()) {
        fail_at(g, m.line, "module[" + std::to_string(k) + "]",
                "its input '" + m.input + "' and output '" + m.output + "' share column " +
                    std::to_string(c + 1));
      }
    }
  }
}

nlohmann::json to_json(const ModuleGraph& g, const sim::SensoryLayout& layout, int motor_dims) {
  nlohmann::json j;
  j["name"] = g.name;
  j["description"] = g.description;
  nlohmann::json modules = nlohmann::json::array();
  // 1-based runs, as a file writes them: "1-9", "1-2, 10-11, 20".
  auto columns = [&](const std::string& space, int line) {
    const SpaceDef s = resolve_space(g, layout, motor_dims, space, line);
    if (s.motor) return std::string("motor");
    const std::vector<int> c = s.columns();
    std::string text;
    for (std::size_t i = 0; i < c.size();) {
      std::size_t j = i;
      while (j + 1 < c.size() && c[j + 1] == c[j] + 1) ++j;
      // Appended piece by piece: `"-" + std::to_string(...)` makes GCC 12
      // warn (-Wrestrict, a false positive in its inlined string copy).
      if (!text.empty()) text += ", ";
      text += std::to_string(c[i] + 1);
      if (j > i) {
        text += '-';
        text += std::to_string(c[j] + 1);
      }
      i = j + 1;
    }
    return text;
  };
  for (const ModuleSpec& m : g.modules) {
    nlohmann::json module = {{"name", m.name},
                             {"input", m.input},
                             {"input_columns", columns(m.input, m.line)},
                             {"output", m.output},
                             {"output_columns", columns(m.output, m.line)},
                             {"noise", m.noise}};
    // Only a module that says otherwise names its model: a nearest-neighbour
    // module's record is what it was before models had a choice (the same
    // config.json, the same fingerprints).
    if (m.model.kind != ModelKind::nn) {
      module["model"] = to_string(m.model.kind);
      module["k"] = m.model.k;
      module["sigma"] = m.model.sigma;
    }
    modules.push_back(std::move(module));
  }
  j["modules"] = modules;
  const std::string shared = g.choice_space();
  j["choice_space"] = shared.empty() ? nlohmann::json() : nlohmann::json(shared);
  return j;
}

}  // namespace tooluse::learning
