#include "learning/experiment/goal_space_grids.h"

#include <algorithm>

#include "core/error.h"
#include "learning/agents/module_graph.h"
#include "learning/experiment/exploration_measure.h"

namespace tooluse::learning {

namespace {

[[noreturn]] void fail_at(const ModuleGraph& g, int line, const std::string& key,
                          const std::string& message) {
  throw core::InputError(g.file + ":" + std::to_string(line) + ": " + key + ": " + message);
}

bool study_space(const std::string& name) {
  const auto& five = ExplorationMeasure::names();
  return std::find(five.begin(), five.end(), name) != five.end();
}

bool too_big_by_default(int dims) {
  std::uint64_t total = 1;
  for (int c : SpaceGrid::default_cells(dims)) {
    if (total > SpaceGrid::kMaxCells / static_cast<std::uint64_t>(c)) return true;
    total *= static_cast<std::uint64_t>(c);
  }
  return false;
}

GoalSpaceGrid make_grid(const ModuleGraph& g, const SpaceDef& space, const DeclaredGrid* d,
                        int line) {
  const int dims = space.size;
  std::vector<int> cells = SpaceGrid::default_cells(dims);
  std::vector<sim::Interval> bounds = space.bounds;
  if (d) {
    const std::string key = "grids." + d->space;
    if (space.motor) fail_at(g, d->line, key, "the motor space has no exploration grid");
    if (d->cells.size() == 1) {
      cells.assign(dims, d->cells[0]);
    } else if (static_cast<int>(d->cells.size()) == dims) {
      cells = d->cells;
    } else {
      fail_at(g, d->cells_line, key + ".cells",
              "give one count for every dimension or one for each of the " +
                  std::to_string(dims) + " dimensions of '" + d->space + "', not " +
                  std::to_string(d->cells.size()));
    }
    if (!d->bounds.empty()) {
      if (static_cast<int>(d->bounds.size()) != dims) {
        fail_at(g, d->bounds_line, key + ".bounds",
                "give [min, max] for each of the " + std::to_string(dims) + " dimensions of '" +
                    d->space + "', not " + std::to_string(d->bounds.size()));
      }
      for (int j = 0; j < dims; ++j) bounds[j] = {d->bounds[j].first, d->bounds[j].second};
    }
  }
  std::uint64_t total = 1;
  for (int c : cells) {
    if (total > SpaceGrid::kMaxCells / static_cast<std::uint64_t>(c)) {
      fail_at(g, d ? d->cells_line : line,
              d ? "grids." + d->space + ".cells" : "space '" + space.name + "'",
              "the grid of '" + space.name + "' would have more than 2^62 cells" +
                  (d ? "" : " by default: declare one under [grids]"));
    }
    total *= static_cast<std::uint64_t>(c);
  }
  return {space, SpaceGrid(space.name, std::move(cells), std::move(bounds))};
}

}  // namespace

std::vector<GoalSpaceGrid> goal_space_grids(const Condition& condition,
                                            const sim::SensoryLayout& layout, int motor_dims,
                                            bool study_spaces) {
  const ModuleGraph& g = *condition.graph;
  const auto fixed = [&](const std::string& name) { return study_spaces && study_space(name); };
  for (const DeclaredGrid& d : g.grids) {
    if (fixed(d.space)) {
      fail_at(g, d.line, "grids." + d.space,
              "the study's grids of hand, stick1, stick2, object and boxes are fixed; declare "
              "the same columns under another name in [spaces] for a grid of your own");
    }
  }
  // The spaces babbled in, in file order, then the others declared.
  std::vector<std::pair<std::string, int>> names;  // name, line
  auto add = [&](const std::string& name, int line) {
    for (const auto& [n, l] : names) {
      if (n == name) return;
    }
    names.emplace_back(name, line);
  };
  if (!study_spaces) {
    for (const sim::Space& s : layout.spaces()) add(s.name, 0);
  }
  if (condition.kind == AgentKind::hierarchical) {
    for (const ModuleSpec& m : g.modules) add(m.output, m.line);
  } else if (condition.flat_goals != FlatGoals::none) {
    add(condition.flat_space, g.modules.front().line);
  }
  for (const DeclaredGrid& d : g.grids) add(d.space, d.line);
  std::vector<GoalSpaceGrid> out;
  for (const auto& [name, line] : names) {
    if (fixed(name)) continue;
    const DeclaredGrid* declared = nullptr;
    for (const DeclaredGrid& d : g.grids) {
      if (d.space == name) declared = &d;
    }
    SpaceDef space = resolve_space(g, layout, motor_dims, name, line);
    if (!study_spaces && !declared && too_big_by_default(space.size)) {
      // In a scene of its own every element's space is measured already; a
      // space made of them all (a flat condition's 93 columns) has no
      // default grid and is measured by its elements'.
      continue;
    }
    out.push_back(make_grid(g, space, declared, line));
  }
  return out;
}

nlohmann::json to_json(const std::vector<GoalSpaceGrid>& grids) {
  nlohmann::json out = nlohmann::json::array();
  for (const GoalSpaceGrid& s : grids) {
    nlohmann::json bounds = nlohmann::json::array();
    for (const sim::Interval& b : s.grid.bounds()) bounds.push_back({b.min, b.max});
    out.push_back({{"space", s.space.name},
                   {"cells", s.grid.cells_per_dimension()},
                   {"bounds", bounds},
                   {"total", s.grid.total()}});
  }
  return out;
}

}  // namespace tooluse::learning
