#include "sim/profile.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "core/error.h"

namespace tooluse::sim {
namespace {

std::string paper_text() {
  std::ifstream in(assets_dir() + "/profiles/paper.toml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes paper.toml with `from` replaced by `to` and returns the path.
std::string edited_profile(const std::string& from, const std::string& to) {
  std::string text = paper_text();
  std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "not in paper.toml: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  // CTest runs each test in its own process, in parallel: the name holds the
  // process and both texts, so two tests never write one file.
  std::string path = testing::TempDir() + "/edited_" + std::to_string(::getpid()) + "_" +
                     std::to_string(std::hash<std::string>{}(from + '\0' + to)) + ".toml";
  std::ofstream(path) << text;
  return path;
}

// The line of `needle` in paper.toml (1-based).
int line_of(const std::string& needle) {
  std::string text = paper_text();
  std::size_t at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

std::string load_error(const std::string& path) {
  try {
    load_profile(path);
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "loading " << path << " did not fail";
  return "";
}

TEST(Profile, PaperHoldsTheNumbersOfTheDraft) {
  auto p = load_profile("paper");
  const EnvironmentDef& e = p->environment;
  EXPECT_EQ(p->name, "paper");
  EXPECT_EQ(e.dmp.basis_per_dof, 3);
  EXPECT_EQ(e.dmp.weight_scale, 200);
  EXPECT_FALSE(e.dmp.goal_in_motor);
  EXPECT_EQ(e.dmp.motor_dims(), 12);
  EXPECT_EQ(e.sensory.sample_steps, (std::vector<int>{12, 25, 37}));
  EXPECT_EQ(e.grasp_tolerance, 0.1);
  EXPECT_EQ(e.boxes.centres.size(), 10u);
  EXPECT_NEAR(e.sticks[0].far_end().x, -1.174264, 1e-6);
  EXPECT_NEAR(e.sticks[0].far_end().y, 0.674264, 1e-6);
  EXPECT_NEAR(e.sticks[1].far_end().x, 0.962132, 1e-6);
  EXPECT_NEAR(e.sticks[1].far_end().y, 0.462132, 1e-6);
  EXPECT_TRUE(p->learning().contains("rule"));
}

TEST(Profile, Cogsci2016HoldsTheNumbersOfTheAuthorsCode) {
  auto p = load_profile("cogsci2016");
  const EnvironmentDef& e = p->environment;
  EXPECT_EQ(e.dmp.basis_per_dof, 2);
  EXPECT_EQ(e.dmp.weight_scale, 500);
  EXPECT_TRUE(e.dmp.goal_in_motor);
  EXPECT_EQ(e.dmp.motor_dims(), 12);
  EXPECT_EQ(e.sensory.sample_steps, (std::vector<int>{15, 32, 49}));
  EXPECT_EQ(e.grasp_tolerance, 0.2);
}

TEST(Profile, NameOrPath) {
  auto by_path = load_profile(assets_dir() + "/profiles/cogsci2016.toml");
  EXPECT_EQ(by_path->name, "cogsci2016");
  EXPECT_EQ(known_profiles(), (std::vector<std::string>{"cogsci2016", "iros2016", "paper"}));
  try {
    load_profile("papr");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "unknown profile 'papr' (known: cogsci2016, iros2016, paper; or give a path to a .toml "
                 "file)");
  }
  EXPECT_NE(load_error("/no/such/profile.toml").find("does not exist"), std::string::npos);
}

TEST(Profile, UnknownKeyIsAnErrorWithFileLineAndKey) {
  std::string path = edited_profile("dt = 0.04", "dt = 0.04\ndtt = 1.0");
  EXPECT_EQ(load_error(path), path + ":" + std::to_string(line_of("dt = 0.04") + 1) +
                                  ": environment.dmp.dtt: unknown key (did you mean 'dt'?)");
}

TEST(Profile, MissingKeyNamesItsTable) {
  std::string path = edited_profile("tau = 1.0\n", "");
  EXPECT_EQ(load_error(path), path + ":" + std::to_string(line_of("[environment.dmp]")) +
                                  ": [environment.dmp]: missing key 'tau'");
}

TEST(Profile, WrongTypeIsAnError) {
  std::string path = edited_profile("steps = 50", "steps = \"fifty\"");
  EXPECT_EQ(load_error(path), path + ":" + std::to_string(line_of("steps = 50")) +
                                  ": environment.dmp.steps: expected an integer, found a string");
}

TEST(Profile, ImpossibleValuesAreErrors) {
  struct Case {
    std::string from, to, message;
  };
  const Case cases[] = {
      {"link_lengths = [0.5, 0.3, 0.2]", "link_lengths = [0.5, -0.3, 0.2]",
       "environment.arm.link_lengths: link 2 must have a length > 0"},
      {"sample_steps = [12, 25, 37]", "sample_steps = [12, 25, 50]",
       "environment.sensory.sample_steps: step 50 is outside 0..49"},
      {"sample_steps = [12, 25, 37]", "sample_steps = [25, 12, 37]",
       "environment.sensory.sample_steps: steps must be strictly increasing"},
      {"length = 0.6", "length = -0.6", "environment.sticks[0].length: must be > 0, got -0.6"},
      {"hand = [-1.0, 1.0]", "hand = [1.0, -1.0]",
       "environment.sensory.hand: bounds must be [min, max] with min < max, got [1, -1]"},
      {"hand = [-1.0, 1.0]", "hand = [-1.0e300, 1.0e300]",
       "environment.sensory.hand: bounds must lie within +-1e+150 (distances across the space "
       "must not overflow), got [-1e+300, 1e+300]"},
      {"grasp_tolerance = 0.1", "grasp_tolerance = 0",
       "environment.arm.grasp_tolerance: must be > 0, got 0"},
      {"substeps = 4", "substeps = 1", "environment.box2d.substeps: must be in 2..1000, got 1"},
      {"basis_per_dof = 3", "basis_per_dof = 0",
       "environment.dmp.basis_per_dof: must be in 1..64, got 0"},
      {"[[environment.sticks]]   # stick 2: short, right\nlength = 0.3\nhandle = [0.75, 0.25]\n"
       "angle = 0.25\n",
       "", "environment.sticks: expected exactly 2 [[environment.sticks]] tables"},
  };
  for (const Case& c : cases) {
    std::string e = load_error(edited_profile(c.from, c.to));
    EXPECT_NE(e.find(c.message), std::string::npos) << "got: " << e;
    EXPECT_EQ(e.find(testing::TempDir()), 0u) << "the file is named first: " << e;
  }
}

TEST(Profile, LearningTableIsRequired) {
  std::string text = paper_text();
  std::string path = edited_profile(text.substr(text.find("[learning]")), "");
  EXPECT_NE(load_error(path).find("missing key 'learning'"), std::string::npos);
}

TEST(Profile, UnknownTopLevelTable) {
  std::string path = edited_profile("[learning]", "[learnings]\nx = 1\n[learning]");
  EXPECT_NE(load_error(path).find("learnings: unknown key"), std::string::npos);
}

TEST(Profile, SyntaxErrorNamesTheLine) {
  std::string path = edited_profile("alpha_y = 25.0", "alpha_y = = 25.0");
  std::string e = load_error(path);
  EXPECT_EQ(e.rfind(path + ":" + std::to_string(line_of("alpha_y = 25.0")) + ":", 0), 0u) << e;
}

TEST(Profile, TheDefaultAssetsFolderCanBeMovedButTheVariableWins) {
  // What the installed Python module does: its own copy of the assets.
  const std::string original = assets_dir();
  const char* variable = std::getenv("TOOLUSE_ASSETS");
  if (variable && *variable) GTEST_SKIP() << "TOOLUSE_ASSETS is set";
  set_default_assets_dir("/nonexistent/assets");
  EXPECT_EQ(assets_dir(), "/nonexistent/assets");
  EXPECT_TRUE(known_profiles().empty());
  setenv("TOOLUSE_ASSETS", original.c_str(), 1);
  EXPECT_EQ(assets_dir(), original);
  unsetenv("TOOLUSE_ASSETS");
  set_default_assets_dir(original);
  EXPECT_EQ(known_profiles(), (std::vector<std::string>{"cogsci2016", "iros2016", "paper"}));
}

}  // namespace
}  // namespace tooluse::sim
