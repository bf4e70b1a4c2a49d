#include "learning/agents/condition_learning.h"

#include <gtest/gtest.h>

#include "learning/agents/condition.h"
#include "sim/profile.h"
#include "tests/learning/agents/file_errors.h"

namespace tooluse::learning {
namespace {

using testing::error_of;

const std::string kHierarchy = "description = \"x\"\narchitecture = \"" +
                               sim::assets_dir() +
                               "/architectures/hierarchy.toml\"\nmodule_choice = \"epsilon-prop\"\n";
const std::string kFlat = "description = \"x\"\narchitecture = \"" + sim::assets_dir() +
                          "/architectures/flat.toml\"\n";

std::string error_for(const std::string& text) {
  return error_of("condition_learning", text, [](const std::string& p) { load_condition(p); });
}

Condition read(const std::string& text) {
  return load_condition(testing::write_file("condition_learning_ok", text));
}

TEST(ConditionLearning, UnsetKnobsAreTheStudysValues) {
  const Condition c = read(kHierarchy);
  LearningParams p;
  apply_knobs(c.learning, p);
  EXPECT_EQ(p.exploration_noise, 0.01);
  EXPECT_EQ(p.bootstrap_iterations, 100);
  EXPECT_EQ(p.deviation_neighbours, 20);
  EXPECT_EQ(p.local_interest_neighbours, 10);
  EXPECT_EQ(p.sagg_riac.max_goals_per_leaf, 100);
  EXPECT_EQ(p.sagg_riac.temperature, 0.2);
  EXPECT_TRUE(to_json(c.learning).empty());
}

TEST(ConditionLearning, EachKnobIsReadAndRecordedAsSet) {
  const Condition h = read(kHierarchy +
                           "[learning]\nexploration_noise = 0.05\nbootstrap_iterations = 0\n"
                           "deviation_neighbours = 7\nlocal_interest_neighbours = 3\n"
                           "interest_window = 50\n");
  LearningParams p;
  apply_knobs(h.learning, p);
  EXPECT_EQ(p.exploration_noise, 0.05);
  EXPECT_EQ(p.bootstrap_iterations, 0);
  EXPECT_EQ(p.deviation_neighbours, 7);
  EXPECT_EQ(p.local_interest_neighbours, 3);
  EXPECT_EQ(p.progress_window, 50);  // the window of the measure in force
  EXPECT_EQ(to_json(h.learning),
            (nlohmann::json{{"exploration_noise", 0.05}, {"bootstrap_iterations", 0},
                            {"deviation_neighbours", 7}, {"local_interest_neighbours", 3},
                            {"interest_window", 50}}));
  const Condition f = read(kFlat + "goals = \"sagg-riac\"\n[learning.sagg_riac]\nsplit_size = 30\n"
                                   "max_depth = 5\nprogress_window = 10\nsplit_candidates = 7\n"
                                   "temperature = 0.5\n");
  apply_knobs(f.learning, p);
  EXPECT_EQ(p.sagg_riac.max_goals_per_leaf, 30);
  EXPECT_EQ(p.sagg_riac.max_depth, 5);
  EXPECT_EQ(p.sagg_riac.progress_goals, 10);
  EXPECT_EQ(p.sagg_riac.random_split_values, 7);
  EXPECT_EQ(p.sagg_riac.temperature, 0.5);
}

TEST(ConditionLearning, BadValuesNameTheLineAndKey) {
  EXPECT_EQ(error_for(kHierarchy + "[learning]\nexploration_noise = -0.1\n"),
            "5: learning.exploration_noise: must be in [0, 10] (sigma as a fraction of each "
            "motor dimension's range; the study's is 0.01)");
  EXPECT_EQ(error_for(kHierarchy + "[learning]\nbootstrap_iterations = -1\n"),
            "5: learning.bootstrap_iterations: must be in 0..100000000, got -1");
  EXPECT_EQ(error_for(kHierarchy + "[learning]\nlocal_interest_neighbours = 0\n"),
            "5: learning.local_interest_neighbours: must be in 1..100000, got 0");
  EXPECT_EQ(error_for(kHierarchy + "[learning]\nexploration_noise = \"big\"\n"),
            "5: learning.exploration_noise: expected a number, found a string");
  EXPECT_EQ(error_for(kFlat + "goals = \"sagg-riac\"\n[learning.sagg_riac]\ntemperature = 0\n"),
            "5: learning.sagg_riac.temperature: must be > 0, got 0");
  EXPECT_EQ(error_for(kFlat + "goals = \"sagg-riac\"\n[learning.sagg_riac]\nsplit = 3\n"),
            "5: learning.sagg_riac.split: unknown key");
  EXPECT_EQ(error_for(kHierarchy + "[learning]\nexploration_nois = 0.1\n"),
            "5: learning.exploration_nois: unknown key (did you mean 'exploration_noise'?)");
}

TEST(ConditionLearning, AKnobThatCannotApplyIsRefused) {
  EXPECT_EQ(error_for(kFlat + "goals = \"random\"\n[learning]\nlocal_interest_neighbours = 5\n"),
            "5: learning.local_interest_neighbours: applies to conditions with a module choice "
            "(flat conditions keep no interest)");
  EXPECT_EQ(error_for(kFlat + "goals = \"random\"\n[learning.sagg_riac]\nsplit_size = 5\n"),
            "4: learning.sagg_riac: applies to `goals = \"sagg-riac\"` only");
  EXPECT_EQ(error_for(kHierarchy + "[learning.sagg_riac]\nsplit_size = 5\n"),
            "4: learning.sagg_riac: applies to `goals = \"sagg-riac\"` only");
}

TEST(ConditionLearning, AMisspeltTopLevelKeyIsNamedFirst) {
  // Was: "goals: give exactly one of goals ... and module_choice".
  EXPECT_EQ(error_for("description = \"x\"\narchitecture = \"hierarchy\"\n"
                      "module_choise = \"epsilon-prop\"\n"),
            "3: module_choise: unknown key (did you mean 'module_choice'?)");
  EXPECT_EQ(error_for("description = \"x\"\narchitecture = \"hierarchy\"\n"
                      "module_choice = \"epsilon-prop\"\nlerning.rule = \"chain\"\n"),
            "4: lerning: unknown key (did you mean 'learning'?)");
  EXPECT_EQ(error_for("description = \"x\"\narchitecture = \"hierarchy\"\ncolour = 2\n"),
            "3: colour: unknown key");
}

}  // namespace
}  // namespace tooluse::learning
