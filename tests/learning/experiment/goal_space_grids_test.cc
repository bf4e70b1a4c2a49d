#include "learning/experiment/goal_space_grids.h"

#include <gtest/gtest.h>

#include "learning/agents/condition.h"
#include "learning/experiment/trial.h"
#include "sim/environment.h"
#include "tests/learning/agents/file_errors.h"

namespace tooluse::learning {
namespace {

const sim::Environment& env() {
  static const sim::Environment e(sim::load_profile("paper"), sim::EngineKind::analytic);
  return e;
}

std::vector<GoalSpaceGrid> grids_of(const std::string& name) {
  return goal_space_grids(condition(name), env().layout(), env().motor_dims());
}

// A condition of one flat module over `space`, its architecture declaring
// `declarations` (spaces and grids).
std::string flat_condition(const std::string& declarations, const std::string& space) {
  const std::string arch = testing::write_file(
      "grid_arch", "description = \"a\"\n" + declarations +
                       "[[module]]\nname = \"m\"\ninput = \"motor\"\noutput = \"" + space +
                       "\"\n");
  return testing::write_file("grid_cond", "description = \"c\"\narchitecture = \"" + arch +
                                              "\"\ngoals = \"random\"\n");
}

std::string error_for(const std::string& declarations, const std::string& space) {
  const std::string file = flat_condition(declarations, space);
  try {
    goal_space_grids(load_condition(file), env().layout(), env().motor_dims());
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    return m.substr(m.find(".toml:") + 6);  // the architecture's line onwards
  }
  return "no error";
}

TEST(GoalSpaceGrids, TheBuiltInsBeyondTheFive) {
  // The hierarchies babble in the five: nothing more.
  for (const char* c : {"H1", "H1-CL", "H-RGB-P-AMB-PGITC"}) EXPECT_TRUE(grids_of(c).empty()) << c;
  // Motor babbling has no goal space.
  EXPECT_TRUE(grids_of("H0-MB").empty());
  EXPECT_TRUE(grids_of("F-RmB").empty());
  // Flat goal babbling in all of S, or in columns 1-15.
  for (const char* c : {"H0-GB", "H0-TR"}) {
    const auto g = grids_of(c);
    ASSERT_EQ(g.size(), 1u) << c;
    EXPECT_EQ(g[0].space.name, "sensory");
    EXPECT_EQ(g[0].grid.total(), std::int64_t(1) << 25);
  }
  for (const char* c : {"F-RGB", "F-AGB"}) {
    const auto g = grids_of(c);
    ASSERT_EQ(g.size(), 1u) << c;
    EXPECT_EQ(g[0].space.name, "hand+stick1");
    EXPECT_EQ(g[0].grid.total(), 32768);
    EXPECT_EQ(g[0].grid.bounds()[9].min, -1.5);  // stick 1's far end x
  }
}

TEST(GoalSpaceGrids, ADeclaredTwoDimensionalGrid) {
  // The sphere's final x, y as a space of its own, on a 10 x 20 grid over
  // part of the plane.
  const std::string file = flat_condition(
      "[spaces]\nfinal_xy = \"22-23\"\n[grids.final_xy]\ncells = [10, 20]\n"
      "bounds = [[-1, 1], [0, 2]]\n",
      "final_xy");
  const auto g = goal_space_grids(load_condition(file), env().layout(), env().motor_dims());
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].grid.total(), 200);
  EXPECT_EQ(g[0].grid.cells_per_dimension(), (std::vector<int>{10, 20}));
  EXPECT_EQ(g[0].grid.bounds()[1].max, 2.0);
  // By default: 100 x 100 over the space's own bounds.
  const auto d = goal_space_grids(
      load_condition(flat_condition("[spaces]\nfinal_xy = \"22-23\"\n", "final_xy")),
      env().layout(), env().motor_dims());
  EXPECT_EQ(d[0].grid.cells_per_dimension(), (std::vector<int>{100, 100}));
  EXPECT_EQ(d[0].grid.bounds()[0].min, -2.0);
}

TEST(GoalSpaceGrids, ADeclaredSixDimensionalGridAndItsDefault) {
  const std::string spaces = "[spaces]\nsticks_end = \"13-15, 19-21\"\n";
  const auto d = goal_space_grids(load_condition(flat_condition(spaces, "sticks_end")),
                                  env().layout(), env().motor_dims());
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].grid.total(), 10000);  // 5^4 x 4^2
  const auto g = goal_space_grids(
      load_condition(flat_condition(spaces + "[grids.sticks_end]\ncells = 3\n", "sticks_end")),
      env().layout(), env().motor_dims());
  EXPECT_EQ(g[0].grid.total(), 729);
  EXPECT_EQ(g[0].grid.bounds()[0].min, 0.0);  // stick 1's far end y: [0, 1.5]
  EXPECT_EQ(to_json(g)[0]["cells"], nlohmann::json(std::vector<int>(6, 3)));
}

TEST(GoalSpaceGrids, ASpaceNoModuleBabblesInMayBeMeasuredToo) {
  // A flat condition on all of S that also measures hand+stick1, so that
  // it compares with F-RGB there.
  const std::string file =
      flat_condition("[grids.\"hand+stick1\"]\ncells = 2\n", "sensory");
  const auto g = goal_space_grids(load_condition(file), env().layout(), env().motor_dims());
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].space.name, "sensory");
  EXPECT_EQ(g[1].space.name, "hand+stick1");
  EXPECT_EQ(g[1].grid.total(), 32768);
}

TEST(GoalSpaceGrids, BadDeclarationsNameTheLineAndKey) {
  EXPECT_EQ(error_for("[grids.object]\ncells = 5\n", "sensory"),
            "2: grids.object: the study's grids of hand, stick1, stick2, object and boxes are "
            "fixed; declare the same columns under another name in [spaces] for a grid of "
            "your own");
  EXPECT_EQ(error_for("[spaces]\nxy = \"22-23\"\n[grids.xy]\ncells = [1, 2, 3]\n", "xy"),
            "5: grids.xy.cells: give one count for every dimension or one for each of the 2 "
            "dimensions of 'xy', not 3");
  EXPECT_EQ(error_for("[spaces]\nxy = \"22-23\"\n[grids.xy]\ncells = 4\nbounds = [[0, 1]]\n",
                      "xy"),
            "6: grids.xy.bounds: give [min, max] for each of the 2 dimensions of 'xy', not 1");
  EXPECT_NE(error_for("[grids.nowhere]\ncells = 4\n", "sensory").find("nowhere"),
            std::string::npos);
  EXPECT_EQ(error_for("[grids.sensory]\ncells = 1000\n", "sensory"),
            "3: grids.sensory.cells: the grid of 'sensory' would have more than 2^62 cells");
}

TEST(GoalSpaceGrids, TheArchitectureReaderChecksTheTable) {
  auto error = [](const std::string& grids) {
    return testing::error_of("grid_table",
                             "description = \"a\"\n" + grids +
                                 "[[module]]\nname = \"m\"\ninput = \"motor\"\noutput = \"hand\"\n",
                             [](const std::string& p) { load_module_graph(p); });
  };
  EXPECT_EQ(error("[grids.x]\nbounds = [[0, 1]]\n"),
            "2: grids.x.cells: missing: the cells per dimension (one count, or one each)");
  EXPECT_EQ(error("[grids.x]\ncells = 0\n"), "3: grids.x.cells: must be in 1..1000000, got 0");
  EXPECT_EQ(error("[grids.x]\ncells = [2, 0]\n"),
            "3: grids.x.cells: each count must be in 1..1000000, got 0");
  EXPECT_EQ(error("[grids.x]\ncells = 2\nbounds = [[1, 0]]\n"),
            "4: grids.x.bounds: each [min, max] needs min < max");
  EXPECT_EQ(error("[grids.x]\ncells = 2\nsize = 3\n"), "4: grids.x.size: unknown key");
}

TEST(GoalSpaceGrids, ATrialWritesTheirRowsAfterTheFive) {
  TrialConfig c;
  c.condition = "F-RGB";
  c.profile = "cogsci2016";
  c.iterations = 200;
  c.measure_every = 100;
  Trial t(c);
  while (!t.finished()) t.step();
  const TrialTables& tab = t.tables();
  EXPECT_EQ(tab.goal_spaces, std::vector<std::string>{"hand+stick1"});
  EXPECT_EQ(tab.goal_totals, std::vector<std::int64_t>{32768});
  ASSERT_EQ(tab.exploration.size(), 3u);
  std::int64_t before = 0;
  for (const ExplorationRow& row : tab.exploration) {
    ASSERT_EQ(row.goal_cells.size(), 1u);
    EXPECT_GE(row.goal_cells[0], before);
    before = row.goal_cells[0];
  }
  EXPECT_GT(before, 1);
  EXPECT_LE(before, 300);  // at most one new cell an iteration
  EXPECT_EQ(t.resolved_json()["exploration_grids"][0]["space"], "hand+stick1");
}

}  // namespace
}  // namespace tooluse::learning
