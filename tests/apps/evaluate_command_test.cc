// Competence on test goals from the command line: `run`/`sweep
// --evaluate-at` and `tooluse evaluate`, as a user types them; each refusal
// one error line, exit 1, and the test folder as it was, byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_runner.h"

namespace tooluse::apps {
namespace {

namespace fs = std::filesystem;
using testing::refused;
using testing::run_tooluse;
using testing::slurp;
using testing::tree_snapshot;

fs::path fresh(const std::string& name) {
  fs::path d = fs::path(::testing::TempDir()) / ("evaluate_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

const std::string kRun = "run --condition H1 --iterations 1000 --seed 2 --measure-every 500 ";

TEST(EvaluateCommand, ABadGoalFileIsNamedByFileAndLine) {
  const fs::path dir = fresh("bad_file");
  std::ofstream(dir / "goals.toml") << "space = \"object\"\npoints = [\n  [0.0, 1.0],\n"
                                       "  [0.5, 0.5, 0.5],\n]\n";
  const auto before = tree_snapshot(dir);
  const auto r = run_tooluse(kRun + "--out " + (dir / "run").string() +
                             " --evaluate-at 0,1000 --goals " + (dir / "goals.toml").string());
  EXPECT_TRUE(refused(r, (dir / "goals.toml").string() +
                             ":4: points[1]: has 3 numbers, the first point 2"));
  EXPECT_EQ(tree_snapshot(dir), before);
  std::ofstream(dir / "space.toml") << "space = \"objects\"\npoints = [[0.0, 1.0]]\n";
  const auto before2 = tree_snapshot(dir);
  const auto s = run_tooluse(kRun + "--out " + (dir / "run").string() +
                             " --evaluate-at 0 --goals " + (dir / "space.toml").string());
  EXPECT_TRUE(refused(s, (dir / "space.toml").string() + ":1: space: no space 'objects'"));
  EXPECT_EQ(tree_snapshot(dir), before2);
}

TEST(EvaluateCommand, BadOptionsAreRefusedBeforeAnythingIsWritten) {
  const fs::path dir = fresh("bad_options");
  const auto before = tree_snapshot(dir);
  const std::string out = "--out " + (dir / "run").string();
  EXPECT_TRUE(refused(run_tooluse(kRun + out + " --evaluate-at 0,5000"),
                      "--evaluate-at: 5000 is beyond the run's 1000 iterations"));
  EXPECT_TRUE(refused(run_tooluse(kRun + out + " --evaluate-at 500,100"),
                      "--evaluate-at: the iterations must be ascending and distinct"));
  EXPECT_TRUE(refused(run_tooluse(kRun + out + " --goals object"), "--goals needs --evaluate-at"));
  EXPECT_TRUE(refused(run_tooluse(kRun + out + " --evaluate-at 0 --answer best"), "--answer:"));
  EXPECT_TRUE(refused(run_tooluse(kRun + out + " --evaluate-at 0 --goals objet"),
                      "unknown goal set 'objet' (did you mean 'object'?)"));
  EXPECT_TRUE(refused(
      run_tooluse("sweep --conditions H1,H0-GB --trials 1 --iterations 1000 --out " +
                  (dir / "sweep").string() + " --evaluate-at 0,2000"),
      "--evaluate-at: 2000 is beyond the run's 1000 iterations"));
  EXPECT_EQ(tree_snapshot(dir), before);
}

TEST(EvaluateCommand, AfterTheFactOverASweepGivesTheSweepsNumbers) {
  const fs::path dir = fresh("sweep");
  const std::string sweep = "sweep --conditions H1,H0-GB --trials 2 --iterations 1500 "
                            "--measure-every 500 --jobs 2 --out ";
  ASSERT_EQ(run_tooluse(sweep + (dir / "with").string() +
                        " --evaluate-at 0,700,1500 --answer exploit,dataset")
                .exit_code,
            0);
  ASSERT_EQ(run_tooluse(sweep + (dir / "without").string()).exit_code, 0);
  const auto r = run_tooluse("evaluate " + (dir / "without").string() +
                             " --at 0,700,1500 --answer exploit,dataset --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int runs = 0;
  for (const char* c : {"H1", "H0-GB"}) {
    for (const char* t : {"trial-00", "trial-01"}) {
      const fs::path a = dir / "with" / c / t, b = dir / "without" / c / t;
      ASSERT_TRUE(fs::exists(b / "competence.csv")) << b;
      EXPECT_EQ(slurp((a / "competence.csv").string()), slurp((b / "competence.csv").string()));
      EXPECT_EQ(slurp((a / "competence.json").string()), slurp((b / "competence.json").string()));
      EXPECT_EQ(slurp((a / "exploration.csv").string()), slurp((b / "exploration.csv").string()));
      ++runs;
    }
  }
  EXPECT_EQ(runs, 4);
  // Again: every run already holds it.
  const auto again = run_tooluse("evaluate " + (dir / "without").string() +
                                 " --at 0,700,1500 --answer exploit,dataset");
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.err.find("already evaluated"), std::string::npos) << again.err;
  // Another file name in each run.
  ASSERT_EQ(run_tooluse("evaluate " + (dir / "without").string() +
                        " --at 1500 --goals object --out competence-object.csv")
                .exit_code,
            0);
  EXPECT_TRUE(fs::exists(dir / "without" / "H1" / "trial-01" / "competence-object.json"));
}

TEST(EvaluateCommand, AnUnfinishedOrMissingRunIsRefused) {
  const fs::path dir = fresh("unfinished");
  ASSERT_EQ(run_tooluse(kRun + "--out " + (dir / "run").string()).exit_code, 0);
  fs::create_directories(dir / "run" / ".checkpoint");  // as a killed run leaves it
  const auto before = tree_snapshot(dir);
  EXPECT_TRUE(refused(run_tooluse("evaluate " + (dir / "run").string() + " --at 0"),
                      "is unfinished"));
  EXPECT_TRUE(refused(run_tooluse("evaluate " + dir.string() + "/nothing --at 0"),
                      "is not a folder"));
  EXPECT_TRUE(refused(run_tooluse("evaluate " + (dir / "run").string()), "--at is required"));
  EXPECT_EQ(tree_snapshot(dir), before);
  fs::remove_all(dir / "run" / ".checkpoint");
  const auto after = tree_snapshot(dir);
  EXPECT_TRUE(refused(run_tooluse("evaluate " + (dir / "run").string() + " --at 0,1500"),
                      "--at: 1500 is beyond the run's 1000 iterations"));
  EXPECT_EQ(tree_snapshot(dir), after);
}

}  // namespace
}  // namespace tooluse::apps
