// `tooluse sweep` end to end: folders, manifest, skip and resume, bad input.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <sstream>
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

fs::path fresh(const std::string& name) {
  fs::path d = fs::path(::testing::TempDir()) / ("sweep_" + name);
  fs::remove_all(d);
  return d;
}

TEST(SweepCommand, RunsEveryTrialIntoItsFolderWithAManifest) {
  fs::path out = fresh("basic");
  auto r = run_tooluse(
      "sweep --conditions H0-MB,H1 --trials 2 --iterations 1000 --jobs 2 "
      "--seed-base 40 --measure-every 500 --out " +
      out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* c : {"H0-MB", "H1"}) {
    for (const char* t : {"trial-00", "trial-01"}) {
      fs::path run = out / c / t;
      EXPECT_TRUE(fs::exists(run / "exploration.csv")) << run;
      EXPECT_FALSE(fs::exists(run / ".checkpoint")) << run;
      auto config = nlohmann::json::parse(slurp((run / "config.json").string()));
      EXPECT_EQ(config["condition"], c);
      EXPECT_EQ(config["seed"], std::string(t) == "trial-00" ? 40 : 41);
      EXPECT_EQ(config["iterations"], 1000);
    }
  }
  auto manifest = nlohmann::json::parse(slurp((out / "sweep.json").string()));
  EXPECT_EQ(manifest["runs"].size(), 4u);
  for (const auto& run : manifest["runs"]) EXPECT_EQ(run["status"], "finished");
  EXPECT_EQ(manifest["conditions"], (nlohmann::json{"H0-MB", "H1"}));
  EXPECT_TRUE(manifest.contains("wall_seconds"));
  EXPECT_NE(r.err.find("4 trials run, 0 already finished, 0 failed"), std::string::npos) << r.err;

  // The same command again: nothing to do, the same files.
  auto before = result_files(out);
  auto again = run_tooluse(
      "sweep --conditions H0-MB,H1 --trials 2 --iterations 1000 --jobs 2 "
      "--seed-base 40 --measure-every 500 --out " +
      out.string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("0 trials run, 4 already finished"), std::string::npos) << again.err;
  EXPECT_EQ(result_files(out), before);
}

TEST(SweepCommand, KilledThenRerunCompletesWithoutRedoingFinishedTrials) {
  const std::string args =
      "sweep --conditions H0-GB,H1 --trials 2 --iterations 12000 --jobs 1 --measure-every 2000 "
      "--checkpoint-every 1000 --out ";
  fs::path reference = fresh("reference");
  ASSERT_EQ(run_tooluse(args + reference.string()).exit_code, 0);

  fs::path out = fresh("killed");
  const std::string log = (fs::path(::testing::TempDir()) / "sweep_killed.log").string();
  pid_t pid = testing::spawn_tooluse(args + out.string(), log);
  // Kill it once the first trial has finished and the second is under way.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(out / "H0-GB/trial-01/.checkpoint/state.bin") &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(-pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(fs::exists(out / "H0-GB/trial-00/provenance.json")) << slurp(log);
  ASSERT_TRUE(fs::exists(out / "H0-GB/trial-01/.checkpoint")) << "killed mid-trial";

  auto r = run_tooluse(args + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("3 trials run, 1 already finished, 0 failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("resumed from iteration"), std::string::npos) << r.err;
  EXPECT_EQ(result_files(out), result_files(reference)) << "same files as an uninterrupted sweep";
}

// Found by the sweep_json fuzz target: a manifest that is JSON but not an
// object (here the number 9) escaped as an internal error (exit 3).
TEST(SweepCommand, AManifestThatIsNotAnObjectIsRefusedByName) {
  const fs::path out = fresh("not_an_object");
  fs::create_directories(out);
  for (const std::string text : {"9", "[1, 2]", "{\"command\": 5}"}) {
    std::ofstream(out / "sweep.json") << text;
    auto r = run_tooluse("sweep --conditions H0-MB --trials 1 --iterations 10 --out " +
                         out.string());
    EXPECT_EQ(r.exit_code, 1) << text << ": " << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(text[0] == '{' ? "its command was: ?" : "sweep.json' is not a sweep "
                                                                   "manifest (expected a JSON "
                                                                   "object"),
              std::string::npos)
        << r.err;
  }
}

// Fault injection: SIGKILL at 20 random moments, each time the same command
// again; the final folder holds what an uninterrupted sweep writes.
// Where a sweep may write: each refusal is one error line, exit 1, and the
// whole folder as it was, byte for byte (the manifest included).
const std::string kSmallSweep =
    "sweep --conditions H0-MB --trials 2 --iterations 200 --measure-every 100 --jobs 1 --out ";

TEST(SweepCommand, AnOutInsideARunFolderOrThatIsAFileIsRefused) {
  const fs::path dir = fresh("out_inside_run");
  fs::create_directories(dir);
  ASSERT_EQ(run_tooluse("run --condition H1 --iterations 200 --seed 1 --out " +
                        (dir / "h1").string()).exit_code, 0);
  std::ofstream(dir / "file") << "a file\n";
  const auto before = tree_snapshot(dir);
  EXPECT_TRUE(refused(run_tooluse(kSmallSweep + (dir / "h1" / "sweep").string()),
                      "lies inside the run folder '" + (dir / "h1").string() + "'"));
  EXPECT_TRUE(refused(run_tooluse(kSmallSweep + (dir / "h1").string()), "is a run folder"));
  EXPECT_TRUE(refused(run_tooluse(kSmallSweep + (dir / "file").string()),
                      "exists and is not a folder"));
  EXPECT_EQ(tree_snapshot(dir), before);
}

TEST(SweepCommand, ATrialFolderOfAUsersFilesIsRefusedBeforeAnythingIsWritten) {
  const fs::path out = fresh("users_trial_folder");
  ASSERT_EQ(run_tooluse(kSmallSweep + out.string()).exit_code, 0);
  // trial-01 replaced by a folder of the user's: not a run, and the sweep
  // would resume "its" trial among those files.
  fs::remove_all(out / "H0-MB" / "trial-01");
  fs::create_directories(out / "H0-MB" / "trial-01");
  std::ofstream(out / "H0-MB" / "trial-01" / "notes.txt") << "my notes\n";
  auto before = tree_snapshot(out);
  EXPECT_TRUE(refused(run_tooluse(kSmallSweep + out.string()),
                      "the trial folder '" + (out / "H0-MB" / "trial-01").string() +
                          "' holds files but no config.json"));
  EXPECT_EQ(tree_snapshot(out), before);

  // The condition's folder made a run folder: its trials would lie inside it.
  fs::remove_all(out / "H0-MB" / "trial-01");
  std::ofstream(out / "H0-MB" / "config.json") << "{\"condition\": \"H1\", \"seed\": 0}\n";
  before = tree_snapshot(out);
  EXPECT_TRUE(refused(run_tooluse(kSmallSweep + out.string()),
                      "lies inside the run folder '" + (out / "H0-MB").string() + "'"));
  EXPECT_EQ(tree_snapshot(out), before);
}

TEST(SweepCommand, AUsersLockFileIsNotTakenForASweepsOwn) {
  // A sweep removes its .lock when it ends: a folder holding a user's .lock
  // (with something in it) is neither empty nor a sweep's.
  const fs::path out = fresh("users_lock");
  fs::create_directories(out);
  std::ofstream(out / ".lock") << "the user's\n";
  const auto before = tree_snapshot(out);
  EXPECT_TRUE(refused(run_tooluse(kSmallSweep + out.string()), "is not empty"));
  EXPECT_EQ(tree_snapshot(out), before);
}

TEST(SweepCommand, KilledAtTwentyRandomMomentsEndsWithTheUninterruptedFiles) {
  const std::string args =
      "sweep --conditions H0-GB,H1 --trials 2 --iterations 5000 --jobs 2 --measure-every 1000 "
      "--checkpoint-every 300 --out ";
  const fs::path reference = fresh("twenty_reference");
  ASSERT_EQ(run_tooluse(args + reference.string()).exit_code, 0);
  const fs::path out = fresh("twenty");
  const std::string log = (fs::path(::testing::TempDir()) / "sweep_twenty.log").string();
  std::mt19937 rng(std::random_device{}());
  std::string delays;
  for (int k = 0; k < 20; ++k) {
    const int ms = std::uniform_int_distribution<int>(30, 600)(rng);
    delays += std::to_string(ms) + " ";
    pid_t pid = testing::spawn_tooluse(args + out.string(), log);
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    kill(-pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
  }
  auto r = run_tooluse(args + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err << "\nkilled after (ms): " << delays;
  EXPECT_EQ(result_files(out), result_files(reference)) << "killed after (ms): " << delays;
}

// SIGINT (Ctrl-C) and SIGTERM (what Slurm sends at the time limit) stop a
// sweep at once, as the signal's default (the shell reports 130 and 143);
// the same command resumes it to the same files.
TEST(SweepCommand, InterruptedOrTerminatedThenResumedGivesTheSameFiles) {
  const std::string args =
      "sweep --conditions H1 --trials 2 --iterations 8000 --jobs 2 --measure-every 2000 "
      "--checkpoint-every 500 --out ";
  const fs::path reference = fresh("signal_reference");
  ASSERT_EQ(run_tooluse(args + reference.string()).exit_code, 0);
  for (int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(sig);
    const fs::path out = fresh("signal_" + std::to_string(sig));
    const std::string log = (fs::path(::testing::TempDir()) / "sweep_signal.log").string();
    pid_t pid = testing::spawn_tooluse(args + out.string(), log);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(out / "H1/trial-00/.checkpoint/state.bin") &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    kill(-pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status;
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_FALSE(fs::exists(out / "H1/trial-01/provenance.json")) << "stopped mid-sweep";
    // It says how to go on: the manifest's command, which resumes it.
    const std::string command =
        nlohmann::json::parse(slurp((out / "sweep.json").string()))["command"];
    const std::string said = slurp(log);
    EXPECT_NE(said.find(std::string("sweep: stopped by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") +
                        "; resume it with: " + command + "\n"),
              std::string::npos)
        << said;
    ASSERT_EQ(command.rfind("tooluse sweep ", 0), 0u) << command;
    auto r = run_tooluse(command.substr(std::string("tooluse ").size()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(result_files(out), result_files(reference));
    // Its progress counted this process's iterations only: no time left of
    // 0 while iterations remain (what a rate of nothing gave), no rate above
    // the trials' own. (When the second trial has made all its iterations as
    // the first ends, 0 left is the truth.)
    double fastest = 0;
    for (const char* t : {"H1/trial-00", "H1/trial-01"}) {
      const auto p = nlohmann::json::parse(slurp((out / t / "provenance.json").string()));
      fastest = std::max(fastest, p["iterations_per_second"].get<double>());
    }
    std::istringstream lines(r.err);
    const std::regex progress(
        R"(sweep: (\d)/2 trials ended .* (\d+)/(\d+) iterations, (- it/s|(\d+) it/s), (.*) left)");
    int seen = 0;
    for (std::string line; std::getline(lines, line);) {
      std::smatch m;
      if (!std::regex_search(line, m, progress)) continue;
      ++seen;
      if (m[1] != "2" && m[2] != m[3]) {
        EXPECT_NE(m[6], "0.0s") << r.err;
      }
      if (m[5].matched) {
        EXPECT_LT(std::stod(m[5]), 2.5 * fastest) << line << "\n" << r.err;
      }
    }
    EXPECT_GT(seen, 0) << r.err;
  }
}

// The learning-rule options reach every trial, the manifest and the
// command that resumes the sweep; another value on the same folder is refused.
TEST(SweepCommand, RuleOptionsReachTheTrialsAndTheManifest) {
  fs::path out = fresh("rules");
  const std::string cmd =
      "sweep --conditions authors --trials 1 --iterations 300 --profile "
      "cogsci2016 --neighbour-ties rebuild --learning-rule all "
      "--choice-ties first --competence-floor 0 --motor-clip execution "
      "--out " +
      out.string();
  auto r = run_tooluse(cmd);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto manifest = nlohmann::json::parse(slurp((out / "sweep.json").string()));
  EXPECT_EQ(manifest["conditions"].size(), 8u);
  EXPECT_EQ(manifest["neighbour_ties"], "rebuild");
  EXPECT_EQ(manifest["learning_rule"], "all");
  EXPECT_EQ(manifest["choice_ties"], "first");
  EXPECT_EQ(manifest["competence_floor"], 0.0);
  EXPECT_NE(manifest["command"].get<std::string>().find(
                "--learning-rule all --neighbour-ties rebuild --choice-ties first "
                "--motor-clip execution --competence-floor 0"),
            std::string::npos)
      << manifest["command"];
  for (const char* c : {"F-RGB", "H-RGB-P-AMB-PGITC"}) {
    auto config = nlohmann::json::parse(slurp((out / c / "trial-00" / "config.json").string()));
    EXPECT_EQ(config["neighbour_ties"], "rebuild") << c;
    EXPECT_EQ(config["learning_rule"], "all") << c;
    EXPECT_EQ(config["choice_ties"], "first") << c;
    EXPECT_EQ(config["competence_floor"], 0.0) << c;
    EXPECT_EQ(config["motor_clip"], "execution") << c;
  }
  auto other = run_tooluse(
      "sweep --conditions authors --trials 1 --iterations 300 --profile "
      "cogsci2016 --out " +
      out.string());
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_NE(other.err.find("other settings (choice_ties was \"first\", now \"\")"),
            std::string::npos)
      << other.err;
  const fs::path bad_out = fresh("rules_bad");
  auto bad = run_tooluse("sweep --conditions H1 --iterations 10 --choice-ties last --out " +
                         bad_out.string());
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.err, "tooluse: error: unknown choice tie rule 'last' (known: random, first)\n");
  EXPECT_FALSE(fs::exists(bad_out));
  auto floor = run_tooluse("sweep --conditions H1 --iterations 10 --competence-floor 0 --out " +
                           bad_out.string());  // paper: the progress measure, no floor
  EXPECT_EQ(floor.exit_code, 1);
  EXPECT_NE(floor.err.find("--competence-floor applies to the deviation interest measure only"),
            std::string::npos)
      << floor.err;
  auto empty = run_tooluse("sweep --conditions H1 --iterations 10 --neighbour-ties '' --out " +
                           bad_out.string());
  EXPECT_NE(empty.exit_code, 0);
  EXPECT_NE(empty.err.find("--neighbour-ties: a name is needed"), std::string::npos) << empty.err;
  EXPECT_FALSE(fs::exists(bad_out));
}

TEST(SweepCommand, BadInputIsRefusedClearly) {
  fs::path out = fresh("bad");
  auto unknown = run_tooluse("sweep --conditions H1,H2 --iterations 10 --out " + out.string());
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find("H2"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("H0-MB"), std::string::npos)
      << "lists the known ones: " << unknown.err;
  EXPECT_FALSE(fs::exists(out));

  auto negative =
      run_tooluse("sweep --conditions H1 --seed-base -1 --iterations 10 --out " + out.string());
  EXPECT_NE(negative.exit_code, 0);
  EXPECT_NE(negative.err.find("--seed-base"), std::string::npos) << negative.err;
  auto wraps = run_tooluse(
      "sweep --conditions H1 --trials 3 --seed-base 18446744073709551614 "
      "--iterations 10 --out " +
      out.string());
  EXPECT_EQ(wraps.exit_code, 1);
  EXPECT_NE(wraps.err.find("the seeds of 3 trials would pass 2^64 - 1"), std::string::npos)
      << wraps.err;
  for (const char* seed : {"-1", "18446744073709551616", "1e3"}) {
    auto run = run_tooluse(std::string("run --condition H1 --iterations 10 --seed ") + seed +
                           " --out " + out.string());
    EXPECT_NE(run.exit_code, 0) << seed;
    EXPECT_NE(run.err.find(std::string("--seed: a seed is an integer in 0..18446744073709551615, "
                                       "got '") +
                           seed + "'"),
              std::string::npos)
        << run.err;
  }
  EXPECT_FALSE(fs::exists(out));

  auto zero = run_tooluse("sweep --conditions H1 --trials 0 --iterations 10 --out " + out.string());
  EXPECT_EQ(zero.exit_code, 1);
  EXPECT_EQ(zero.err, "tooluse: error: --trials must be >= 1, got 0\n");

  ASSERT_EQ(run_tooluse("sweep --conditions H1 --trials 1 --iterations 200 --out " + out.string())
                .exit_code,
            0);
  auto other =
      run_tooluse("sweep --conditions H1 --trials 1 --iterations 300 --out " + out.string());
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_NE(other.err.find("holds a sweep made with other settings (iterations was 200, now 300)"),
            std::string::npos)
      << other.err;

  fs::path foreign = fresh("foreign");
  fs::create_directories(foreign);
  std::ofstream(foreign / "notes.txt") << "mine\n";
  auto f = run_tooluse("sweep --conditions H1 --iterations 10 --out " + foreign.string());
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_NE(f.err.find("is not empty and holds no sweep manifest"), std::string::npos) << f.err;
}

// --jobs 0 and --jobs -3 meant "all cores" as the default does; they are
// refused, and "auto" says "all cores" on purpose.
TEST(SweepCommand, JobsIsANumberOfTrialsOrAuto) {
  const fs::path out = fresh("jobs");
  for (const std::string jobs : {"0", "-3", "1.5", "two", ""}) {
    SCOPED_TRACE(jobs);
    auto r = run_tooluse("sweep --conditions H0-MB --trials 1 --iterations 10 --jobs '" + jobs +
                         "' --out " + out.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err,
              "tooluse: error: --jobs: expected a number of trials at a time (1 or more) "
              "or 'auto' (all cores), got '" +
                  jobs + "' (tooluse sweep --help lists the options)\n");
    EXPECT_FALSE(fs::exists(out));
  }
  auto r = run_tooluse("sweep --conditions H0-MB --trials 1 --iterations 10 --jobs auto --out " +
                       out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto manifest = nlohmann::json::parse(slurp((out / "sweep.json").string()));
  EXPECT_EQ(manifest["jobs"], static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  auto help = run_tooluse("sweep --help");
  EXPECT_NE(help.out.find("'auto'"), std::string::npos) << help.out;
}

// Every file under `root`, by relative path (timings included: what is
// compared must not have been touched at all).
std::map<std::string, std::string> every_file(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file())
      files[fs::relative(e.path(), root).string()] = slurp(e.path().string());
  }
  return files;
}

// A sweep grows: more --trials on the same settings adds the missing trials
// (seeds seed_base + k), leaving the finished ones as they were; fewer, or
// any other change, is refused.
TEST(SweepCommand, MoreTrialsGrowTheSweep) {
  const std::string args =
      "sweep --conditions H0-MB,H1 --iterations 300 --seed-base 7 --measure-every 100 --out ";
  const fs::path out = fresh("grow");
  ASSERT_EQ(run_tooluse(args + out.string() + " --trials 2").exit_code, 0);
  std::map<std::string, std::string> before;
  for (const char* c : {"H0-MB", "H1"}) {
    for (const auto& [path, text] : every_file(out / c)) before[std::string(c) + "/" + path] = text;
  }
  auto grown = run_tooluse(args + out.string() + " --trials 3");
  ASSERT_EQ(grown.exit_code, 0) << grown.err;
  EXPECT_NE(grown.err.find("2 trials run, 4 already finished, 0 failed"), std::string::npos)
      << grown.err;
  for (const auto& [path, text] : before) {
    EXPECT_EQ(slurp((out / path).string()), text) << path << " was touched";
  }
  auto manifest = nlohmann::json::parse(slurp((out / "sweep.json").string()));
  EXPECT_EQ(manifest["trials"], 3);
  ASSERT_EQ(manifest["runs"].size(), 6u);
  EXPECT_NE(manifest["command"].get<std::string>().find("--trials 3"), std::string::npos);
  for (const auto& run : manifest["runs"]) {
    EXPECT_EQ(run["seed"], 7 + run["trial"].get<int>());
    EXPECT_EQ(run["status"], run["trial"] == 2 ? "finished" : "skipped (already finished)");
  }
  const fs::path reference = fresh("grow_reference");
  ASSERT_EQ(run_tooluse(args + reference.string() + " --trials 3").exit_code, 0);
  EXPECT_EQ(result_files(out), result_files(reference)) << "as if made with --trials 3 at once";

  auto fewer = run_tooluse(args + out.string() + " --trials 2");
  EXPECT_EQ(fewer.exit_code, 1);
  EXPECT_NE(fewer.err.find("holds a sweep of 3 trials per condition; --trials 2 would leave "
                           "trials out of it (a sweep can grow, not shrink)"),
            std::string::npos)
      << fewer.err;
  auto other = run_tooluse(
      "sweep --conditions H0-MB,H1 --iterations 400 --seed-base 7 --measure-every 100 --trials 4 "
      "--out " +
      out.string());
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_NE(other.err.find("other settings (iterations was 300, now 400)"), std::string::npos)
      << other.err;
  EXPECT_EQ(nlohmann::json::parse(slurp((out / "sweep.json").string()))["trials"], 3);
  EXPECT_FALSE(fs::exists(out / "H1/trial-03"));
}

TEST(ReportCommand, EmptyFolderIsAnError) {
  fs::path empty = fresh("empty_report");
  fs::create_directories(empty);
  auto r = run_tooluse("report " + empty.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no finished tooluse runs found"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(empty / "report"));
}

TEST(ReportCommand, ReportsARealSweep) {
  fs::path out = fresh("for_report");
  ASSERT_EQ(run_tooluse("sweep --conditions H0-MB,H1,H1-CL --trials 2 --iterations 1000 --out " +
                        out.string())
                .exit_code,
            0);
  auto r = run_tooluse("report " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp((out / "report/report.md").string());
  EXPECT_NE(md.find("## paper, analytic, informative/progress, ties oldest/random, N=1000"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("![Fig. 1](figures/fig1-scene.png)"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(out / "report/figures/fig1-scene.png"));
  EXPECT_NE(md.find("- sweep `.`: `tooluse sweep --conditions H0-MB,H1,H1-CL"), std::string::npos)
      << md;
}

// A cogsci2016 sweep of the authors' conditions is compared with their runs:
// the object cells the report rebuilds from sphere_positions.csv at their
// checkpoints must equal exploration.csv's rows (else it refuses the run).
// A condition whose choice is among producers of a 6-D space (stick 1): its
// tool_choices.csv has goal_1..goal_6, and Fig. 5 (goals in the plane) is
// left out rather than failing the report (it ended with a KeyError).
TEST(ReportCommand, AChoiceInASpaceThatIsNotAPlaneHasNoFigFive) {
  const std::string condition =
      std::string(TOOLUSE_SOURCE_DIR) + "/tests/data/conditions/wide-choice/Wide.toml";
  const fs::path out = fresh("wide_choice_sweep");
  ASSERT_EQ(run_tooluse("sweep --conditions " + condition +
                        " --trials 1 --iterations 800 --out " + out.string())
                .exit_code,
            0);
  auto r = run_tooluse("report " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp((out / "report/report.md").string());
  EXPECT_EQ(md.find("### Fig. 5"), std::string::npos) << md;
  EXPECT_NE(md.find("Fig. 5 is drawn for choices in a plane; Wide chooses in a 6-D space"),
            std::string::npos)
      << md;
}

TEST(ReportCommand, ComparesTheAuthorsConditionsWithTheirRuns) {
  fs::path out = fresh("authors_report");
  ASSERT_EQ(run_tooluse("sweep --conditions F-RGB,H-RGB-P-AMB,H-RGB-RMB --trials 2 --iterations "
                        "6000 --measure-every 1000 --profile cogsci2016 --out " +
                        out.string())
                .exit_code,
            0);
  auto r = run_tooluse("report " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp((out / "report/report.md").string());
  EXPECT_NE(md.find("### Comparison with the authors' runs (January 2016)"), std::string::npos)
      << md;
  EXPECT_EQ(md.find("### The draft's claims, tested"), std::string::npos)
      << "no draft condition in this sweep";
  const std::string table = slurp((out / "report/authors_object_cells.csv").string());
  for (const char* row : {"F-RGB,1000,", "F-RGB,5000,", "H-RGB-P-AMB,5000,", "H-RGB-RMB,1000,"}) {
    EXPECT_NE(table.find(row), std::string::npos) << row << "\n" << table;
  }
  EXPECT_EQ(table.find(",10000,"), std::string::npos) << "no checkpoint beyond N";
  EXPECT_TRUE(fs::exists(out / "report/authors_moved_by.csv"));
}

}  // namespace
}  // namespace tooluse::apps
