#include "learning/experiment/experiment.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/folder_lock.h"
#include "learning/experiment/checkpoint.h"
#include "learning/agents/condition.h"
#include "sim/profile.h"

namespace tooluse::learning {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  fs::path p = fs::path(::testing::TempDir()) / ("experiment_test_" + name);
  fs::remove_all(p);
  return p;
}

RunOptions options(const fs::path& out, const std::string& condition = "H1",
                   std::int64_t n = 3000) {
  RunOptions o;
  o.trial.condition = condition;
  o.trial.iterations = n;
  o.trial.seed = 42;
  o.trial.measure_every = 1000;
  o.checkpoint_every = 400;
  o.out = out;
  return o;
}

// Every file of the run but provenance.json (timings, host), by name.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename() == "provenance.json") continue;
    std::ifstream in(e.path(), std::ios::binary);
    m[e.path().filename().string()] = std::string((std::istreambuf_iterator<char>(in)), {});
  }
  return m;
}

std::string error_of(const RunOptions& o) {
  try {
    run_experiment(o);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Experiment, SameArgumentsSameFiles) {
  for (const char* c : {"H1", "H0-TR"}) {
    const fs::path a = fresh(std::string("det_a_") + c), b = fresh(std::string("det_b_") + c);
    RunOptions oa = options(a, c, 1500), ob = options(b, c, 1500);
    oa.log_samples = ob.log_samples = true;
    ob.checkpoint_every = 0;  // snapshots do not change the results
    run_experiment(oa);
    run_experiment(ob);
    const auto fa = contents(a);
    EXPECT_EQ(fa, contents(b));
    for (const char* f :
         {"config.json", "exploration.csv", "behaviours.csv", "interests.csv", "babbling.csv",
          "tool_choices.csv", "sphere_positions.csv", "samples.npy", "samples.columns.txt"}) {
      EXPECT_TRUE(fa.count(f)) << f;
    }
    EXPECT_TRUE(fs::exists(a / "provenance.json"));
    EXPECT_FALSE(fs::exists(Checkpoint::folder(a)));
    EXPECT_EQ(fa.at("exploration.csv").substr(0, 37), "iteration,space,cells,total,fraction\n");
  }
}

// The authors' conditions that equal ours give identical files but for the
// configuration, which names the condition; under the published rules and
// under the other rules of the profile.
TEST(Experiment, TheAuthorsConditionsThatEqualOursGiveIdenticalCsvFiles) {
  for (const char* ties : {"oldest", "rebuild"}) {
    for (const Condition& c : conditions()) {
      if (c.equals.empty()) continue;
      SCOPED_TRACE(c.name + " = " + c.equals + ", ties " + ties);
      const fs::path a = fresh("equal_a_" + c.name), b = fresh("equal_b_" + c.name);
      RunOptions oa = options(a, c.name, 4000), ob = options(b, c.equals, 4000);
      for (RunOptions* o : {&oa, &ob}) {
        o->trial.profile = "cogsci2016";
        o->trial.rules.neighbour_ties = ties;
        o->trial.rules.choice_ties = "first";
        o->log_samples = true;
      }
      run_experiment(oa);
      run_experiment(ob);
      auto fa = contents(a), fb = contents(b);
      ASSERT_EQ(fa.size(), fb.size());
      EXPECT_NE(fa.at("config.json"), fb.at("config.json"));
      fa.erase("config.json");
      fb.erase("config.json");
      EXPECT_EQ(fa, fb);
      EXPECT_GT(fa.at("sphere_positions.csv").size(), 0u);
    }
  }
}

// Under every rule: the `rebuild` ties and `all` learning rebuild the
// models' copies from the dataset log, and the choice ties draw nothing.
TEST(Experiment, StoppedAtRandomIterationsAndResumedGivesTheSameFiles) {
  std::mt19937 rng(7);
  for (const bool authors_rules : {false, true}) {
    auto with_rules = [&](RunOptions o) {
      if (authors_rules) {
        o.trial.condition = "H-RGB-GR-AMB";
        o.trial.profile = "cogsci2016";
        o.trial.rules.neighbour_ties = "rebuild";
        o.trial.rules.learning_rule = "all";
        o.trial.rules.choice_ties = "first";
        o.trial.rules.competence_floor = 0.0;
        o.trial.rules.motor_clip = "execution";
      }
      return o;
    };
    const fs::path ref = fresh("ref");
    run_experiment(with_rules(options(ref)));
    for (int k = 0; k < 3; ++k) {
      const fs::path dir = fresh("stop" + std::to_string(k));
      RunOptions o = with_rules(options(dir));
      o.stop_after = std::uniform_int_distribution<int>(1, 3099)(rng);
      run_experiment(o);  // returns as if killed: a log past the last snapshot
      o.stop_after = 0;
      o.resume = true;
      run_experiment(o);
      EXPECT_EQ(contents(dir), contents(ref)) << "stopped at " << o.stop_after;
    }
  }
}

// A scene that draws (iros2016: the distractors' walks) saves its stream in
// the snapshot: a run stopped anywhere resumes to the same files, the
// distractors' cells included; another seed walks them elsewhere.
TEST(Experiment, ASceneThatDrawsStopsAndResumesToTheSameFiles) {
  std::mt19937 rng(11);
  auto iros = [](RunOptions o) {
    o.trial.profile = "iros2016";
    o.trial.condition = "M-NN-LP-AMB";
    return o;
  };
  const fs::path ref = fresh("iros_ref");
  run_experiment(iros(options(ref)));
  const auto expected = contents(ref);
  EXPECT_NE(expected.at("exploration.csv").find(",cat,"), std::string::npos);
  for (int k = 0; k < 3; ++k) {
    const fs::path dir = fresh("iros_stop" + std::to_string(k));
    RunOptions o = iros(options(dir));
    o.stop_after = std::uniform_int_distribution<int>(1, 2999)(rng);
    run_experiment(o);
    o.stop_after = 0;
    o.resume = true;
    run_experiment(o);
    EXPECT_EQ(contents(dir), expected) << "stopped at " << o.stop_after;
  }
  const fs::path other = fresh("iros_other_seed");
  RunOptions o = iros(options(other));
  o.trial.seed = 43;
  run_experiment(o);
  EXPECT_NE(contents(other).at("exploration.csv"), expected.at("exploration.csv"));
}

// A user's condition file (a non-contiguous declared space, a module graph
// of its own) resumes to the same files too.
TEST(Experiment, AConditionFromAFileStopsAndResumesToTheSameFiles) {
  const fs::path dir = fresh("file_condition");
  fs::create_directories(dir);
  std::ofstream(dir / "arch.toml") << R"(description = "three modules, one gathered space"
[spaces]
hand_first = "1, 4"
[[module]]
name = "m1"
input = "motor"
output = "hand_first"
[[module]]
name = "m2"
input = "hand_first"
output = "stick1"
[[module]]
name = "m3"
input = "hand_first"
output = "stick2"
)";
  std::ofstream(dir / "Mine.toml") << "description = \"mine\"\narchitecture = \"arch.toml\"\n"
                                      "module_choice = \"epsilon-greedy\"\nepsilon = 0.3\n";
  const std::string condition = (dir / "Mine.toml").string();
  const fs::path ref = fresh("file_ref");
  run_experiment(options(ref, condition));
  const fs::path stopped = fresh("file_stopped");
  RunOptions o = options(stopped, condition);
  o.stop_after = 1777;
  run_experiment(o);
  o.stop_after = 0;
  o.resume = true;
  run_experiment(o);
  EXPECT_EQ(contents(stopped), contents(ref));
  const auto config = nlohmann::json::parse(contents(ref).at("config.json"));
  EXPECT_EQ(config["architecture"]["modules"][1]["input_columns"], "1, 4");
  EXPECT_EQ(config["module_epsilon"], 0.3);
  EXPECT_TRUE(config["tool_choice"].is_null());
  EXPECT_NE(contents(ref).at("babbling.csv").find(",m3\n"), std::string::npos);
}

// A choice among producers of a 6-D space (stick 1): samples.npy gives the
// choice point all its columns (the study's is 2-D).
TEST(Experiment, SamplesOfAWideChoiceSpace) {
  const std::string condition =
      std::string(TOOLUSE_SOURCE_DIR) + "/tests/data/conditions/wide-choice/Wide.toml";
  const fs::path out = fresh("wide_choice_run");
  RunOptions o = options(out, condition, 800);
  o.log_samples = true;
  run_experiment(o);
  const std::string npy = contents(out).at("samples.npy");
  EXPECT_NE(npy.find("'shape': (900, " + std::to_string(4 + 12 + 25 + 25 + 6) + ")"),
            std::string::npos);
  const std::string columns = contents(out).at("samples.columns.txt");
  EXPECT_EQ(std::count(columns.begin(), columns.end(), '\n'), 4 + 12 + 25 + 25 + 6);
  EXPECT_NE(columns.find("\ng24\ntool_goal_1\ntool_goal_2\ntool_goal_3\ntool_goal_4\n"
                         "tool_goal_5\ntool_goal_6\n"),
            std::string::npos)
      << columns;
  const std::string choices = contents(out).at("tool_choices.csv");
  EXPECT_EQ(choices.substr(0, choices.find('\n')),
            "iteration,tool,goal_1,goal_2,goal_3,goal_4,goal_5,goal_6");
  EXPECT_NE(choices.find(",hand,"), std::string::npos);   // module b: its input, hand
  EXPECT_NE(choices.find(",motor,"), std::string::npos);  // module c
}

TEST(Experiment, SigkillAtARandomMomentThenResume) {
  const fs::path ref = fresh("kill_ref");
  run_experiment(options(ref, "H1", 6000));
  const fs::path dir = fresh("kill");
  std::mt19937 rng(std::random_device{}());
  const int delay_us = std::uniform_int_distribution<int>(20000, 250000)(rng);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      run_experiment(options(dir, "H1", 6000));
    } catch (...) {
      _exit(2);
    }
    _exit(0);
  }
  usleep(delay_us);
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  RunOptions o = options(dir, "H1", 6000);
  o.resume = true;
  run_experiment(o);
  EXPECT_EQ(contents(dir), contents(ref)) << "killed after " << delay_us << " us";
}

TEST(Experiment, AFolderInUseByAnotherRunIsRefusedAndLeftAlone) {
  const fs::path dir = fresh("in_use");
  RunOptions o = options(dir, "H1", 1000);
  o.stop_after = 500;
  run_experiment(o);
  std::map<std::string, std::string> before;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) before[e.path().string()] = std::to_string(fs::file_size(e.path()));
  }
  {
    const core::FolderLock other(dir);  // as a second process resuming it would hold it
    o.stop_after = 0;
    o.resume = true;
    EXPECT_NE(error_of(o).find("is in use by another tooluse process"), std::string::npos);
  }
  std::map<std::string, std::string> after;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) after[e.path().string()] = std::to_string(fs::file_size(e.path()));
  }
  EXPECT_EQ(before, after) << "nothing touched";
  EXPECT_FALSE(run_experiment(o).already_complete);  // free again: it resumes and finishes
  EXPECT_TRUE(run_finished(dir));
}

TEST(Experiment, BadInput) {
  EXPECT_NE(error_of(options(fresh("bad1"), "H7")).find("known: H0-MB"), std::string::npos);
  const fs::path bad2 = fresh("bad2");
  EXPECT_NE(error_of(options(bad2, "H1", 0)).find("--iterations must be positive"),
            std::string::npos);
  EXPECT_NE(error_of(options(fresh("bad3"), "H1", -3)).find("positive"), std::string::npos);
  EXPECT_FALSE(fs::exists(bad2));  // nothing written on bad arguments
  EXPECT_NE(error_of(options("/proc/self/no/such")).find("cannot create output folder"),
            std::string::npos);
  // A non-empty folder without --resume.
  const fs::path full = fresh("full");
  fs::create_directories(full);
  std::ofstream(full / "notes.txt") << "mine";
  EXPECT_NE(error_of(options(full)).find("is not empty"), std::string::npos);
  // Resume with other arguments.
  const fs::path dir = fresh("mismatch");
  RunOptions o = options(dir, "H1", 1000);
  o.stop_after = 700;
  run_experiment(o);
  RunOptions other = options(dir, "H1", 1000);
  other.trial.seed = 43;
  other.resume = true;
  EXPECT_NE(error_of(other).find("differs from these arguments: seed: was 42, now 43"),
            std::string::npos)
      << error_of(other);
  // A folder of an earlier tooluse, whose config.json lacks a key added
  // since, is named as such.
  const fs::path older = fresh("older_schema");
  RunOptions first = options(older, "H1", 1000);
  first.stop_after = 700;
  run_experiment(first);
  nlohmann::json config = nlohmann::json::parse(std::ifstream(older / "config.json"));
  const std::string dropped = config.begin().key();
  config.erase(dropped);
  std::ofstream(older / "config.json") << config.dump(2);
  first.stop_after = 0;
  first.resume = true;
  const std::string message = error_of(first);
  EXPECT_NE(message.find(dropped + ": absent, now "), std::string::npos) << message;
  EXPECT_NE(message.find("started by an earlier tooluse"), std::string::npos) << message;
  // A truncated snapshot is refused, never silently reused.
  const fs::path state = Checkpoint::folder(dir) / "state.bin";
  ASSERT_TRUE(fs::exists(state));
  fs::resize_file(state, fs::file_size(state) - 5);
  o.stop_after = 0;
  o.resume = true;
  EXPECT_NE(error_of(o).find("truncated"), std::string::npos);
  // A corrupt byte too.
  const fs::path dir2 = fresh("corrupt");
  RunOptions o2 = options(dir2, "H1", 1000);
  o2.stop_after = 500;
  run_experiment(o2);
  {
    std::fstream f(Checkpoint::folder(dir2) / "state.bin",
                   std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(60);
    f.put('\x7f');
  }
  o2.stop_after = 0;
  o2.resume = true;
  EXPECT_NE(error_of(o2).find("corrupt"), std::string::npos);
}

// A profile edited between a run and its resume: config.json names the
// profile only, so the snapshot records its values and refuses other ones,
// naming the keys; the run resumes once the file says the same again
// (spelling and comments aside). A finished run records a fingerprint, so a
// sweep resumed after an edit does not mix two profiles under one name.
// A sweep made by an earlier tooluse, grown or re-run by this one: a
// finished run whose config.json lacks only the keys added since, all at
// what that version did, is final and skipped; one this version would run
// with a knob the earlier one had not is refused, saying so.
TEST(Experiment, AFinishedRunOfAnEarlierToolUseIsFinal) {
  // A built-in's run, then a user file's, as an earlier tooluse recorded them.
  auto strip = [](const fs::path& dir, std::vector<const char*> added) {
    nlohmann::json config = nlohmann::json::parse(std::ifstream(dir / "config.json"));
    for (const char* key : added) {
      EXPECT_TRUE(config.contains(key)) << key;
      config.erase(key);
    }
    std::ofstream(dir / "config.json") << config.dump(2) << "\n";
  };
  const std::vector<const char*> added = {
      "condition_fingerprint", "profile_values", "rule_options", "condition_learning",
      "exploration_noise", "deviation_neighbours", "local_interest_neighbours", "sagg_riac",
      "exploration_grids"};
  const fs::path builtin = fresh("earlier_builtin");
  run_experiment(options(builtin, "H1", 500));
  std::vector<const char*> builtin_added = added;
  for (const char* key : {"architecture", "goals", "module_epsilon", "choice_epsilon"}) {
    builtin_added.push_back(key);  // recorded for user files only, then
  }
  strip(builtin, builtin_added);
  const auto builtin_before = contents(builtin);
  RunOptions again = options(builtin, "H1", 500);
  again.resume = true;
  EXPECT_TRUE(run_experiment(again).already_complete);
  EXPECT_EQ(contents(builtin), builtin_before);  // config.json included

  const fs::path mine = fresh("earlier_file_condition") / "mine.toml";
  fs::create_directories(mine.parent_path());
  const std::string text = "description = \"mine\"\narchitecture = \"" + sim::assets_dir() +
                           "/architectures/hierarchy.toml\"\nmodule_choice = \"epsilon-prop\"\n";
  std::ofstream(mine) << text;
  const fs::path dir = mine.parent_path() / "run";
  run_experiment(options(dir, mine.string(), 500));
  strip(dir, added);
  const auto before = contents(dir);
  RunOptions same = options(dir, mine.string(), 500);
  same.resume = true;
  EXPECT_TRUE(run_experiment(same).already_complete);
  // The file now sets a knob the earlier version did not have.
  std::ofstream(mine) << text << "[learning]\nexploration_noise = 0.05\n";
  const std::string e = error_of(same);
  EXPECT_NE(e.find("finished by an earlier tooluse"), std::string::npos) << e;
  EXPECT_NE(e.find("condition_learning: absent, now {\"exploration_noise\":0.05}"),
            std::string::npos)
      << e;
  EXPECT_EQ(contents(dir), before);
}

TEST(Experiment, AProfileEditedBetweenARunAndItsResumeIsRefused) {
  const fs::path home = fresh("edited_profile");
  fs::create_directories(home);
  std::ifstream in(fs::path(sim::assets_dir()) / "profiles" / "paper.toml");
  const std::string original((std::istreambuf_iterator<char>(in)), {});
  ASSERT_NE(original.find("\ntau = 1.0\n"), std::string::npos);
  const fs::path profile = home / "mine.toml";
  auto write_profile = [&](const std::string& text) { std::ofstream(profile) << text; };
  write_profile(original);
  auto with_profile = [&](const fs::path& out) {
    RunOptions o = options(out, "H1", 1000);
    o.trial.profile = profile.string();
    return o;
  };
  const fs::path ref = home / "ref";
  run_experiment(with_profile(ref));

  const fs::path dir = home / "run";
  RunOptions o = with_profile(dir);
  o.stop_after = 700;
  run_experiment(o);
  const fs::path state = Checkpoint::folder(dir) / "state.bin";
  const auto before = fs::last_write_time(state);
  std::string edited = original;
  edited.replace(edited.find("\ntau = 1.0\n"), 11, "\ntau = 0.9\n");
  write_profile(edited);
  o.stop_after = 0;
  o.resume = true;
  const std::string e = error_of(o);
  EXPECT_NE(e.find("environment.dmp.tau: was 1, now 0.9"), std::string::npos) << e;
  EXPECT_NE(e.find(profile.string()), std::string::npos) << e;
  EXPECT_TRUE(fs::exists(state));  // nothing lost
  EXPECT_EQ(fs::last_write_time(state), before);

  // The same values, spelt otherwise, resume to the uninterrupted files.
  std::string respelt = original;
  respelt.replace(respelt.find("\ntau = 1.0\n"), 11, "\ntau = 1   # respelt\n");
  write_profile(respelt);
  run_experiment(o);
  EXPECT_EQ(contents(dir), contents(ref));

  // Finished, then edited: refused, the files left as they were.
  write_profile(edited);
  const std::string finished = error_of(o);
  EXPECT_NE(finished.find("finished with other values of the profile 'mine'"), std::string::npos)
      << finished;
  EXPECT_EQ(contents(dir), contents(ref));
  write_profile(original);
  EXPECT_TRUE(run_experiment(o).already_complete);
}

// A snapshot of format 1 (which named the profile only) is refused by name.
TEST(Experiment, AFormatOneSnapshotIsRefusedByName) {
  const fs::path dir = fresh("format1");
  RunOptions o = options(dir, "H1", 1000);
  o.stop_after = 500;
  run_experiment(o);
  {
    std::fstream f(Checkpoint::folder(dir) / "state.bin",
                   std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(0);
    f.write("tooluse-checkpoint-1", 21);
  }
  o.stop_after = 0;
  o.resume = true;
  EXPECT_NE(error_of(o).find("checkpoint format 1"), std::string::npos) << error_of(o);
}

// Rewrites the format-3 snapshot in `dir` as format 2 wrote it: the same
// layout (magic, payload size, configuration, profile values, log length,
// log hash, state, checksum), the log hashed byte by byte with fnv1a().
// With `keep_hash`, the format-3 hash stays: a format-2 reader must refuse it.
void rewrite_as_format_two(const fs::path& dir, bool keep_hash = false) {
  const fs::path state = Checkpoint::folder(dir) / "state.bin";
  std::string file = contents(Checkpoint::folder(dir)).at("state.bin");
  const std::size_t head = 21 + 8;
  ASSERT_EQ(file.compare(0, 21, std::string("tooluse-checkpoint-3\0", 21)), 0);
  std::size_t at = head;
  for (int text = 0; text < 2; ++text) {  // configuration, profile values
    std::uint64_t size = 0;
    std::memcpy(&size, file.data() + at, sizeof size);
    at += sizeof size + size;
  }
  std::uint64_t log_bytes = 0;
  std::memcpy(&log_bytes, file.data() + at, sizeof log_bytes);
  const std::string log = contents(Checkpoint::folder(dir)).at("datasets.log");
  ASSERT_GE(log.size(), log_bytes);
  if (!keep_hash) {
    const std::uint64_t old_hash = fnv1a(log.data(), log_bytes);  // byte by byte: one call
    std::memcpy(file.data() + at + sizeof log_bytes, &old_hash, sizeof old_hash);
  }
  file.replace(0, 21, std::string("tooluse-checkpoint-2\0", 21));
  const std::uint64_t sum = fnv1a(file.data() + head, file.size() - head - 8);
  std::memcpy(file.data() + file.size() - 8, &sum, sizeof sum);
  std::ofstream(state, std::ios::binary | std::ios::trunc) << file;
}

// A snapshot of format 2 (the log hashed byte by byte, before 2026-12-22)
// resumes to the uninterrupted files, and the run goes on in format 3.
TEST(Experiment, AFormatTwoSnapshotResumesToTheSameFiles) {
  const fs::path ref = fresh("format2_ref"), dir = fresh("format2");
  run_experiment(options(ref, "H1", 1000));
  RunOptions o = options(dir, "H1", 1000);
  o.stop_after = 500;
  run_experiment(o);
  rewrite_as_format_two(dir);
  o.resume = true;
  auto magic = [&] { return contents(Checkpoint::folder(dir)).at("state.bin").substr(0, 20); };
  o.stop_after = 700;  // stopped before the next snapshot: still the format-2 one
  run_experiment(o);
  EXPECT_EQ(magic(), "tooluse-checkpoint-2");
  o.stop_after = 900;  // a snapshot at 800, written in format 3
  run_experiment(o);
  EXPECT_EQ(magic(), "tooluse-checkpoint-3");
  o.stop_after = 0;
  run_experiment(o);
  EXPECT_EQ(contents(dir), contents(ref));

  // Its log is checked with format 2's hash: a format-3 hash under a
  // format-2 magic does not match, and nothing is changed.
  const fs::path bad = fresh("format2_bad");
  RunOptions b = options(bad, "H1", 1000);
  b.stop_after = 500;
  run_experiment(b);
  rewrite_as_format_two(bad, /*keep_hash=*/true);
  const auto before = contents(Checkpoint::folder(bad));
  b.stop_after = 0;
  b.resume = true;
  EXPECT_NE(error_of(b).find("does not match the snapshot (hash)"), std::string::npos)
      << error_of(b);
  EXPECT_EQ(contents(Checkpoint::folder(bad)), before);
}

}  // namespace
}  // namespace tooluse::learning

namespace tooluse::learning {
namespace {

// A record with empty vectors (a bootstrap iteration: no goal, no choice
// point) round-trips; the sanitizer build caught a memcpy from the null
// data() of an empty vector here (docs/reliability.md).
TEST(Checkpoint, RecordsWithEmptyVectorsRoundTrip) {
  IterationRecord r;
  r.bootstrap = true;
  r.iteration = 7;
  r.production.motor = {0.5, -0.25};
  r.sensory = {1.0};
  std::string bytes;
  encode_record(r, bytes);
  const char* at = bytes.data();
  IterationRecord back;
  ASSERT_TRUE(decode_record(at, bytes.data() + bytes.size(), back));
  EXPECT_EQ(at, bytes.data() + bytes.size());
  EXPECT_EQ(back.iteration, 7);
  EXPECT_TRUE(back.production.goal.empty());
  EXPECT_TRUE(back.production.choice_point.empty());
  EXPECT_EQ(back.production.motor, r.production.motor);
  EXPECT_FALSE(decode_record(at, bytes.data() + bytes.size(), back));  // a clean end
  const char* cut = bytes.data();
  EXPECT_THROW(decode_record(cut, bytes.data() + bytes.size() - 1, back), core::InputError);
}

// The log's hash reads words, then the bytes left, and any one changed
// byte, in a word or in the bytes left, changes it.
TEST(Checkpoint, EveryByteOfTheLogCountsInItsHash) {
  std::string bytes(203, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 37 + 11);
  const std::uint64_t h = log_hash(bytes.data(), bytes.size(), kLogHashStart);
  EXPECT_EQ(h, log_hash(bytes.data(), bytes.size(), kLogHashStart));
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    for (unsigned bit = 0; bit < 8; ++bit) {
      std::string changed = bytes;
      changed[i] = static_cast<char>(changed[i] ^ (1u << bit));
      EXPECT_NE(log_hash(changed.data(), changed.size(), kLogHashStart), h)
          << "byte " << i << " bit " << bit;
    }
  }
  // A word is not the bytes of another order: swapped words differ.
  std::string swapped = bytes;
  std::swap_ranges(swapped.begin(), swapped.begin() + 8, swapped.begin() + 8);
  EXPECT_NE(log_hash(swapped.data(), swapped.size(), kLogHashStart), h);
}

}  // namespace
}  // namespace tooluse::learning
