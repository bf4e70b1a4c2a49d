#include "learning/condition.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace tooluse::learning {
namespace {

TEST(Condition, TheSevenOfTheSpec) {
  EXPECT_EQ(conditions().size(), 7u);
  EXPECT_EQ(condition("H0-TR").flat_goals, FlatGoals::sagg_riac);
  EXPECT_EQ(condition("H1-GR").module_choice, ModuleChoice::epsilon_greedy);
  EXPECT_EQ(condition("H1-CL").tool_choice, ToolChoice::competence);
  EXPECT_EQ(condition("H1-RMB").module_choice, ModuleChoice::random);
  EXPECT_EQ(condition("H1").architecture, Architecture::hierarchical);
  EXPECT_EQ(condition_names("paper").size(), 6u);
  EXPECT_EQ(condition_names("all").size(), 7u);
}

TEST(Condition, UnknownNameListsTheKnownOnes) {
  try {
    condition("H2");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("H0-MB, H0-GB, H0-TR, H1, H1-GR, H1-CL, H1-RMB"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace tooluse::learning
