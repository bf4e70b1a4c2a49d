#pragma once
// A module graph read from an architecture file (assets/architectures/
// *.toml, docs/experiments.md): the spaces the modules read and write, the
// modules, and the rule that chooses among several modules producing one
// space. The graph follows from the spaces: a module whose input is another
// module's output gets its goals by that module's inverse; a chain ends at a
// module whose input is `motor`.
//
// Spaces are named. Every file knows `motor`, `sensory` (the whole sensory
// vector), the sensory layout's own (hand, stick1, ...: the profile's
// environment defines them) and runs of adjacent ones joined by '+'
// ("hand+stick1"); a file declares more as lists of 1-based sensory columns
// (`[spaces] hand_stick1 = "1-15"`). Declared spaces live with the
// architecture that uses them: which columns a learner groups is part of
// the learner, not of the environment.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "learning/agents/module_model.h"
#include "learning/agents/producer_choice.h"
#include "learning/models/space.h"
#include "sim/sensory.h"

namespace tooluse::learning {

struct DeclaredSpace {
  std::string name;
  std::vector<int> columns;  // 1-based, ascending, distinct
  int line = 0;
};

// An exploration grid the file declares for a space ([grids.<space>]): the
// cells per dimension (one count for every dimension, or one each) and,
// optionally, its bounds (default: the space's). Checked against the layout
// where the grids are made (learning/experiment/goal_space_grids.h).
struct DeclaredGrid {
  std::string space;
  std::vector<int> cells;
  std::vector<std::pair<double, double>> bounds;  // empty: the space's own
  int line = 0, cells_line = 0, bounds_line = 0;  // of the table, its cells, its bounds
};

struct ModuleSpec {
  std::string name;
  std::string input;   // a space name
  std::string output;  // a space name (not motor)
  bool noise = false;  // adds exploration noise to its inverses (the motor module)
  ModuleModel model;   // `model`, `k`, `sigma`: which sensorimotor model it learns with
  int line = 0;
};

inline constexpr std::size_t kMaxModules = 32;  // learner masks are 32-bit

struct ModuleGraph {
  std::string name;  // the file's stem
  std::string file;  // where it was read (for messages)
  std::string description;
  std::vector<DeclaredSpace> spaces;
  std::vector<DeclaredGrid> grids;
  std::vector<ModuleSpec> modules;  // in file order: the order of module choice and CSV columns
  ProducerChoice choice = ProducerChoice::interest;  // among several producers of a space
  double choice_epsilon = kProducerEpsilon;
  int choice_line = 0;
  // Derived: per module, the modules producing its input, in file order
  // (empty: the input is motor).
  std::vector<std::vector<int>> producers;

  // The one space several modules produce, or "" (a file may have one).
  std::string choice_space() const;
};

// Reads and checks a file: syntax, unknown keys, duplicate names, columns,
// a module whose input and output are one space, an input no module
// produces, cycles; every error is "file:line: key: message".
std::shared_ptr<const ModuleGraph> load_module_graph(const std::string& path);

// A space of the graph by name, against a sensory layout; InputError with
// the file and `line` when a name is unknown or a column out of range.
SpaceDef resolve_space(const ModuleGraph& g, const sim::SensoryLayout& layout, int motor_dims,
                       const std::string& name, int line);
// Checks everything that needs the layout (columns in range, names known,
// a module's input and output overlapping), with file:line.
void check_against(const ModuleGraph& g, const sim::SensoryLayout& layout, int motor_dims);

// What ran, resolved to columns: for config.json of a condition from a file.
nlohmann::json to_json(const ModuleGraph& g, const sim::SensoryLayout& layout, int motor_dims);

}  // namespace tooluse::learning
