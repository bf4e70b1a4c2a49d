#include "learning/condition.h"

#include <gtest/gtest.h>

#include "core/error.h"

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

// Their configs/*.json, as the reference README reads them.
TEST(Condition, TheAuthorsEight) {
  EXPECT_EQ(condition_names("authors"),
            (std::vector<std::string>{"F-RmB", "F-RGB", "F-AGB", "H-RGB-P-AMB", "H-RGB-GR-AMB",
                                      "H-RGB-RMB", "H-RGB-P-AMB-PGITC", "H-RGB-P-AMB-RTC"}));
  EXPECT_EQ(conditions().size(), 15u);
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

}  // namespace
}  // namespace tooluse::learning
