#include "learning/learning_params.h"

#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim/profile.h"

namespace tooluse::learning {
namespace {

TEST(LearningParams, TheTwoProfiles) {
  auto paper = read_learning_params(*sim::load_profile("paper"));
  EXPECT_EQ(paper.rule, LearningRule::informative);
  EXPECT_EQ(paper.interest, InterestMeasure::progress);
  EXPECT_EQ(paper.window(), 1000);
  auto code = read_learning_params(*sim::load_profile("cogsci2016"));
  EXPECT_EQ(code.rule, LearningRule::chain);
  EXPECT_EQ(code.interest, InterestMeasure::deviation);
  EXPECT_EQ(code.window(), 200);
}

std::string error_for(const std::string& replace, const std::string& by) {
  std::ifstream in(sim::assets_dir() + "/profiles/paper.toml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find(replace), replace.size(), by);
  const std::string path = ::testing::TempDir() + "/learning_params_test.toml";
  std::ofstream(path) << text;
  try {
    read_learning_params(*sim::load_profile(path));
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LearningParams, BadTablesNameFileLineAndKey) {
  EXPECT_NE(error_for("rule = \"informative\"", "rule = \"all\"").find("learning.rule"),
            std::string::npos);
  EXPECT_NE(error_for("rule = \"informative\"", "rule = 3").find("learning.rule"),
            std::string::npos);
  const std::string unknown = error_for("rule = \"informative\"", "rule = \"chain\"\nrules = 1");
  EXPECT_NE(unknown.find("learning.rules: unknown key"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find(".toml:"), std::string::npos);
  EXPECT_NE(error_for("deviation_window = 200", "").find("deviation_window"), std::string::npos);
}

}  // namespace
}  // namespace tooluse::learning
