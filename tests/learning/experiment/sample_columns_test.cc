#include "learning/experiment/sample_columns.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/profile.h"
#include "sim/sensory.h"

namespace tooluse::learning {
namespace {

namespace fs = std::filesystem;

TEST(SampleColumns, NameEveryColumnOfSamplesNpyInOrder) {
  const auto profile = sim::load_profile("paper");
  const sim::SensoryLayout layout(profile->environment);
  const std::vector<std::string> names = sample_columns(layout, 12, 2);
  ASSERT_EQ(names.size(), 68u) << "docs/run-outputs.md: (100 + N, 68)";
  const std::vector<std::string> head = {"phase", "iteration", "module", "tool", "m0", "m1"};
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 6), head);
  EXPECT_EQ(names[15], "m11");
  // The sensory columns as `tooluse execute --header` names them.
  for (int j = 0; j < 25; ++j) EXPECT_EQ(names[16 + j], layout.column_names()[j]) << j;
  EXPECT_EQ(names[16], "hand_x_12");
  EXPECT_EQ(names[40], "box_distance");
  EXPECT_EQ(names[41], "g0");
  EXPECT_EQ(names[65], "g24");
  EXPECT_EQ(names[66], "tool_goal_x");
  EXPECT_EQ(names[67], "tool_goal_y");

  const std::vector<std::string> wide = sample_columns(layout, 12, 3);
  ASSERT_EQ(wide.size(), 69u);
  EXPECT_EQ(wide[66], "tool_goal_1");
  EXPECT_EQ(wide[68], "tool_goal_3");
}

TEST(SampleColumns, AreWrittenOneALine) {
  const fs::path dir = fs::path(::testing::TempDir()) / "sample_columns";
  fs::create_directories(dir);
  write_sample_columns(dir / kSampleColumnsName, {"phase", "iteration", "m0"});
  std::ifstream in(dir / kSampleColumnsName);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "phase\niteration\nm0\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tooluse::learning
