// `tooluse run --out`: where a run may be written. Each refusal is one error
// line, exit 1, and the whole test folder as it was, byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_runner.h"

namespace tooluse::apps {
namespace {

namespace fs = std::filesystem;
using testing::refused;
using testing::run_tooluse;
using testing::tree_snapshot;

const std::string kRun = "run --condition H1 --iterations 200 --seed 1 --measure-every 100 ";

fs::path fresh(const std::string& name) {
  fs::path d = fs::path(::testing::TempDir()) / ("run_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(RunCommand, AFolderInsideARunFolderIsRefused) {
  const fs::path dir = fresh("inside_run");
  ASSERT_EQ(run_tooluse(kRun + "--out " + (dir / "h1").string()).exit_code, 0);
  // Its .checkpoint is removed whole when a run finishes: a run there would go with it.
  fs::create_directories(dir / "h1" / ".checkpoint");
  const auto before = tree_snapshot(dir);
  for (const char* inside : {"h1/sub", "h1/.checkpoint/sub", "h1/./sub/../other"}) {
    const auto r = run_tooluse(kRun + "--out " + (dir / inside).string());
    EXPECT_TRUE(refused(r, "lies inside the run folder '" + (dir / "h1").string() + "'"))
        << inside;
    EXPECT_EQ(tree_snapshot(dir), before) << inside;
  }
}

TEST(RunCommand, AFolderInsideAReportFolderIsRefused) {
  const fs::path dir = fresh("inside_report");
  fs::create_directories(dir / "report");
  std::ofstream(dir / "report" / ".tooluse-report") << "{}\n";
  const auto before = tree_snapshot(dir);
  const auto r = run_tooluse(kRun + "--out " + (dir / "report" / "h1").string());
  EXPECT_TRUE(refused(r, "lies inside the report folder"));
  EXPECT_EQ(tree_snapshot(dir), before);
}

TEST(RunCommand, AUsersLockFileIsNotTakenForARunsOwn) {
  // A run finishing removes the .lock file it made; a folder holding a
  // user's .lock (with something in it) is not an empty one.
  const fs::path dir = fresh("users_lock");
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / ".lock") << "the user's\n";
  const auto before = tree_snapshot(dir);
  const auto r = run_tooluse(kRun + "--out " + (dir / "out").string());
  EXPECT_TRUE(refused(r, "is not empty"));
  EXPECT_EQ(tree_snapshot(dir), before);
}

TEST(RunCommand, AUsersFolderIsRefusedWithOrWithoutResume) {
  const fs::path dir = fresh("users_folder");
  fs::create_directories(dir / "victim");
  std::ofstream(dir / "victim" / "notes.txt") << "my notes\n";
  const auto before = tree_snapshot(dir);
  EXPECT_TRUE(refused(run_tooluse(kRun + "--out " + (dir / "victim").string()), "is not empty"));
  EXPECT_TRUE(refused(run_tooluse(kRun + "--resume --out " + (dir / "victim").string()),
                      "holds no config.json"));
  EXPECT_EQ(tree_snapshot(dir), before);
}

}  // namespace
}  // namespace tooluse::apps
