#include "learning/evaluation/test_goal_set.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "learning/agents/condition.h"
#include "sim/environment.h"
#include "sim/profile.h"

namespace tooluse::learning {
namespace {

namespace fs = std::filesystem;

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = fs::path(::testing::TempDir()) / (name + ".toml");
  std::ofstream(p) << text;
  return p.string();
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

struct Layout {
  sim::SensoryLayout layout;
  std::shared_ptr<const ModuleGraph> graph;
  int motor_dims;
};
Layout run_of(const std::string& profile, const std::string& condition = "H1") {
  auto p = sim::load_profile(profile);
  return {sim::SensoryLayout(p->environment), learning::condition(condition).graph,
          p->environment.dmp.motor_dims()};
}

SpaceDef resolve(const TestGoalSet& s, const Layout& r) {
  return resolve_goal_space(s, *r.graph, r.layout, r.motor_dims);
}

TEST(TestGoalSet, TheShippedObjectSetIsTheAuthorsSquare) {
  const auto s = load_test_goal_set("object");
  EXPECT_EQ(s->name, "object");
  EXPECT_EQ(s->space, "object");
  ASSERT_EQ(s->points.size(), 1000u);
  double lo = 9, hi = -9;
  for (const auto& p : s->points) {
    ASSERT_EQ(p.size(), 2u);
    for (double v : p) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  EXPECT_GE(lo, -1.5);
  EXPECT_LT(hi, 1.5);
  EXPECT_LT(lo, -1.45);  // the square is covered, not a corner of it
  EXPECT_GT(hi, 1.45);
  // Drawn from the file's own seed: the same points every time.
  EXPECT_EQ(load_test_goal_set("object")->fingerprint, s->fingerprint);
  EXPECT_EQ(load_test_goal_set("object")->points, s->points);
}

TEST(TestGoalSet, TheShippedHandSetIsTheArmsReachAtTheLastSample) {
  const auto s = load_test_goal_set("hand");
  ASSERT_EQ(s->points.size(), 1000u);
  double far = 0;
  for (const auto& p : s->points) far = std::max(far, std::hypot(p[0], p[1]));
  EXPECT_LE(far, 1.0);
  EXPECT_GT(far, 0.99);
  // `_last`: the last sample step of each profile.
  const Layout paper_run = run_of("paper"), cogsci_run = run_of("cogsci2016");
  const SpaceDef paper = resolve(*s, paper_run);
  const auto& paper_names = paper_run.layout.column_names();
  EXPECT_EQ(paper_names.at(paper.columns()[0]), "hand_x_37");
  EXPECT_EQ(paper_names.at(paper.columns()[1]), "hand_y_37");
  const SpaceDef cogsci = resolve(*s, cogsci_run);
  EXPECT_EQ(cogsci_run.layout.column_names().at(cogsci.columns()[0]), "hand_x_49");
}

TEST(TestGoalSet, ARingKeepsItsPointsBetweenItsRadii) {
  const auto s = load_test_goal_set(write("ring", R"(space = "object"
[disc]
count = 500
seed = 3
centre = [0.5, 0.25]
radius = 1.6
inner_radius = 1.0
)"));
  ASSERT_EQ(s->points.size(), 500u);
  double lo = 9, hi = 0;
  for (const auto& p : s->points) {
    const double r = std::hypot(p[0] - 0.5, p[1] - 0.25);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  EXPECT_GE(lo, 1.0);
  EXPECT_LE(hi, 1.6);
  // Uniform in the area: more than half of the points beyond the middle radius.
  int outer = 0;
  for (const auto& p : s->points) outer += std::hypot(p[0] - 0.5, p[1] - 0.25) > 1.3;
  EXPECT_GT(outer, 250);
}

TEST(TestGoalSet, AFixedListKeepsItsPoints) {
  const auto s = load_test_goal_set(write("fixed", R"(space = "object"
points = [[0.1, 1.0], [-0.5, 0.5]]
)"));
  ASSERT_EQ(s->points.size(), 2u);
  EXPECT_EQ(s->points[1], (std::vector<double>{-0.5, 0.5}));
  EXPECT_EQ(resolve(*s, run_of("paper")).size, 2);
}

TEST(TestGoalSet, APointOfTheWrongDimensionIsNamedWithItsLine) {
  const std::string f3 = write("wrong_dim3", R"(space = "object"
points = [
  [0.1, 1.0, 0.0],
  [0.2, 0.3, 0.0],
]
)");
  const auto three = load_test_goal_set(f3);
  EXPECT_EQ(error_of([&] { resolve(*three, run_of("paper")); }),
            f3 + ":3: points[0]: a point of 3 numbers, but the space 'object' has 2 dimensions");
  const std::string mixed = write("mixed", R"(space = "object"
points = [
  [0.1, 1.0],
  [0.2],
]
)");
  EXPECT_EQ(error_of([&] { load_test_goal_set(mixed); }),
            mixed + ":4: points[1]: has 1 numbers, the first point 2: every point is in one space");
}

TEST(TestGoalSet, AnUnknownSpaceOrColumnIsNamedWithItsLine) {
  const std::string f = write("no_space", "description = \"x\"\nspace = \"objet\"\npoints = [[0.0, 1.0]]\n");
  const std::string e = error_of([&] { resolve(*load_test_goal_set(f), run_of("paper")); });
  EXPECT_EQ(e.rfind(f + ":2: space: no space 'objet' in this run", 0), 0u) << e;
  const std::string c = write("no_column", R"(space = "tip"
columns = ["stick1_x_37", "stick1_z_37"]
points = [[0.0, 1.0]]
)");
  const std::string ec = error_of([&] { resolve(*load_test_goal_set(c), run_of("paper")); });
  EXPECT_EQ(ec.rfind(c + ":2: columns: no sensory column is named 'stick1_z_37'", 0), 0u) << ec;
  EXPECT_NE(ec.find("did you mean 'stick1_x_37'"), std::string::npos) << ec;
  // A declared space of the file: the tip of stick 1 at the last sample.
  const std::string tip = write("tip", R"(space = "tip"
columns = ["stick1_x_last", "stick1_y_last"]
points = [[0.0, 1.0]]
)");
  EXPECT_EQ(resolve(*load_test_goal_set(tip), run_of("paper")).size, 2);
}

TEST(TestGoalSet, BadFilesAreRefused) {
  EXPECT_NE(error_of([] { load_test_goal_set("objct"); }).find("did you mean 'object'"),
            std::string::npos);
  const std::string two = write("two", R"(space = "object"
points = [[0.0, 1.0]]
[uniform]
count = 3
seed = 0
bounds = [[0, 1], [0, 1]]
)");
  EXPECT_NE(error_of([&] { load_test_goal_set(two); }).find("give exactly one of"),
            std::string::npos);
  const std::string motor = write("motor", "space = \"motor\"\npoints = [[0.0]]\n");
  EXPECT_EQ(error_of([&] { load_test_goal_set(motor); }).rfind(motor + ":1: space: ", 0), 0u);
  const std::string typo = write("typo", "space = \"object\"\npoint = [[0.0, 1.0]]\n");
  EXPECT_NE(error_of([&] { load_test_goal_set(typo); }).find(typo + ":2:"), std::string::npos);
  const std::string ring = write("bad_ring", R"(space = "object"
[disc]
count = 3
seed = 0
centre = [0, 0]
radius = 1
inner_radius = 1
)");
  EXPECT_NE(error_of([&] { load_test_goal_set(ring); }).find("must be less than radius"),
            std::string::npos);
  EXPECT_NE(error_of([] { load_test_goal_set("/no/such/set.toml"); }).find("does not exist"),
            std::string::npos);
}

}  // namespace
}  // namespace tooluse::learning
