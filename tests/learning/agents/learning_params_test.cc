#include "learning/agents/learning_params.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <limits>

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
  EXPECT_EQ(paper.exploration_steps, (std::vector<int>{12, 25, 37}));  // the sample steps
  EXPECT_EQ(code.exploration_steps, (std::vector<int>{49}));           // the final position
  // cogsci2016: the rules of the authors' code (docs/fidelity.md).
  EXPECT_EQ(code.competence_floor, 0.0);
  EXPECT_EQ(code.neighbour_ties, NeighbourTies::oldest);
  EXPECT_EQ(code.choice_ties, ChoiceTies::first);
  EXPECT_EQ(code.motor_clip, MotorClip::execution);
  EXPECT_EQ(paper.competence_floor, 0.1);
  EXPECT_EQ(paper.neighbour_ties, NeighbourTies::oldest);
  EXPECT_EQ(paper.choice_ties, ChoiceTies::random);
  EXPECT_EQ(paper.motor_clip, MotorClip::inverse);
}

std::string error_for(const std::string& replace, const std::string& by) {
  std::ifstream in(sim::assets_dir() + "/profiles/paper.toml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find(replace), replace.size(), by);
  // Per process: CTest runs this file's tests in parallel processes.
  const std::string path =
      ::testing::TempDir() + "/learning_params_test_" + std::to_string(::getpid()) + ".toml";
  std::ofstream(path) << text;
  try {
    read_learning_params(*sim::load_profile(path));
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LearningParams, BadTablesNameFileLineAndKey) {
  const std::string rule = error_for("rule = \"informative\"", "rule = \"every\"");
  EXPECT_NE(rule.find("learning.rule: unknown learning rule 'every' (known: informative, chain, "
                      "all)"),
            std::string::npos)
      << rule;
  EXPECT_NE(error_for("rule = \"informative\"", "rule = 3").find("learning.rule"),
            std::string::npos);
  const std::string unknown = error_for("rule = \"informative\"", "rule = \"chain\"\nrules = 1");
  EXPECT_NE(unknown.find("learning.rules: unknown key"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find(".toml:"), std::string::npos);
  EXPECT_NE(error_for("deviation_window = 200", "").find("deviation_window"), std::string::npos);
}

// The line of the paper profile that holds `text`.
int line_of(const std::string& text) {
  std::ifstream in(sim::assets_dir() + "/profiles/paper.toml");
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find(text) != std::string::npos) return n;
  }
  return 0;
}

TEST(LearningParams, TheRuleKeysAreCheckedWithFileLineAndKey) {
  auto has = [](const std::string& message, const std::string& part) {
    return message.find(part) != std::string::npos;
  };
  std::string e = error_for("neighbour_ties = \"oldest\"", "neighbour_ties = \"newest\"");
  EXPECT_TRUE(has(e, ".toml:" + std::to_string(line_of("neighbour_ties =")) +
                         ": learning.neighbour_ties: unknown neighbour tie rule 'newest' (known: "
                         "oldest, rebuild)"))
      << e;
  e = error_for("choice_ties = \"random\"", "choice_ties = \"last\"");
  EXPECT_TRUE(has(e, "learning.choice_ties: unknown choice tie rule 'last' (known: random, first)"))
      << e;
  e = error_for("motor_clip = \"inverse\"", "motor_clip = \"never\"");
  EXPECT_TRUE(has(e,
                  "learning.motor_clip: unknown motor clip rule 'never' (known: inverse, "
                  "execution)"))
      << e;
  e = error_for("competence_floor = 0.1", "competence_floor = -0.1");
  EXPECT_TRUE(has(e, "learning.competence_floor: must be >= 0")) << e;
  e = error_for("exploration_steps = [12, 25, 37]", "exploration_steps = [12, 30]");
  EXPECT_TRUE(has(e,
                  "learning.exploration_steps: step 30 is neither a sample step (12, 25, 37, "
                  "environment.sensory.sample_steps) nor the last step (49)"))
      << e;
  e = error_for("exploration_steps = [12, 25, 37]", "exploration_steps = [37, 12]");
  EXPECT_TRUE(has(e, "strictly increasing")) << e;
  e = error_for("exploration_steps = [12, 25, 37]", "exploration_steps = []");
  EXPECT_TRUE(has(e, "learning.exploration_steps")) << e;
  e = error_for("choice_ties = \"random\"", "");
  EXPECT_TRUE(has(e, "[learning]: missing key 'choice_ties'")) << e;
  // The last step is always allowed: the final position.
  EXPECT_EQ(error_for("exploration_steps = [12, 25, 37]", "exploration_steps = [12, 49]"), "");
}

TEST(LearningParams, RunOptionsOverrideTheProfileAndAreCompleted) {
  auto profile = sim::load_profile("cogsci2016");
  RuleOptions o;
  o.neighbour_ties = "rebuild";
  o.competence_floor = 0.0;
  const LearningParams p = resolve_learning_params(*profile, o);
  EXPECT_EQ(p.neighbour_ties, NeighbourTies::rebuild);
  EXPECT_EQ(p.competence_floor, 0.0);
  EXPECT_EQ(p.rule, LearningRule::chain);  // the profile's
  EXPECT_EQ(o.learning_rule, "chain");     // completed with the values in force
  EXPECT_EQ(o.interest, "deviation");
  EXPECT_EQ(o.choice_ties, "first");
  EXPECT_EQ(o.motor_clip, "execution");
  RuleOptions bad;
  bad.learning_rule = "some";
  EXPECT_THROW(resolve_learning_params(*profile, bad), core::InputError);
  bad = {};
  bad.competence_floor = -1;
  EXPECT_THROW(validate(bad), core::InputError);
  bad.competence_floor = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(validate(bad), core::InputError);
  EXPECT_EQ(parse_learning_rule("all"), LearningRule::all);
  // The progress measure has no floor: setting one is a mistake.
  RuleOptions progress;
  progress.interest = "progress";
  progress.competence_floor = 0.0;
  try {
    resolve_learning_params(*profile, progress);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "--competence-floor applies to the deviation interest measure only "
                 "(the interest measure in force is progress)");
  }
}

}  // namespace
}  // namespace tooluse::learning
