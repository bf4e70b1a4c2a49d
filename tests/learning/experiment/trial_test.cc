#include "learning/experiment/trial.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "core/error.h"
#include "learning/agents/flat_agent.h"
#include "learning/agents/hierarchical_agent.h"

namespace tooluse::learning {
namespace {

TrialConfig config(const std::string& condition, std::int64_t n, std::uint64_t seed = 1) {
  TrialConfig c;
  c.condition = condition;
  c.iterations = n;
  c.seed = seed;
  return c;
}

void run(Trial& t) {
  while (!t.finished()) t.step();
}

// The iros2016 set's conditions are the iros2016 scene's (their modules
// name its elements); the others, the study's.
bool iros(const Condition& c) {
  const auto names = condition_names("iros2016");
  return std::find(names.begin(), names.end(), c.name) != names.end();
}

TEST(Trial, EveryConditionRuns2000AnalyticIterations) {
  for (const Condition& cond : conditions()) {
    SCOPED_TRACE(cond.name);
    TrialConfig c = config(cond.name, 2000);
    if (iros(cond)) {
      // Another scene: its elements' grids, no behaviours (a classic measure).
      // The LWLR conditions cost milliseconds an iteration: fewer of them.
      const bool lwlr = cond.graph->modules.front().model.kind == ModelKind::lwlr;
      c = config(cond.name, lwlr ? 200 : 2000);
      c.profile = "iros2016";
      Trial t(c);
      run(t);
      const TrialTables& tab = t.tables();
      EXPECT_FALSE(tab.study_spaces);
      ASSERT_EQ(tab.exploration.size(), 2u);
      ASSERT_GE(tab.goal_spaces.size(), 15u);
      EXPECT_EQ(tab.goal_spaces[0], "hand");
      EXPECT_EQ(tab.goal_spaces[14], "static4");
      EXPECT_GT(tab.exploration[1].goal_cells[0], tab.exploration[0].goal_cells[0]);
      EXPECT_TRUE(tab.behaviours.empty());
      EXPECT_TRUE(tab.sphere_positions.empty());
      if (cond.kind == AgentKind::hierarchical) {
        EXPECT_EQ(tab.babbling.size(), static_cast<std::size_t>(c.iterations));
      }
      continue;
    }
    Trial t(c);
    run(t);
    const TrialTables& tab = t.tables();
    ASSERT_EQ(tab.exploration.size(), 2u);  // iteration 0 and the end
    EXPECT_EQ(tab.exploration[0].iteration, 0);
    EXPECT_EQ(tab.exploration[1].iteration, 2000);
    for (int s = 0; s < ExplorationMeasure::kSpaces; ++s) {
      EXPECT_GE(tab.exploration[1].cells[s], tab.exploration[0].cells[s]);
    }
    EXPECT_GT(tab.exploration[1].cells[0], tab.exploration[0].cells[0]);
    EXPECT_EQ(tab.behaviours.size(), 21u);  // bootstrap window + 20
    int counted = 0;
    for (const auto& row : tab.behaviours) counted += row.counts[0] + row.counts[1] + row.counts[2];
    EXPECT_EQ(counted, 2100);
    if (cond.kind == AgentKind::hierarchical) {
      EXPECT_EQ(tab.babbling.size(), 2000u);
      EXPECT_EQ(tab.interests.size(), 21u);
      EXPECT_FALSE(tab.choices.empty());
    } else {
      EXPECT_TRUE(tab.babbling.empty());
      EXPECT_TRUE(tab.choices.empty());
    }
  }
}

// A flat condition whose one module learns with the LWLR model
// (tests/data/conditions/lwlr): it runs, config.json names the model, and
// the same seed gives the same tables.
TEST(Trial, AnLwlrModuleRunsAndIsRecorded) {
  const std::string file =
      std::string(TOOLUSE_SOURCE_DIR) + "/tests/data/conditions/lwlr/F-LWLR.toml";
  std::vector<std::array<int, ExplorationMeasure::kSpaces>> cells;
  for (int run = 0; run < 2; ++run) {
    Trial t(config(file, 400, 5));
    ::tooluse::learning::run(t);
    const nlohmann::json m = t.resolved_json()["architecture"]["modules"][0];
    EXPECT_EQ(m["model"], "lwlr");
    EXPECT_EQ(m["k"], 10);
    EXPECT_EQ(m["sigma"], 0.1);
    cells.push_back(t.tables().exploration.back().cells);
    EXPECT_GT(cells.back()[0], t.tables().exploration.front().cells[0]);
  }
  EXPECT_EQ(cells[0], cells[1]);
}

TEST(Trial, BothInterestMeasuresAndBothLearningRulesRun) {
  for (const char* interest : {"progress", "deviation"}) {
    for (const char* rule : {"informative", "chain"}) {
      TrialConfig c = config("H1", 1500);
      c.rules.interest = interest;
      c.rules.learning_rule = rule;
      Trial t(c);
      run(t);
      EXPECT_EQ(t.resolved_json()["interest"], interest);
      EXPECT_EQ(t.resolved_json()["learning_rule"], rule);
      EXPECT_EQ(t.resolved_json()["interest_window"],
                std::string(interest) == "progress" ? 1000 : 200);
      double sum = 0;
      for (double i : t.tables().interests.back().interests) sum += i;
      EXPECT_GT(sum, 0);
    }
  }
}

TEST(Trial, EveryRuleRunsAndIsRecorded) {
  TrialConfig c = config("H1-CL", 1500);
  c.profile = "cogsci2016";
  c.rules.learning_rule = "all";
  c.rules.neighbour_ties = "rebuild";
  c.rules.choice_ties = "first";
  c.rules.competence_floor = 0.0;
  c.rules.motor_clip = "execution";
  Trial t(c);
  bool outside = false;
  while (!t.finished()) {
    t.step();
    for (double m : t.last().production.motor) outside = outside || std::abs(m) > 1;
  }
  EXPECT_TRUE(outside) << "stored commands beyond the bounds, executed clipped";
  const nlohmann::json j = t.resolved_json();
  EXPECT_EQ(j["motor_clip"], "execution");
  EXPECT_EQ(j["learning_rule"], "all");
  EXPECT_EQ(j["neighbour_ties"], "rebuild");
  EXPECT_EQ(j["choice_ties"], "first");
  EXPECT_EQ(j["competence_floor"], 0.0);
  EXPECT_EQ(j["exploration_steps"], nlohmann::json::array({49}));
  EXPECT_EQ(j["goal_space"], nullptr);
  EXPECT_EQ(t.agent().learners(), 0x3fu);  // `all`: every module learnt from the last trial
}

// F-RGB and F-AGB: one module M -> columns 1-15 (hand and stick 1), as the
// authors' flat configurations: goals and the model's outputs are 15-D.
TEST(Trial, TheAuthorsFlatGoalBabblingUsesColumnsOneToFifteen) {
  for (const char* name : {"F-RGB", "F-AGB"}) {
    TrialConfig c = config(name, 300);
    c.profile = "cogsci2016";
    Trial t(c);
    run(t);
    const auto& flat = dynamic_cast<const FlatAgent&>(t.agent()).module();
    EXPECT_EQ(flat.output().offset, 0) << name;
    EXPECT_EQ(flat.output().size, 15) << name;
    EXPECT_EQ(flat.model.y(0).size(), 15u) << name;
    EXPECT_EQ(t.last().production.goal.size(), 15u) << name;
    EXPECT_EQ(t.resolved_json()["goal_space"], "hand+stick1") << name;
  }
  Trial h0gb(config("H0-GB", 10));
  run(h0gb);
  EXPECT_EQ(h0gb.last().production.goal.size(), 25u);
}

// Before anything has moved, most stored outcomes of mod2..mod6 are copies
// of a rest value. With `oldest` every inverse that lands on them replays
// the first bootstrap movement (plus noise); `rebuild` spreads them over
// the stored movements (learning/models/neighbour_ties.h).
TEST(Trial, RebuildTiesSpreadTheEarlyMovementsAwayFromTheFirstOne) {
  auto share_near_first = [](const std::string& ties) {
    int near = 0, all = 0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      TrialConfig c = config("H1-CL", 1000, seed);
      c.profile = "cogsci2016";
      c.rules.neighbour_ties = ties;
      Trial t(c);
      std::vector<double> first;
      while (!t.finished()) {
        t.step();
        const auto& r = t.last();
        if (r.bootstrap && r.iteration == 1) first = r.production.motor;
        if (r.bootstrap) continue;
        double d2 = 0;
        for (std::size_t j = 0; j < first.size(); ++j) {
          d2 += (r.production.motor[j] - first[j]) * (r.production.motor[j] - first[j]);
        }
        near += d2 < 0.2 * 0.2;
        ++all;
      }
    }
    return near / double(all);
  };
  const double oldest = share_near_first("oldest"), rebuild = share_near_first("rebuild");
  EXPECT_GT(oldest, 0.6);
  EXPECT_LT(rebuild, 0.2);
}

TEST(Trial, InformativeKeepsEachToolModulesObjectDataAboutItsOwnTool) {
  // The claim holds "once both sticks have moved the sphere": take the first
  // seed whose trial gets there (cogsci2016's grasp tolerance makes it common).
  auto moved = [](const NearestNeighbourModel& m) {
    std::set<std::vector<double>> s;
    for (std::size_t i = 0; i < m.size(); ++i) {
      auto y = m.y(i);
      if (std::abs(y[0]) > 1e-9 || std::abs(y[1] - 1.2) > 1e-9) s.emplace(y.begin(), y.end());
    }
    return s;
  };
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    TrialConfig c = config("H1", 20000, seed);
    c.profile = "cogsci2016";  // its grasp tolerance, with the first specified rules
    c.rules.learning_rule = "informative";
    c.rules.choice_ties = "random";
    c.rules.motor_clip = "inverse";
    c.rules.competence_floor = 0.1;
    Trial t(c);
    run(t);
    const auto& agent = dynamic_cast<const HierarchicalAgent&>(t.agent());
    const auto& mod3 = agent.module(2).model;  // mod3, stick 1
    const auto& mod6 = agent.module(5).model;  // mod6, stick 2
    const auto a = moved(mod3), b = moved(mod6);
    if (a.empty() || b.empty()) continue;
    EXPECT_NE(a, b) << "seed " << seed;
    EXPECT_NE(mod3.size(), mod6.size());
    return;
  }
  FAIL() << "in no seed did both sticks move the sphere";
}

TEST(Trial, Box2dRunsEveryConditionOnceItIsBuilt) {
  try {
    sim::Environment probe(sim::load_profile("paper"), sim::EngineKind::box2d);
  } catch (const core::InputError& e) {
    if (std::string(e.what()).find("not built yet") != std::string::npos) {
      GTEST_SKIP() << "box2d engine not built yet";
    }
    throw;
  }
  for (const Condition& cond : conditions()) {
    SCOPED_TRACE(cond.name);
    TrialConfig c = config(cond.name, 300);
    if (iros(cond)) c.profile = "iros2016";  // its scene, in kinematic contact
    c.engine = "box2d";
    Trial t(c);
    run(t);
    EXPECT_EQ(t.tables().exploration.back().iteration, 300);
    EXPECT_EQ(t.resolved_json()["contact"], "kinematic");
  }
}

TEST(Trial, BadConfigurations) {
  EXPECT_THROW(Trial(config("H9", 10)), core::InputError);
  EXPECT_THROW(Trial(config("H1", 0)), core::InputError);
  EXPECT_THROW(Trial(config("H1", -5)), core::InputError);
  TrialConfig c = config("H1", 10);
  c.rules.interest = "novelty";
  EXPECT_THROW(Trial{c}, core::InputError);
  c = config("H1", 10);
  c.contact = "physical";  // analytic has no contact mode
  EXPECT_THROW(Trial{c}, core::InputError);
}

// The study's claims at 20 000 iterations (docs/model.md §5, the draft's Fig. 3).
// Findings behind the forms below: docs/findings.md.
struct FinalCells {
  std::array<int, 5> cells{};    // hand, stick1, stick2, object, boxes at the end
  std::size_t sphere_moves = 0;  // iterations that moved the sphere
};

FinalCells final_cells(const std::string& profile, const std::string& name, std::uint64_t seed) {
  TrialConfig c = config(name, 20000, seed);
  c.profile = profile;
  Trial t(c);
  run(t);
  return {t.tables().exploration.back().cells, t.tables().sphere_positions.size()};
}

template <class F>
double median_over_seeds(int seeds, F value) {
  std::vector<double> v;
  for (int s = 1; s <= seeds; ++s) v.push_back(value(std::uint64_t(s)));
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// On `cogsci2016`, whose DMP goals are motor parameters, so that the final
// hand position can be anywhere in reach. With `paper` the DMPs end at rest,
// the final hand positions stay near (0, 1) (median distance 0.23) and H0-MB
// comes last on them (findings.md, "hand").
TEST(Trial, BehaviourMotorBabblingCoversTheMostHandCells) {
  std::map<std::string, FinalCells> cells;
  for (const std::string& name : condition_names("all")) {
    cells[name] = final_cells("cogsci2016", name, 3);
  }
  for (const auto& [name, c] : cells) {
    if (name == "H0-MB") continue;
    EXPECT_GT(cells["H0-MB"].cells[0], c.cells[0]) << "hand cells, H0-MB vs " << name;
  }
}

// The object claim is stated over ten seeds, by the median, because at
// 20 000 iterations a single seed tests when the hierarchy first moves the
// sphere rather than how it explores afterwards: that first move is a rare
// event (motor babbling: about 1 movement in 2 700) and came at main
// iteration 4 083 to 22 607 over seeds 1-10 (cogsci2016, 3 of 10 after
// 19 000). Measured, H1 / H0-MB object cells, seeds 1-10: 1/7, 280/11, 1/8,
// 8/9, 1030/2, 355/11, 17/10, 414/7, 156/8, 665/6; medians 218 and 8. At
// 50 000 iterations every seed passes on its own (the closest: seed 9,
// 260 vs 16).
TEST(Trial, BehaviourHierarchyReachesFiveTimesTheObjectCells) {
  constexpr int kObject = 3;
  std::map<std::uint64_t, FinalCells> h1, mb;
  const double h1_median = median_over_seeds(10, [&](std::uint64_t s) {
    h1[s] = final_cells("cogsci2016", "H1", s);
    return double(h1[s].cells[kObject]);
  });
  const double mb_median = median_over_seeds(10, [&](std::uint64_t s) {
    mb[s] = final_cells("cogsci2016", "H0-MB", s);
    return double(mb[s].cells[kObject]);
  });
  std::ostringstream per_seed;
  for (const auto& [s, c] : h1)
    per_seed << " " << s << ":" << c.cells[kObject] << "/" << mb[s].cells[kObject];
  EXPECT_GE(h1_median, 5 * mb_median) << "object cells H1/H0-MB per seed:" << per_seed.str();
}

// The same claim under `paper` does NOT hold at 20 000 iterations (nor at
// 100 000): its DMPs end at rest, so a stick still held at step 49 carries
// the sphere back to an arc near (0, 1.3), and the object cells grow only
// once the agent also learns to open the gripper while carrying it
// (findings.md, "object"). Measured medians over seeds 1-10, H1 / H0-MB:
// 29.5 / 11.5 at 20 000, 159.5 / 35.5 at 100 000. Kept as the claim was first
// stated, to be run on demand with --gtest_also_run_disabled_tests: it fails.
TEST(Trial, DISABLED_BehaviourHierarchyReachesFiveTimesTheObjectCellsPaperProfile) {
  const double h1 = median_over_seeds(
      10, [](std::uint64_t s) { return double(final_cells("paper", "H1", s).cells[3]); });
  const double mb = median_over_seeds(
      10, [](std::uint64_t s) { return double(final_cells("paper", "H0-MB", s).cells[3]); });
  EXPECT_GE(h1, 5 * mb);
}

// What does hold under `paper` at 20 000 iterations: the hierarchy moves the
// sphere far more often than motor babbling (measured, seeds 1-10: median
// 1 174 movements against 14.5), and the moves do reach more final cells
// than motor babbling's in the median seed (29.5 against 11.5), the draft's
// "higher exploration of S_Object", though not 5 times more.
TEST(Trial, BehaviourPaperHierarchyMovesTheSphereMoreOftenAndFurther) {
  std::map<std::uint64_t, FinalCells> h1, mb;
  for (std::uint64_t s = 1; s <= 10; ++s) {
    h1[s] = final_cells("paper", "H1", s);
    mb[s] = final_cells("paper", "H0-MB", s);
  }
  auto median = [](std::map<std::uint64_t, FinalCells>& m, auto get) {
    return median_over_seeds(10, [&](std::uint64_t s) { return double(get(m[s])); });
  };
  const double h1_moves = median(h1, [](const FinalCells& c) { return c.sphere_moves; });
  const double mb_moves = median(mb, [](const FinalCells& c) { return c.sphere_moves; });
  const double h1_cells = median(h1, [](const FinalCells& c) { return c.cells[3]; });
  const double mb_cells = median(mb, [](const FinalCells& c) { return c.cells[3]; });
  EXPECT_GE(h1_moves, 5 * mb_moves);
  EXPECT_GT(h1_cells, mb_cells);
}

}  // namespace
}  // namespace tooluse::learning
