// `tooluse conditions`, and condition files through `run` and `sweep`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_runner.h"
#include "sim/profile.h"

namespace tooluse::apps {
namespace {

namespace fs = std::filesystem;
using testing::run_tooluse;

fs::path fresh(const std::string& name) {
  fs::path p = fs::path(::testing::TempDir()) / ("conditions_command_test_" + name);
  fs::remove_all(p);
  return p;
}

std::string examples() { return sim::assets_dir() + "/examples/conditions/"; }

TEST(ConditionsCommand, ListsTheBuiltInsWithTheirSets) {
  auto r = run_tooluse("conditions");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("H1-CL              six modules, epsilon-prop module choice, tool by local "
                       "competence [all, paper]\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("H-RGB-P-AMB        authors': six modules, epsilon-prop module choice, "
                       "tool by local competence (= H1-CL) [authors]\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("M-NN-LP-AMB        IROS 2016: 15 modules, module by learning progress "
                       "(active model babbling) [iros2016]\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 22);
}

TEST(ConditionsCommand, ChecksAFileAndShowsItsModulesAndColumns) {
  auto r = run_tooluse("conditions " + examples() + "H1-no-mod4.toml --profile cogsci2016");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("    mod3: stick1 (10-15) -> object (22-23)\n"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("    mod1: motor (motor) -> hand (1-9), exploration noise\n"),
            std::string::npos);
  EXPECT_EQ(r.out.find("several modules produce"), std::string::npos) << "nobody reads object";
  auto h1 = run_tooluse("conditions " + sim::assets_dir() + "/conditions/H1.toml");
  EXPECT_NE(h1.out.find("several modules produce 'object': chosen by interest, epsilon 0.1"),
            std::string::npos)
      << h1.out;
}

TEST(ConditionsCommand, ABadFileIsFileLineKeyAndNothingIsWritten) {
  const fs::path dir = fresh("bad");
  fs::create_directories(dir);
  std::ofstream(dir / "arch.toml") << "description = \"x\"\n[[module]]\nname = \"a\"\n"
                                      "input = \"motor\"\noutput = \"hand\"\n[spaces]\n"
                                      "wide = \"1-30\"\n";
  std::ofstream(dir / "C.toml") << "description = \"x\"\narchitecture = \"arch.toml\"\n"
                                   "goals = \"random\"\n";
  auto r = run_tooluse("conditions " + (dir / "C.toml").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tooluse: error: " + (dir / "arch.toml").string() +
                       ":7: spaces.wide: column 26 is out of range: the sensory vector has 25 "
                       "columns\n");
  // The same mistake stops `run` and `sweep` before any folder exists.
  auto run = run_tooluse("run --condition " + (dir / "C.toml").string() +
                         " --iterations 10 --seed 1 --out " + (dir / "run").string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, r.err);
  EXPECT_FALSE(fs::exists(dir / "run"));
  auto sweep = run_tooluse("sweep --conditions H1," + (dir / "C.toml").string() +
                           " --trials 1 --iterations 10 --out " + (dir / "sweep").string());
  EXPECT_EQ(sweep.exit_code, 1);
  EXPECT_EQ(sweep.err, r.err);
  EXPECT_FALSE(fs::exists(dir / "sweep"));
}

TEST(ConditionsCommand, ASweepNamesAFilesFolderAfterIt) {
  const fs::path out = fresh("sweep");
  auto r = run_tooluse("sweep --conditions H0-MB," + examples() + "H1-one-tool.toml --trials 1 " +
                       "--iterations 300 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "H1-one-tool/trial-00/config.json"));
  EXPECT_TRUE(fs::exists(out / "H0-MB/trial-00/config.json"));
  const std::string babbling = testing::slurp((out / "H1-one-tool/trial-00/babbling.csv").string());
  EXPECT_EQ(babbling.find("mod5"), std::string::npos);
  EXPECT_NE(babbling.find("mod4"), std::string::npos);
  // Resuming with the same command skips it; a second name for one folder is refused.
  auto again = run_tooluse("sweep --conditions H0-MB," + examples() + "H1-one-tool.toml " +
                           "--trials 1 --iterations 300 --out " + out.string());
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("0 trials run, 2 already finished"), std::string::npos) << again.err;
  const std::string builtin_file = sim::assets_dir() + "/conditions/H1.toml";
  auto twice = run_tooluse("sweep --conditions H1," + builtin_file + " --trials 1 --iterations " +
                           "300 --out " + fresh("twice").string());
  EXPECT_EQ(twice.exit_code, 1);
  EXPECT_EQ(twice.err, "tooluse: error: --conditions: 'H1' is listed twice (as " + builtin_file +
                           ")\n");
  EXPECT_FALSE(fs::exists(fresh("twice")));
}

}  // namespace
}  // namespace tooluse::apps
