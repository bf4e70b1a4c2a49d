#include "learning/agents/condition.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "file_errors.h"
#include "sim/profile.h"

namespace tooluse::learning {
namespace {

TEST(Condition, TheSevenOfTheSpec) {
  EXPECT_EQ(condition("H0-TR").flat_goals, FlatGoals::sagg_riac);
  EXPECT_EQ(condition("H0-GB").flat_space, "sensory");
  EXPECT_EQ(condition("H1-GR").module_choice, ModuleChoice::epsilon_greedy);
  EXPECT_EQ(condition("H1-CL").choice, ProducerChoice::competence);
  EXPECT_EQ(condition("H1-RMB").module_choice, ModuleChoice::random);
  EXPECT_EQ(condition("H1").kind, AgentKind::hierarchical);
  EXPECT_EQ(condition("H1").graph->modules.size(), 6u);
  EXPECT_EQ(condition("H1").choice, ProducerChoice::interest);
  EXPECT_EQ(condition_names("paper"),
            (std::vector<std::string>{"H0-MB", "H0-GB", "H0-TR", "H1", "H1-GR", "H1-CL"}));
  EXPECT_EQ(condition_names("all").size(), 7u);
  for (const std::string& name : condition_names("all")) EXPECT_FALSE(condition(name).authors);
}

// The authors' IROS 2016 study's conditions, on its scene's elements.
TEST(Condition, TheIros2016Set) {
  EXPECT_EQ(condition_names("iros2016"),
            (std::vector<std::string>{"RmB", "F-NN", "M-NN-RMB", "M-NN-LP-AMB", "F-LWLR",
                                      "M-LWLR-RMB", "M-LWLR-LP-AMB"}));
  EXPECT_EQ(condition("RmB").flat_goals, FlatGoals::none);
  EXPECT_EQ(condition("F-NN").flat_goals, FlatGoals::random);
  EXPECT_EQ(condition("M-NN-RMB").module_choice, ModuleChoice::random);
  EXPECT_EQ(condition("M-NN-LP-AMB").module_choice, ModuleChoice::epsilon_prop);
  EXPECT_EQ(condition("M-NN-LP-AMB").graph->modules.size(), 15u);
  EXPECT_EQ(condition("M-NN-LP-AMB").graph->modules[3].output, "magnetic1");
  EXPECT_EQ(condition("M-NN-LP-AMB").learning.rule, "all");
  EXPECT_EQ(condition("M-NN-LP-AMB").learning.interest, "progress");
  EXPECT_FALSE(condition("M-NN-RMB").authors);
  // The LWLR three: the same, every module with explauto's LWLR model.
  for (const char* name : {"F-LWLR", "M-LWLR-RMB", "M-LWLR-LP-AMB"}) {
    for (const ModuleSpec& m : condition(name).graph->modules) EXPECT_EQ(m.model.kind, ModelKind::lwlr) << name;
  }
  EXPECT_EQ(condition("M-LWLR-LP-AMB").module_choice, ModuleChoice::epsilon_prop);
}

// Their configs/*.json, as the reference README reads them.
TEST(Condition, TheAuthorsEight) {
  EXPECT_EQ(condition_names("authors"),
            (std::vector<std::string>{"F-RmB", "F-RGB", "F-AGB", "H-RGB-P-AMB", "H-RGB-GR-AMB",
                                      "H-RGB-RMB", "H-RGB-P-AMB-PGITC", "H-RGB-P-AMB-RTC"}));
  EXPECT_EQ(conditions().size(), 22u);
  EXPECT_EQ(condition("F-RmB").flat_goals, FlatGoals::none);
  EXPECT_EQ(condition("F-RGB").flat_goals, FlatGoals::random);
  EXPECT_EQ(condition("F-RGB").flat_space, "hand+stick1");  // columns 1-15
  EXPECT_EQ(condition("F-AGB").flat_goals, FlatGoals::sagg_riac);
  EXPECT_EQ(condition("F-AGB").flat_space, "hand+stick1");
  EXPECT_EQ(condition("H-RGB-GR-AMB").module_choice, ModuleChoice::epsilon_greedy);
  EXPECT_EQ(condition("H-RGB-GR-AMB").choice, ProducerChoice::competence);
  EXPECT_EQ(condition("H-RGB-P-AMB-PGITC").module_choice, ModuleChoice::epsilon_prop);
  EXPECT_EQ(condition("H-RGB-P-AMB-PGITC").choice, ProducerChoice::global_interest);
  EXPECT_EQ(condition("H-RGB-P-AMB-RTC").choice, ProducerChoice::random);
  // Three equal one of ours (the run tests compare their files).
  EXPECT_EQ(condition("F-RmB").equals, "H0-MB");
  EXPECT_EQ(condition("H-RGB-P-AMB").equals, "H1-CL");
  EXPECT_EQ(condition("H-RGB-RMB").equals, "H1-RMB");
  for (const Condition& c : conditions()) {
    if (c.equals.empty()) continue;
    const Condition ours = condition(c.equals);
    EXPECT_EQ(c.kind, ours.kind) << c.name;
    EXPECT_EQ(c.graph->file, ours.graph->file) << c.name;
    EXPECT_EQ(c.flat_goals, ours.flat_goals) << c.name;
    EXPECT_EQ(c.flat_space, ours.flat_space) << c.name;
    if (c.kind == AgentKind::hierarchical) {
      EXPECT_EQ(c.module_choice, ours.module_choice) << c.name;
      EXPECT_EQ(c.choice, ours.choice) << c.name;
      EXPECT_EQ(c.module_epsilon, ours.module_epsilon) << c.name;
      EXPECT_EQ(c.choice_epsilon, ours.choice_epsilon) << c.name;
    }
  }
}

TEST(Condition, UnknownNameListsTheKnownOnes) {
  try {
    condition("H2");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("H0-MB, H0-GB, H0-TR, H1, H1-GR, H1-CL, H1-RMB, F-RmB"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("all, paper, authors"), std::string::npos) << e.what();
  }
}


// The message of loading a condition file, without its path prefix.
std::string error_of(const std::string& text) {
  return testing::error_of("condition_test_bad", text,
                           [](const std::string& path) { load_condition(path); });
}

TEST(Condition, FilesAreCheckedAsStrictlyAsProfiles) {
  const std::string arch = "architecture = \"hierarchy\"\n";
  EXPECT_EQ(error_of("description = \"x\"\n" + arch + "module_choice = \"epsilon-prop\"\ncolour = 2\n"),
            "4: colour: unknown key");
  EXPECT_EQ(error_of("description = \"x\"\n" + arch),
            "1: goals: give exactly one of `goals` (one-module architectures: motor-babbling, "
            "random, sagg-riac) and `module_choice` (epsilon-prop, epsilon-greedy, random)");
  EXPECT_EQ(error_of("description = \"x\"\n" + arch + "goals = \"random\"\nmodule_choice = \"random\"\n"),
            "4: module_choice: give exactly one of `goals` (one-module architectures: "
            "motor-babbling, random, sagg-riac) and `module_choice` (epsilon-prop, "
            "epsilon-greedy, random)");
  const std::string sagg = error_of("description = \"x\"\n" + arch + "goals = \"sagg-riac\"\n");
  EXPECT_EQ(sagg.substr(0, sagg.find(" '")),
            "3: goals: goals `sagg-riac` need an architecture of one module whose input is motor;");
  EXPECT_NE(sagg.find("hierarchy.toml' has 6 modules"), std::string::npos) << sagg;
  EXPECT_EQ(error_of("description = \"x\"\n" + arch + "module_choice = \"epsilon-prop\"\nepsilon = 1.2\n"),
            "4: epsilon: must be in [0, 1]");
  EXPECT_EQ(error_of("description = \"x\"\n" + arch + "module_choice = \"epsilon-prop\"\nepsilon = -0.1\n"),
            "4: epsilon: must be in [0, 1]");
  EXPECT_EQ(error_of("description = \"x\"\n" + arch + "module_choice = \"greedy\"\n"),
            "3: module_choice: unknown module choice 'greedy' (known: epsilon-prop, "
            "epsilon-greedy, random)");
  EXPECT_EQ(error_of("description = \"x\"\narchitecture = \"flat\"\ngoals = \"random\"\nepsilon = 0.2\n"),
            "4: epsilon: applies to `module_choice` only");
  EXPECT_EQ(error_of("description = \"x\"\n" + arch + "module_choice = \"random\"\n[learning]\nrule = \"most\"\n"),
            "5: learning.rule: unknown learning rule 'most' (known: informative, chain, all)");
  const std::string missing =
      error_of("description = \"x\"\narchitecture = \"no/such.toml\"\ngoals = \"random\"\n");
  EXPECT_EQ(missing.substr(0, missing.find('\'')), "2: architecture: no architecture file ");
  EXPECT_NE(missing.find("no/such.toml'"), std::string::npos) << missing;
  EXPECT_THROW(condition("no/such/condition.toml"), core::InputError);
  // A wrong type is the reader's own message, said once.
  EXPECT_EQ(error_of("description = \"x\"\narchitecture = \"flat\"\ngoals = 1\n"),
            "3: goals: expected a string, found an integer");
}

TEST(Condition, APathToABuiltinsFileIsThatBuiltin) {
  const Condition c = condition(sim::assets_dir() + "/conditions/H1-CL.toml");
  EXPECT_TRUE(c.builtin);
  EXPECT_EQ(c.name, "H1-CL");
  // Any other path is a user's condition, passed on as given.
  const std::string mine = sim::assets_dir() + "/examples/conditions/H1-one-tool.toml";
  EXPECT_EQ(condition_names(mine), std::vector<std::string>{mine});
  EXPECT_FALSE(condition(mine).builtin);
  EXPECT_EQ(condition(mine).name, "H1-one-tool");
  EXPECT_THROW(condition_names("some/where/my.toml"), core::InputError);
}

}  // namespace
}  // namespace tooluse::learning
