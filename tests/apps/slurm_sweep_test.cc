// `tooluse sweep --slurm` and `--task` end to end, with a stand-in sbatch
// (the real Slurm is tests/apps/slurm_sweep_test.py).
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/trial_sizing.h"
#include "cli_runner.h"

namespace tooluse::apps {
namespace {

namespace fs = std::filesystem;
using testing::refused;
using testing::run_tooluse;
using testing::result_files;
using testing::slurp;
using testing::tree_snapshot;

fs::path fresh(const std::string& name) {
  fs::path d = fs::path(::testing::TempDir()) / ("slurm_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
  return s;
}

// The ```sh blocks of docs/slurm.md that are whole scripts, in order.
std::vector<std::string> documented_scripts() {
  const std::string doc = slurp(std::string(TOOLUSE_SOURCE_DIR) + "/docs/slurm.md");
  std::vector<std::string> scripts;
  for (std::size_t at = doc.find("```sh\n#!/bin/bash\n"); at != std::string::npos;
       at = doc.find("```sh\n#!/bin/bash\n", at + 1)) {
    const std::size_t start = at + 6;
    scripts.push_back(doc.substr(start, doc.find("```", start) - start));
  }
  return scripts;
}

// Runs tooluse with the working folder `cwd` (the scripts record it).
testing::CliResult run_in(const fs::path& cwd, const std::string& args) {
  const fs::path old = fs::current_path();
  fs::current_path(cwd);
  testing::CliResult r = run_tooluse(args);
  fs::current_path(old);
  return r;
}


const char* kDemo =
    "sweep --conditions H1,H0-MB --trials 2 --iterations 1000 --out sweeps/demo --slurm "
    "--partition short --time 0-01:00:00 --mem 1G";

TEST(SlurmSweep, ScriptsAreTheDocumentedOnes) {
  const fs::path study = fresh("study");
  auto r = run_in(study, kDemo);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "") << "nothing submitted, no job ids";
  const std::vector<std::string> documented = documented_scripts();
  ASSERT_EQ(documented.size(), 2u) << "docs/slurm.md shows trials.sbatch and report.sbatch";
  auto as_documented = [&](const fs::path& p) {
    std::string s = slurp(p.string());
    s = replace_all(s, fs::canonical(TOOLUSE_BIN).string(), "/opt/tooluse/bin/tooluse");
    s = replace_all(s, fs::canonical(study).string(), "/home/me/study");
    return replace_all(s, "(tooluse " TOOLUSE_VERSION ")", "(tooluse 0.1.0)");
  };
  EXPECT_EQ(as_documented(study / "sweeps/demo/slurm/trials.sbatch"), documented[0]);
  EXPECT_EQ(as_documented(study / "sweeps/demo/slurm/report.sbatch"), documented[1]);
  EXPECT_NE(fs::status(study / "sweeps/demo/slurm/trials.sbatch").permissions() &
                fs::perms::owner_exec,
            fs::perms::none);
  EXPECT_TRUE(fs::is_directory(study / "sweeps/demo/slurm/logs"));
  // The printed hint is the README's manual submission.
  EXPECT_NE(r.err.find("sbatch --dependency=afterany:$id "), std::string::npos) << r.err;

  auto m = nlohmann::json::parse(slurp((study / "sweeps/demo/sweep.json").string()));
  EXPECT_EQ(m["scheduler"], "slurm");
  EXPECT_EQ(m["slurm"]["array"], "0-3");
  EXPECT_EQ(m["slurm"]["time"], "0-01:00:00");
  ASSERT_EQ(m["runs"].size(), 4u);
  EXPECT_EQ(m["runs"][2]["condition"], "H0-MB");
  EXPECT_EQ(m["runs"][2]["seed"], 0);
  EXPECT_EQ(m["runs"][3]["folder"], "sweeps/demo/H0-MB/trial-01");
  for (const auto& run : m["runs"]) EXPECT_EQ(run["status"], "prepared");
}

TEST(SlurmSweep, ResourcesAreSizedFromAMeasuredTrialUnlessGiven) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan replaces malloc: glibc's mallinfo2, which sizes the heap, reads 0 (and "
                  "the sanitized trial is 2-5 times slower than the one being sized)";
#endif
  const fs::path dir = fresh("sized");
  // Longer than a sizing's measurement (kSizingIterations), so extrapolated.
  auto r = run_in(dir, "sweep --conditions H0-GB,H1 --trials 1 --iterations 100000 --out s "
                       "--slurm");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("slurm: sizing H0-GB: "), std::string::npos) << r.err;
  // 60 000 iterations, or fewer when the 4 s measuring budget ran out first
  // (a loaded machine); never the whole 100 100.
  std::smatch measured;
  ASSERT_TRUE(std::regex_search(r.err, measured,
                                std::regex("slurm: sizing H1: (\\d+) iterations measured in")))
      << r.err;
  EXPECT_LE(std::stoi(measured[1]), kSizingIterations);
  const std::string script = slurp((dir / "s/slurm/trials.sbatch").string());
  std::smatch time, mem;
  ASSERT_TRUE(std::regex_search(script, time, std::regex("#SBATCH --time=0-00:(\\d\\d):00\n")))
      << script;
  ASSERT_TRUE(std::regex_search(script, mem, std::regex("#SBATCH --mem=(\\d+)M\n"))) << script;
  EXPECT_GE(std::stoi(time[1]), 6);  // 5 minutes of margin plus at least one of work
  EXPECT_GE(std::stoi(mem[1]), 192);
  EXPECT_EQ(std::stoi(mem[1]) % 64, 0);
  EXPECT_NE(script.find("# sized on "), std::string::npos) << script;

  // Only --mem given: the time is still measured, the memory is the one given.
  const fs::path dir2 = fresh("sized_mem");
  auto r2 = run_in(dir2, "sweep --conditions H1 --trials 1 --iterations 500 --out s --slurm "
                         "--mem 3G");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const std::string s2 = slurp((dir2 / "s/slurm/trials.sbatch").string());
  EXPECT_NE(s2.find("#SBATCH --mem=3G\n"), std::string::npos) << s2;
  EXPECT_NE(s2.find("#SBATCH --time=0-00:0"), std::string::npos) << s2;
}

TEST(SlurmSweep, ATaskRunsExactlyItsTrialAsTheLocalSweepDoes) {
  const fs::path dir = fresh("task");
  const std::string sweep = "sweep --conditions H1,H0-MB --trials 2 --iterations 600 "
                            "--seed-base 5 --measure-every 200 ";
  ASSERT_EQ(run_in(dir, sweep + "--out slurm --slurm --time 10 --mem 1G").exit_code, 0);
  auto t = run_in(dir, sweep + "--out slurm --task 3");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.err.find("task 3 on "), std::string::npos) << t.err;
  EXPECT_NE(t.err.find("H0-MB trial 1 (seed 6) into slurm/H0-MB/trial-01"), std::string::npos)
      << t.err;
  EXPECT_TRUE(fs::exists(dir / "slurm/H0-MB/trial-01/provenance.json"));
  EXPECT_FALSE(fs::exists(dir / "slurm/H1")) << "only task 3 ran";

  ASSERT_EQ(run_in(dir, sweep + "--out local --jobs 2").exit_code, 0);
  EXPECT_EQ(result_files(dir / "slurm/H0-MB/trial-01"), result_files(dir / "local/H0-MB/trial-01"));

  // Again: skipped. The other tasks, then the whole: equal to the local sweep.
  auto again = run_in(dir, sweep + "--out slurm --task 3");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("task 3: already finished"), std::string::npos) << again.err;
  for (int i : {0, 1, 2}) {
    ASSERT_EQ(run_in(dir, sweep + "--out slurm --task " + std::to_string(i)).exit_code, 0);
  }
  auto a = result_files(dir / "slurm"), b = result_files(dir / "local");
  EXPECT_EQ(a.size(), 4u * 7u) << "4 runs of 6 tables and config.json";
  EXPECT_EQ(a, b);
}

TEST(SlurmSweep, ResubmittingWritesOnlyTheUnfinishedTrials) {
  const fs::path dir = fresh("resubmit");
  const std::string sweep = "sweep --conditions H1,H0-MB --trials 2 --iterations 300 --out s ";
  ASSERT_EQ(run_in(dir, sweep + "--slurm --time 10 --mem 1G").exit_code, 0);
  ASSERT_EQ(run_in(dir, sweep + "--task 0").exit_code, 0);
  ASSERT_EQ(run_in(dir, sweep + "--task 2").exit_code, 0);
  auto r = run_in(dir, sweep + "--slurm --time 10 --mem 1G");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("slurm: 2 of 4 trials to run (array 1,3,"), std::string::npos) << r.err;
  const std::string script = slurp((dir / "s/slurm/trials.sbatch").string());
  EXPECT_NE(script.find("#SBATCH --array=1,3\n"), std::string::npos) << script;
  EXPECT_NE(script.find("# Tasks to run: 2 of 4 (the other 2 are finished).\n"),
            std::string::npos);
  auto m = nlohmann::json::parse(slurp((dir / "s/sweep.json").string()));
  EXPECT_EQ(m["runs"][0]["status"], "finished");
  EXPECT_EQ(m["runs"][1]["status"], "prepared");

  ASSERT_EQ(run_in(dir, sweep + "--task 1").exit_code, 0);
  ASSERT_EQ(run_in(dir, sweep + "--task 3").exit_code, 0);
  auto done = run_in(dir, sweep + "--slurm --time 10 --mem 1G");
  ASSERT_EQ(done.exit_code, 0) << done.err;
  EXPECT_FALSE(fs::exists(dir / "s/slurm/trials.sbatch")) << "no stale array left to submit";
  EXPECT_TRUE(fs::exists(dir / "s/slurm/report.sbatch"));
  EXPECT_NE(done.err.find("every trial is finished"), std::string::npos) << done.err;
}

// --slurm replaces its own scripts in DIR/slurm and removes trials.sbatch
// when no trial is left; a user's file of a script's name is neither: the
// command is refused, one error line, and the whole folder left as it was.
TEST(SlurmSweep, AScriptItDidNotWriteIsNeitherReplacedNorRemoved) {
  const fs::path dir = fresh("users_scripts");
  const std::string sweep = "sweep --conditions H0-MB --trials 1 --iterations 300 --out s ";
  ASSERT_EQ(run_in(dir, sweep + "--slurm --time 10 --mem 1G").exit_code, 0);
  ASSERT_TRUE(fs::exists(dir / "s/slurm/trials.sbatch"));
  // Its own scripts: replaced.
  ASSERT_EQ(run_in(dir, sweep + "--slurm --time 10 --mem 1G").exit_code, 0);

  std::ofstream(dir / "s/slurm/report.sbatch") << "#!/bin/bash\n# my own report job\n";
  auto before = tree_snapshot(dir);
  EXPECT_TRUE(refused(run_in(dir, sweep + "--slurm --time 10 --mem 1G"),
                      "report.sbatch' was not written by `tooluse sweep --slurm`"));
  EXPECT_EQ(tree_snapshot(dir), before);

  // Every trial finished: the trials' script would be removed.
  fs::remove(dir / "s/slurm/report.sbatch");
  ASSERT_EQ(run_in(dir, sweep + "--task 0").exit_code, 0);
  std::ofstream(dir / "s/slurm/trials.sbatch") << "#!/bin/bash\nmy array\n";
  before = tree_snapshot(dir);
  EXPECT_TRUE(refused(run_in(dir, sweep + "--slurm --time 10 --mem 1G"),
                      "trials.sbatch' was not written by `tooluse sweep --slurm`"));
  EXPECT_EQ(tree_snapshot(dir), before);
}

// More trials on a prepared cluster sweep: the array holds only the new
// ones, numbered in the grown plan; a task of the old, smaller plan is
// refused rather than run under another number.
TEST(SlurmSweep, MoreTrialsAddOnlyTheNewTasks) {
  const fs::path dir = fresh("grow");
  const std::string sweep = "sweep --conditions H1,H0-MB --iterations 300 --out s ";
  ASSERT_EQ(run_in(dir, sweep + "--trials 2 --slurm --time 10 --mem 1G").exit_code, 0);
  for (int i : {0, 1, 2, 3}) {
    ASSERT_EQ(run_in(dir, sweep + "--trials 2 --task " + std::to_string(i)).exit_code, 0);
  }
  const auto before = result_files(dir / "s");
  auto r = run_in(dir, sweep + "--trials 3 --slurm --time 10 --mem 1G");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("slurm: 2 of 6 trials to run (array 2,5,"), std::string::npos) << r.err;
  auto m = nlohmann::json::parse(slurp((dir / "s/sweep.json").string()));
  EXPECT_EQ(m["trials"], 3);
  ASSERT_EQ(m["runs"].size(), 6u);
  EXPECT_EQ(m["runs"][2]["folder"], "s/H1/trial-02");
  EXPECT_EQ(m["runs"][2]["status"], "prepared");
  EXPECT_EQ(m["runs"][3]["status"], "finished");
  auto old = run_in(dir, sweep + "--trials 2 --task 2");
  EXPECT_EQ(old.exit_code, 1);
  EXPECT_NE(old.err.find("holds a sweep of 3 trials per condition; --trials 2 would leave"),
            std::string::npos)
      << old.err;
  ASSERT_EQ(run_in(dir, sweep + "--trials 3 --task 5").exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(slurp((dir / "s/H0-MB/trial-02/config.json").string()))["seed"],
            2);
  auto after = result_files(dir / "s");
  for (const auto& [path, text] : before) EXPECT_EQ(after[path], text) << path;
}

// A stand-in sbatch in PATH: logs its arguments, prints ids 101, 102, ...
class FakeSbatch {
 public:
  explicit FakeSbatch(const fs::path& dir, const std::string& behaviour = "") : bin_(dir / "bin") {
    fs::create_directories(bin_);
    std::ofstream(bin_ / "sbatch")
        << "#!/bin/sh\n"
        << "echo \"$@\" >> " << (bin_ / "calls").string() << "\n"
        << "n=$(wc -l < " << (bin_ / "calls").string() << ")\n"
        << behaviour << "echo $((100 + n))\\;testcluster\n";
    fs::permissions(bin_ / "sbatch", fs::perms::owner_all);
    old_ = getenv("PATH");
    setenv("PATH", (bin_.string() + ":" + old_).c_str(), 1);
  }
  ~FakeSbatch() { setenv("PATH", old_.c_str(), 1); }
  std::string calls() const { return slurp((bin_ / "calls").string()); }

 private:
  fs::path bin_;
  std::string old_;
};

TEST(SlurmSweep, SubmitSubmitsTheArrayThenTheReportAfterIt) {
  const fs::path dir = fresh("submit");
  FakeSbatch sbatch(dir);
  auto r = run_in(dir, std::string(kDemo) + " --submit");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "trials 101\nreport 102\n");
  const fs::path scripts = fs::canonical(dir) / "sweeps/demo/slurm";
  EXPECT_EQ(sbatch.calls(), "--parsable " + (scripts / "trials.sbatch").string() + "\n" +
                                "--parsable --dependency=afterany:101 " +
                                (scripts / "report.sbatch").string() + "\n");
  auto m = nlohmann::json::parse(slurp((dir / "sweeps/demo/sweep.json").string()));
  EXPECT_EQ(m["slurm"]["jobs"]["trials"], "101");
  EXPECT_EQ(m["slurm"]["jobs"]["report"], "102");
  EXPECT_EQ(m["runs"][0]["status"], "submitted");
}

TEST(SlurmSweep, AFailingSbatchIsReportedWithItsMessage) {
  const fs::path dir = fresh("submit_fails");
  FakeSbatch sbatch(dir, "echo 'sbatch: error: invalid partition specified: short' >&2; exit 1\n");
  auto r = run_in(dir, std::string(kDemo) + " --submit");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("failed (exit 1): sbatch: error: invalid partition specified: short"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(SlurmSweep, AnSbatchThatPrintsNoIdIsNotTakenForAFailure) {
  const fs::path dir = fresh("submit_no_id");
  FakeSbatch sbatch(dir, "echo 'Submitted batch job 55'; exit 0\n");
  auto r = run_in(dir, std::string(kDemo) + " --submit");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("exited 0 but printed no job id ('Submitted batch job 55'); the job may "
                       "have been submitted: check squeue"),
            std::string::npos)
      << r.err;
}

TEST(SlurmSweep, NoSbatchInPathIsAClearError) {
  const fs::path dir = fresh("no_sbatch");
  const std::string old = getenv("PATH");
  setenv("PATH", "/nonexistent", 1);
  auto r = run_in(dir, std::string(kDemo) + " --submit");
  setenv("PATH", old.c_str(), 1);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("tooluse: error: 'sbatch' is not found in PATH"), std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(dir / "sweeps/demo/slurm/trials.sbatch")) << "scripts kept for by hand";
}

TEST(SlurmSweep, BadOptionsAreRefusedClearly) {
  const fs::path dir = fresh("bad");
  const std::string base = "sweep --conditions H1 --trials 1 --iterations 100 --out s ";
  struct Case {
    std::string args, message;
  } cases[] = {
      {"--slurm --time 2h", "tooluse: error: --time '2h': expected a Slurm time limit"},
      {"--slurm --mem 1.5G", "tooluse: error: --mem '1.5G': expected a size such as 500M or 2G"},
      {"--slurm --partition 'a b'", "tooluse: error: --partition 'a b': expected a partition"},
      {"--submit", "--submit requires --slurm"},
      {"--time 10", "--time requires --slurm"},
      {"--task 0", "tooluse: error: --task: 's/sweep.json' is not found; prepare the sweep first"},
      {"--task -1", "--task: a task is an index in 0..2147483647, got '-1'"},
      {"--task 0 --jobs 2", "--jobs excludes --task"},
  };
  std::vector<Case> cases_extra;
  for (const char* typo : {"--profile nope", "--engine nope", "--interest nope",
                           "--learning-rule nope", "--contact physical"}) {
    // Refused before anything is written, with or without sizing.
    cases_extra.push_back({std::string("--slurm --time 10 --mem 1G ") + typo, "tooluse: error: "});
    cases_extra.push_back({std::string("--slurm ") + typo, "tooluse: error: "});
  }
  for (const Case& c : cases_extra) {
    auto r = run_in(dir, base + c.args);
    EXPECT_EQ(r.exit_code, 1) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "s")) << c.args << ": nothing written";
  }
  for (const Case& c : cases) {
    auto r = run_in(dir, base + c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "s")) << c.args << ": nothing written";
  }
  ASSERT_EQ(run_in(dir, base + "--slurm --time 5 --mem 1G").exit_code, 0);
  auto range = run_in(dir, base + "--task 1");
  EXPECT_EQ(range.exit_code, 1);
  EXPECT_NE(range.err.find("--task 1: the sweep has 1 trials, numbered 0..0"), std::string::npos)
      << range.err;
  auto other = run_in(dir, "sweep --conditions H1 --trials 1 --iterations 200 --out s --slurm");
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_NE(other.err.find("holds a sweep made with other settings (iterations was 100, now 200)"),
            std::string::npos)
      << other.err;
  // More trials grow a sweep when it is prepared (MoreTrialsAddOnlyTheNewTasks), not by a task.
  auto task = run_in(dir, "sweep --conditions H1 --trials 2 --iterations 100 --out s --task 1");
  EXPECT_EQ(task.exit_code, 1);
  EXPECT_NE(task.err.find("holds a sweep made with other settings (trials was 1, now 2)"),
            std::string::npos)
      << task.err;
  for (const char* odd : {"my sweep", "sw%A", "it's"}) {
    auto r = run_in(dir, std::string("sweep --conditions H1 --iterations 100 --out \"") + odd +
                             "\" --slurm");
    EXPECT_EQ(r.exit_code, 1) << odd;
    EXPECT_NE(r.err.find("a path written into Slurm scripts cannot hold blanks"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / odd)) << odd;
  }
}

}  // namespace
}  // namespace tooluse::apps
