// `tooluse run`: one trial of a condition into a run folder
// (docs/run-outputs.md), deterministic and resumable.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/environment_options.h"
#include "apps/evaluation_options.h"
#include "apps/integer_validators.h"
#include "apps/interrupt_notice.h"
#include "apps/rule_options.h"
#include "apps/shell_words.h"
#include "apps/time_left_estimate.h"
#include "learning/agents/condition.h"
#include "learning/experiment/experiment.h"

namespace tooluse::apps {

namespace {

struct RunCommandOptions {
  EnvironmentOptions environment;
  learning::RunOptions run;
  std::string out;
  EvaluationTexts evaluation;
};

std::string condition_help() {
  std::string s = "a built-in condition or a path to a condition file (docs/experiments.md):";
  try {
    for (const auto& c : learning::conditions()) {
      s += "\n  " + c.name + ": " + c.description;
      if (!c.equals.empty()) s += " (= " + c.equals + ")";
    }
  } catch (const std::exception& e) {
    // Help must not fail: a run names the problem again.
    s += "\n  (the built-in conditions cannot be read: " + std::string(e.what()) + ")";
  }
  return s;
}

// A terminal gets one line rewritten in place; a log file gets a
// timestamped line every ~10 seconds.
//
// The rate and the time left are of this process's own iterations: the
// first report (the first 256 iterations stepped here, after a resume the
// iterations restored first) is where they start, so until a second one
// there is no rate. The time left comes from how the cost per iteration
// grows (apps/time_left_estimate.h): "unknown" until it can be told.
class ProgressReport {
 public:
  ProgressReport() : tty_(isatty(STDERR_FILENO) != 0) {}
  void operator()(std::int64_t done, std::int64_t total, double seconds) {
    if (reports_++ == 0) {
      first_done_ = done;
      first_seconds_ = seconds;
    } else {
      estimate_.add(last_done_, done, seconds - last_seconds_);
    }
    last_done_ = done;
    last_seconds_ = seconds;
    const bool end = done >= total;
    char rate[32] = "- it/s";
    if (done > first_done_ && seconds > first_seconds_) {
      std::snprintf(rate, sizeof rate, "%.0f it/s",
                    double(done - first_done_) / (seconds - first_seconds_));
    }
    char left[32] = "time left unknown";
    const std::optional<double> to_go = end ? 0.0 : estimate_.seconds(done, total);
    if (to_go) std::snprintf(left, sizeof left, "%.0f s left", *to_go);
    if (tty_) {
      std::fprintf(stderr, "\r%lld/%lld iterations  %s  %s   ", static_cast<long long>(done),
                   static_cast<long long>(total), rate, left);
      if (end) std::fprintf(stderr, "\n");
      return;
    }
    if (!end && seconds < next_) return;
    next_ = seconds + 10;
    char stamp[32];
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    localtime_r(&t, &tm);
    std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S", &tm);
    std::fprintf(stderr, "%s tooluse run: %lld/%lld iterations, %s, %s\n", stamp,
                 static_cast<long long>(done), static_cast<long long>(total), rate, left);
  }

 private:
  bool tty_;
  double next_ = 0;
  std::int64_t reports_ = 0;
  std::int64_t first_done_ = 0, last_done_ = 0;
  double first_seconds_ = 0, last_seconds_ = 0;
  TimeLeftEstimate estimate_;
};

// The command that resumes this run: its own arguments, and --resume.
std::string resume_command(const std::vector<std::string>& arguments) {
  std::vector<std::string> words(arguments.begin() + (arguments.empty() ? 0 : 1), arguments.end());
  const bool resumes = std::any_of(words.begin(), words.end(), [](const std::string& w) {
    return w == "--resume" || w.starts_with("--resume=");
  });
  if (!resumes) words.push_back("--resume");
  return "tooluse run " + shell_join(words);
}

void run(RunCommandOptions& o, const std::vector<std::string>& arguments) {
  announce_resume_on_signal("tooluse run", resume_command(arguments));
  learning::TrialConfig& t = o.run.trial;
  t.profile = o.environment.profile;
  t.engine = o.environment.engine;
  t.contact = o.environment.contact;
  o.run.out = o.out;
  o.run.evaluation = evaluation_plan(o.evaluation, "--evaluate-at");
  auto report = std::make_shared<ProgressReport>();
  o.run.progress = [report](std::int64_t d, std::int64_t n, double s) { (*report)(d, n, s); };
  const learning::RunResult r = learning::run_experiment(o.run);
  if (r.already_complete) {
    std::cerr << "tooluse run: '" << o.out << "' already holds the finished run; "
              << (r.evaluated_after ? "it was evaluated after the fact (competence.csv)\n"
                                    : "nothing to do\n");
  }
}

}  // namespace

void add_run_command(CLI::App& app, const std::vector<std::string>& arguments) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run one trial of a condition into a run folder");
  cmd->footer(
      "One trial: 100 bootstrap iterations of motor babbling, then N; its tables go to --out\n"
      "(docs/run-outputs.md). Deterministic: the same arguments give the same config.json\n"
      "and CSV files. Resumable: --resume continues a killed run from its last snapshot and\n"
      "ends with the same files.");
  o->environment.add_to(*cmd);
  cmd->add_option("--condition", o->run.trial.condition, condition_help())->required();
  cmd->add_option("--iterations", o->run.trial.iterations, "N, iterations after the bootstrap")
      ->required();
  cmd->add_option("--seed", o->run.trial.seed, "seed of the trial's random generator")
      ->required()
      ->check(seed_validator());
  cmd->add_option("--out", o->out, "run folder: new or empty (or the run's own with --resume)")
      ->required();
  add_rule_options(*cmd, o->run.trial.rules);
  cmd->add_option("--measure-every", o->run.trial.measure_every,
                  "iterations between exploration rows")
      ->capture_default_str();
  cmd->add_option("--checkpoint-every", o->run.checkpoint_every,
                  "iterations between resume snapshots (0: none)")
      ->capture_default_str();
  cmd->add_flag("--resume", o->run.resume, "continue the run in --out from its last snapshot");
  cmd->add_flag("--log-samples", o->run.log_samples,
                "also write samples.npy: motor, sensory, babbling module, goal, tool per "
                "iteration (numpy.load reads it), and samples.columns.txt, its column names");
  add_evaluation_options(*cmd, o->evaluation, "--evaluate-at");
  cmd->callback([o, &arguments] { run(*o, arguments); });
}

}  // namespace tooluse::apps
