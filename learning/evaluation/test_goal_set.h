#pragma once
// A set of test goals (docs/competence.md): points in one sensory space,
// chosen independently of any learner, at which competence is measured. A
// set is a file (assets/test-goals/*.toml, or a user's): the space, and the
// points as a fixed list or drawn once from the file's own seed, uniformly
// in a box or in a disc (a ring with an inner radius; a ball or a shell in
// more than two dimensions). The draws never touch a trial's random stream.
#include <memory>
#include <string>
#include <vector>

#include "learning/agents/module_graph.h"
#include "learning/models/space.h"
#include "sim/sensory.h"

namespace tooluse::learning {

struct TestGoalSet {
  std::string name;         // the file's stem: what competence.csv's `set` says
  std::string file;         // where it was read (for messages)
  std::string description;
  std::string space;        // the space's name
  // The sensory columns the file declares for its own space, by name
  // (hand_x_37, ...); empty: `space` is one the run knows.
  std::vector<std::string> columns;
  int space_line = 0, columns_line = 0;
  std::string how;  // "uniform", "disc" or "points"
  std::vector<std::vector<double>> points;
  std::vector<int> point_lines;  // per point: the line it is on (the table's, when drawn)
  // fnv1a64 of the space, its columns and the points (their shortest exact
  // text): two sets of one name and other points are told apart.
  std::string fingerprint;
};

// A set by name (assets/test-goals/<name>.toml) or by a path (with a '/' or
// ending in .toml). InputError "file:line: key: message" on any fault.
std::shared_ptr<const TestGoalSet> load_test_goal_set(const std::string& name_or_path);
// The shipped sets (assets/test-goals/*.toml), by name: the defaults of an
// evaluation without --goals.
std::vector<std::shared_ptr<const TestGoalSet>> default_test_goal_sets();

// The set's space for a run's layout and architecture: a space the file
// declares by its columns, else one the architecture declares or the
// layout's own (module_graph.h's names). InputError at the file's line when
// a name is unknown, a column out of range, the space is motor or a point
// has another dimension than the space.
SpaceDef resolve_goal_space(const TestGoalSet& set, const ModuleGraph& graph,
                            const sim::SensoryLayout& layout, int motor_dims);

}  // namespace tooluse::learning
