// `tooluse run` as a user runs it: where a run may be written (each refusal
// one error line, exit 1, and the whole test folder as it was, byte for
// byte), its progress lines after a resume, and what it says when it is
// stopped by a signal.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "cli_runner.h"

namespace tooluse::apps {
namespace {

namespace fs = std::filesystem;
using testing::refused;
using testing::result_files;
using testing::run_tooluse;
using testing::slurp;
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

// Waits (up to a minute) for `path` to exist.
bool wait_for(const fs::path& path) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(path) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return fs::exists(path);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// Right after a resume the rate was the resumed iterations over this
// process's first milliseconds (41404546 it/s, 0 s left): rates and time
// left are of this process's own iterations.
TEST(RunCommand, ProgressAfterAResumeCountsOnlyThisProcesssIterations) {
  const fs::path out = fresh("resumed");
  // The first snapshot is at 10 000 main iterations: resumed from there (or
  // from 20 000), however fast this machine or build is.
  const std::string args =
      "run --condition H1 --iterations 60000 --seed 2 --checkpoint-every 10000 --out " +
      out.string();
  const std::string log = out.string() + ".log";
  const pid_t pid = testing::spawn_tooluse(args, log);
  ASSERT_TRUE(wait_for(out / ".checkpoint/state.bin"));
  kill(-pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  fs::remove(log);
  ASSERT_FALSE(fs::exists(out / "provenance.json")) << "stopped mid-run";

  auto r = run_tooluse(args + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto provenance = nlohmann::json::parse(slurp((out / "provenance.json").string()));
  const double resumed = provenance["resumed_from_iteration"].get<double>();
  const double own_rate = provenance["iterations_per_second"].get<double>();
  ASSERT_GT(resumed, 10000) << "resumed well into the run";
  const std::regex line(R"(tooluse run: (\d+)/60100 iterations, (- it/s|(\d+) it/s), (.*) left)");
  const std::vector<std::string> lines = lines_of(r.err);
  ASSERT_GE(lines.size(), 2u) << r.err;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(lines[k], m, line)) << lines[k];
    const bool last = k + 1 == lines.size();
    if (k == 0) {
      EXPECT_EQ(m[2], "- it/s") << "one report: no rate yet\n" << r.err;
      EXPECT_EQ(m[4], "time") << "nor time left\n" << r.err;
    }
    if (m[3].matched) {
      EXPECT_LT(std::stod(m[3]), 2 * own_rate) << lines[k] << "\n" << r.err;
    }
    if (last) {
      EXPECT_EQ(m[1], "60100");
      EXPECT_NEAR(std::stod(m[3]), own_rate, 0.25 * own_rate) << r.err;
      EXPECT_EQ(m[4], "0 s");
    }
  }
}

// Ctrl-C and SIGTERM stop a run at once, with the signal's status (the
// shell's 130 and 143), and it says how to go on: the same arguments, shell
// quoted, and --resume; that command continues it to the files of an
// uninterrupted run.
TEST(RunCommand, AStoppedRunSaysHowToResumeIt) {
  const std::string options = "--condition H1 --iterations 40000 --seed 3 --checkpoint-every 500";
  const fs::path reference = fresh("signal_reference");
  ASSERT_EQ(run_tooluse("run " + options + " --out " + reference.string()).exit_code, 0);
  for (int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(sig);
    const fs::path parent = fresh("signal " + std::to_string(sig));
    const fs::path out = parent / "it's here";
    const std::string log = fs::path(::testing::TempDir()) / "run_signal.log";
    const pid_t pid = testing::spawn_tooluse(
        "run " + options + " --out '" + parent.string() + "/it'\\''s here'", log);
    ASSERT_TRUE(wait_for(out / ".checkpoint/state.bin"));
    kill(-pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status;
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_FALSE(fs::exists(out / "provenance.json")) << "stopped mid-run";
    const std::string said = slurp(log);
    const std::string command =
        "tooluse run " + options + " --out '" + parent.string() + "/it'\\''s here' --resume";
    EXPECT_NE(
        said.find(std::string("tooluse run: stopped by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") +
                  "; resume it with: " + command + "\n"),
        std::string::npos)
        << said;
    auto resumed = run_tooluse(command.substr(std::string("tooluse ").size()));
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    EXPECT_EQ(result_files(out), result_files(reference));
    fs::remove_all(parent);
  }
}

// Run with --resume already: it is not said twice.
TEST(RunCommand, AResumedRunThatIsStoppedAgainSaysTheSameCommand) {
  const fs::path out = fresh("resume_twice");
  const std::string args =
      "run --condition H1 --iterations 40000 --seed 4 --resume --out " + out.string();
  const std::string log = out.string() + ".log";
  const pid_t pid = testing::spawn_tooluse(args, log);
  ASSERT_TRUE(wait_for(out / ".checkpoint/datasets.log"));
  kill(-pid, SIGINT);
  waitpid(pid, nullptr, 0);
  EXPECT_NE(slurp(log).find("resume it with: tooluse " + args + "\n"), std::string::npos)
      << slurp(log);
  fs::remove(log);
  fs::remove_all(out);
}

}  // namespace
}  // namespace tooluse::apps
