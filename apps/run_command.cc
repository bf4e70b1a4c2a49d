// `tooluse run`: one trial of a condition into a run folder
// (docs/run-outputs.md), deterministic and resumable.
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <iostream>

#include "apps/commands.h"
#include "apps/environment_options.h"
#include "apps/integer_validators.h"
#include "apps/rule_options.h"
#include "learning/agents/condition.h"
#include "learning/experiment/experiment.h"

namespace tooluse::apps {

namespace {

struct RunCommandOptions {
  EnvironmentOptions environment;
  learning::RunOptions run;
  std::string out;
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
class ProgressReport {
 public:
  ProgressReport() : tty_(isatty(STDERR_FILENO) != 0) {}
  void operator()(std::int64_t done, std::int64_t total, double seconds) {
    const double rate = seconds > 0 ? double(done - first_) / seconds : 0;
    const double left = rate > 0 ? double(total - done) / rate : 0;
    const bool end = done >= total;
    if (tty_) {
      std::fprintf(stderr, "\r%lld/%lld iterations  %.0f it/s  %.0f s left   ",
                   static_cast<long long>(done), static_cast<long long>(total), rate, left);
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
    std::fprintf(stderr, "%s tooluse run: %lld/%lld iterations, %.0f it/s, %.0f s left\n", stamp,
                 static_cast<long long>(done), static_cast<long long>(total), rate, left);
  }
  void set_first(std::int64_t f) { first_ = f; }

 private:
  bool tty_;
  double next_ = 0;
  std::int64_t first_ = 0;
};

void run(RunCommandOptions& o) {
  learning::TrialConfig& t = o.run.trial;
  t.profile = o.environment.profile;
  t.engine = o.environment.engine;
  t.contact = o.environment.contact;
  o.run.out = o.out;
  auto report = std::make_shared<ProgressReport>();
  o.run.progress = [report](std::int64_t d, std::int64_t n, double s) { (*report)(d, n, s); };
  const learning::RunResult r = learning::run_experiment(o.run);
  if (r.already_complete) {
    std::cerr << "tooluse run: '" << o.out << "' already holds the finished run; nothing to do\n";
  }
}

}  // namespace

void add_run_command(CLI::App& app) {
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
                "iteration (numpy.load reads it)");
  cmd->callback([o] { run(*o); });
}

}  // namespace tooluse::apps
