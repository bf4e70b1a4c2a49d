// `tooluse sweep`: many trials of many conditions, in parallel, into one
// folder; re-running the same command skips finished trials and resumes
// unfinished ones.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>

#include "apps/rule_options.h"
#include "apps/commands.h"
#include "apps/environment_options.h"
#include "apps/integer_validators.h"
#include "apps/interrupt_notice.h"
#include "apps/slurm_sweep.h"
#include "apps/sweep_plan.h"
#include "apps/time_left_estimate.h"
#include "core/atomic_file.h"
#include "core/folder_lock.h"
#include "core/error.h"
#include "core/host.h"
#include "learning/agents/condition.h"
#include "learning/experiment/experiment.h"

namespace tooluse::apps {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct SweepCommandOptions {
  EnvironmentOptions environment;
  SweepSettings settings;
  int jobs = 0;  // 0: all cores (--jobs auto, the default)
  bool slurm = false;
  SlurmOptions cluster;
  int task = -1;  // >= 0: run only this trial of the plan (a cluster task)
};

enum class TrialStatus { pending, running, finished, skipped, failed };

struct TrialState {
  std::atomic<std::int64_t> done{0};     // iterations completed (bootstrap included)
  std::atomic<std::int64_t> stepped{0};  // of those, stepped by this process (after a resume)
  std::atomic<TrialStatus> status{TrialStatus::pending};
  std::string error;
  double seconds = 0;
  double rate = 0;
};

const char* status_name(TrialStatus s) {
  switch (s) {
    case TrialStatus::pending: return "pending";
    case TrialStatus::running: return "running";
    case TrialStatus::finished: return "finished";
    case TrialStatus::skipped: return "skipped (already finished)";
    default: return "failed";
  }
}

// Overall progress: a line rewritten in place on a terminal, a timestamped
// line every 15 s otherwise, and one line per trial that ends.
class SweepProgress {
 public:
  SweepProgress(std::int64_t total) : total_(total), tty_(isatty(STDERR_FILENO) != 0) {}

  // `done`: iterations of all trials, finished ones included; `fresh`: those
  // stepped by this process (the rate: not those a resumed trial restored);
  // `left`: the seconds still to go, if they can be told.
  void tick(std::int64_t done, std::int64_t fresh, std::optional<double> left, int ended,
            int trials, int failed, bool force = false) {
    std::lock_guard lock(mutex_);
    const double t = std::chrono::duration<double>(Clock::now() - start_).count();
    if (!force && !tty_ && t < next_) return;
    next_ = t + 15;
    char rate[32] = "- it/s";
    if (fresh > 0 && t > 0) std::snprintf(rate, sizeof rate, "%.0f it/s", double(fresh) / t);
    const std::string to_go = left ? duration(*left) + " left" : "time left unknown";
    char line[256];
    std::snprintf(line, sizeof line,
                  "sweep: %d/%d trials ended (%d failed), %lld/%lld iterations, %s, %s", ended,
                  trials, failed, static_cast<long long>(done), static_cast<long long>(total_),
                  rate, to_go.c_str());
    if (tty_) {
      std::fprintf(stderr, "\r%s   ", line);
    } else {
      std::fprintf(stderr, "%s %s\n", core::local_clock().c_str(), line);
    }
  }
  void note(const std::string& text) {
    std::lock_guard lock(mutex_);
    if (tty_) std::fprintf(stderr, "\r\033[K");
    std::fprintf(stderr, "%s%s\n", tty_ ? "" : (core::local_clock() + " ").c_str(), text.c_str());
  }
  void finish() {
    if (tty_) std::fprintf(stderr, "\n");
  }
  static std::string duration(double s) {
    char b[32];
    if (s >= 3600) {
      std::snprintf(b, sizeof b, "%dh%02dm", int(s / 3600), int(s / 60) % 60);
    } else if (s >= 60) {
      std::snprintf(b, sizeof b, "%dm%02ds", int(s / 60), int(s) % 60);
    } else {
      std::snprintf(b, sizeof b, "%.1fs", s);
    }
    return b;
  }

 private:
  std::mutex mutex_;
  std::int64_t total_;
  bool tty_;
  Clock::time_point start_ = Clock::now();
  double next_ = 0;
};

void write_manifest(const SweepCommandOptions& o, const std::vector<PlannedTrial>& plan,
                    const std::vector<std::unique_ptr<TrialState>>& states,
                    const std::string& started, const std::string& finished, double wall) {
  nlohmann::json m = manifest_head(o.settings, sweep_command_line(o.settings));
  m["jobs"] = o.jobs;
  m["started"] = started;
  if (!finished.empty()) {
    m["finished"] = finished;
    m["wall_seconds"] = wall;
  }
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t i = 0; i < plan.size(); ++i) {
    nlohmann::json r = {{"condition", plan[i].condition},
                        {"trial", plan[i].trial},
                        {"seed", plan[i].seed},
                        {"folder", plan[i].folder.string()},
                        {"status", status_name(states[i]->status.load())}};
    if (states[i]->status.load() == TrialStatus::failed) r["error"] = states[i]->error;
    if (states[i]->status.load() == TrialStatus::finished) {
      r["seconds"] = states[i]->seconds;
      r["iterations_per_second"] = states[i]->rate;
    }
    runs.push_back(r);
  }
  m["runs"] = runs;
  core::write_file_atomically(o.settings.out / kManifestName, m.dump(2) + "\n");
}

// One trial of a prepared sweep, as one task of a job array runs it: the
// same plan, folders, seeds and resume rules as the local sweep. It does not
// touch the manifest (tasks run at once); the run folder says how it went.
void run_task(SweepCommandOptions& o) {
  SweepSettings& s = o.settings;
  if (!fs::exists(s.out / kManifestName)) {
    throw core::InputError("--task: '" + (s.out / kManifestName).string() +
                           "' is not found; prepare the sweep first (tooluse sweep ... --slurm)");
  }
  const std::vector<PlannedTrial> plan = plan_sweep(s, SweepGrowth::refused);
  if (o.task >= static_cast<int>(plan.size())) {
    throw core::InputError("--task " + std::to_string(o.task) + ": the sweep has " +
                           std::to_string(plan.size()) + " trials, numbered 0.." +
                           std::to_string(plan.size() - 1));
  }
  // A task is resumed by preparing the sweep again: the unfinished trials
  // are submitted again, and resume from their snapshots.
  announce_resume_on_signal("sweep", sweep_command_line(s) +
                                         " --slurm (with the --partition, --time and --mem it "
                                         "was prepared with)");
  const PlannedTrial& t = plan[static_cast<std::size_t>(o.task)];
  check_trial_folder(t);
  std::cerr << core::local_clock() << " sweep: task " << o.task << " on " << core::host_name()
            << ": " << t.condition << " trial " << t.trial << " (seed " << t.seed << ") into "
            << t.folder.string() << "\n";
  const learning::RunResult r = learning::run_experiment(run_options(s, t));
  if (r.already_complete) {
    std::cerr << core::local_clock() << " sweep: task " << o.task << ": already finished\n";
    return;
  }
  std::cerr << core::local_clock() << " sweep: task " << o.task << " finished in "
            << SweepProgress::duration(r.seconds) << " ("
            << static_cast<long long>(r.iterations_per_second) << " it/s)";
  if (r.resumed_from > 0) std::cerr << ", resumed from iteration " << r.resumed_from;
  std::cerr << "\n";
}

void run_sweep(SweepCommandOptions& o) {
  SweepSettings& s = o.settings;
  s.profile = o.environment.profile;
  s.engine = o.environment.engine;
  s.contact = o.environment.contact;
  if (o.task >= 0) return run_task(o);
  if (o.slurm) return prepare_slurm_sweep(s, o.cluster, std::cout, std::cerr);
  const std::vector<PlannedTrial> plan = plan_sweep(s);  // validates, checks an old manifest
  for (const PlannedTrial& t : plan) check_trial_folder(t);  // before anything is written
  announce_resume_on_signal("sweep", sweep_command_line(s));
  if (o.jobs == 0) o.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  std::vector<std::unique_ptr<TrialState>> states;
  for (std::size_t i = 0; i < plan.size(); ++i) states.push_back(std::make_unique<TrialState>());
  std::int64_t all_iterations = 0;
  for (const PlannedTrial& t : plan) all_iterations += t.total;
  SweepProgress progress(all_iterations);
  const std::string started = core::utc_now_iso();
  const auto t0 = Clock::now();
  std::mutex manifest_mutex;
  std::error_code ec;
  fs::create_directories(s.out, ec);
  if (ec) throw core::InputError("cannot create '" + s.out.string() + "': " + ec.message());
  // One local sweep at a time on a folder: a second would run the trials the
  // first has not started yet, fail on the one it runs, and both would
  // rewrite the manifest. (Cluster tasks do not take it: they run at once,
  // each trial under its own folder's lock, and leave the manifest alone.)
  core::FolderLock lock(s.out, "a sweep into this folder already running?");
  struct RemoveLockAtEnd {
    core::FolderLock& lock;
    ~RemoveLockAtEnd() { lock.remove(); }
  } remove_lock_at_end{lock};
  write_manifest(o, plan, states, started, "", 0);

  std::atomic<std::size_t> next{0};
  std::atomic<int> ended{0}, failed{0};
  const int workers = std::min<int>(o.jobs, static_cast<int>(plan.size()));
  // How a trial's cost grows, from every trial's progress reports
  // (apps/time_left_estimate.h): the time left is the work left of the
  // unfinished trials (a pending one from its start: the cost of one that
  // was resumed is overestimated until it runs), shared by the workers, but
  // no less than the longest trial running has still to go.
  TimeLeftEstimate estimate;
  std::mutex estimate_mutex;
  auto tick = [&](bool force) {
    std::int64_t done = 0, fresh = 0;
    double work = 0, longest = 0;
    int unfinished = 0;
    bool known = true;
    {
      std::lock_guard lock(estimate_mutex);
      for (std::size_t i = 0; i < states.size(); ++i) {
        const TrialState* st = states[i].get();
        const std::int64_t d = st->done.load();
        done += d;
        fresh += st->stepped.load();
        const TrialStatus status = st->status.load();
        if (status != TrialStatus::pending && status != TrialStatus::running) continue;
        ++unfinished;
        const std::optional<double> w = estimate.seconds(d, plan[i].total);
        known = known && w.has_value();
        if (!w) continue;
        work += *w;
        if (status == TrialStatus::running) longest = std::max(longest, *w);
      }
    }
    std::optional<double> left;
    if (known) left = unfinished == 0 ? 0 : std::max(work / std::min(workers, unfinished), longest);
    progress.tick(done, fresh, left, ended, static_cast<int>(plan.size()), failed, force);
  };
  // Workers own a trial's fields while it runs; the status, error and timings
  // are published under the manifest's lock (the manifest reads them all).
  auto publish = [&](TrialState& st, TrialStatus status, std::string error, double seconds,
                     double rate) {
    std::lock_guard lock(manifest_mutex);
    st.status = status;
    st.error = std::move(error);
    st.seconds = seconds;
    st.rate = rate;
    write_manifest(o, plan, states, started, "", 0);
  };
  auto worker = [&] {
    for (std::size_t i = next++; i < plan.size(); i = next++) {
      TrialState& st = *states[i];
      publish(st, TrialStatus::running, "", 0, 0);
      learning::RunOptions run = run_options(s, plan[i]);
      // This trial's reports: the first is where this process starts
      // stepping it (its resume point), each next one a stretch measured.
      struct Reports {
        bool any = false;
        std::int64_t first = 0, last = 0;
        double last_seconds = 0;
      } reports;
      run.progress = [&st, &reports, &estimate, &estimate_mutex](std::int64_t done, std::int64_t,
                                                                 double seconds) {
        if (!reports.any) {
          reports = {true, done, done, seconds};
        } else {
          std::lock_guard lock(estimate_mutex);
          estimate.add(reports.last, done, seconds - reports.last_seconds);
          reports.last = done;
          reports.last_seconds = seconds;
        }
        st.stepped = done - reports.first;
        st.done = done;
      };
      try {
        learning::RunResult r = learning::run_experiment(run);
        if (r.already_complete) {
          st.done = plan[i].total;
          publish(st, TrialStatus::skipped, "", 0, 0);
        } else {
          if (!reports.any) st.stepped = plan[i].total - r.resumed_from;
          st.done = plan[i].total;
          publish(st, TrialStatus::finished, "", r.seconds, r.iterations_per_second);
          std::string msg = "sweep: " + plan[i].folder.string() + " finished in " +
                            SweepProgress::duration(r.seconds) + " (" +
                            std::to_string(static_cast<long long>(r.iterations_per_second)) +
                            " it/s)";
          if (r.resumed_from > 0) msg += ", resumed from iteration " + std::to_string(r.resumed_from);
          progress.note(msg);
        }
      } catch (const std::exception& e) {
        ++failed;
        publish(st, TrialStatus::failed, e.what(), 0, 0);
        progress.note("sweep: " + plan[i].folder.string() + " FAILED: " + e.what());
      }
      ++ended;
    }
  };
  std::vector<std::thread> pool;
  std::cerr << "sweep: " << plan.size() << " trials (" << s.conditions.size() << " conditions x "
            << s.trials << ") of " << s.iterations << " iterations into '" << s.out.string()
            << "', " << workers << " at a time\n";
  for (int j = 0; j < workers; ++j) pool.emplace_back(worker);
  while (ended.load() < static_cast<int>(plan.size())) {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    tick(false);
  }
  for (auto& t : pool) t.join();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  tick(true);
  progress.finish();
  write_manifest(o, plan, states, started, core::utc_now_iso(), wall);

  int skipped = 0;
  for (const auto& st : states) skipped += st->status.load() == TrialStatus::skipped;
  std::cerr << "sweep: " << plan.size() - failed - skipped << " trials run, " << skipped
            << " already finished, " << failed << " failed, in "
            << SweepProgress::duration(wall) << "; manifest: "
            << (s.out / kManifestName).string() << "\n";
  if (failed > 0) {
    throw core::InputError(std::to_string(failed.load()) +
                           " trial(s) failed (see above and sweep.json); re-run the same command "
                           "to retry them");
  }
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run many trials of many conditions in parallel into one folder");
  cmd->footer(
      "Layout: DIR/<condition>/trial-<k> (k = 00, 01, ...) with seed = --seed-base + k, so\n"
      "trial k of every condition starts from the same seed. DIR/sweep.json is the manifest:\n"
      "the settings, the command, and each trial's status, seed and timing. Re-running the\n"
      "same command skips finished trials and resumes unfinished ones from their last\n"
      "snapshot; a different command on the same DIR is refused. A failing trial is reported\n"
      "and the others go on; the exit status is 1 if any failed.\n"
      "With --slurm, nothing runs here: DIR/slurm/ gets a job-array script (one task per\n"
      "condition and trial, resources sized from a measured trial) and a report job, and\n"
      "--submit submits both with sbatch and prints their ids ('trials ID', 'report ID').\n"
      "Re-running it submits only the unfinished trials. See docs/slurm.md.\n"
      "Example: tooluse sweep --conditions paper --trials 10 --iterations 300000 --out sweeps/paper");
  o->environment.add_to(*cmd);
  cmd->add_option("--conditions", o->settings.conditions_text,
                  "comma-separated names (H0-MB,H0-GB,H0-TR,H1,H1-GR,H1-CL,H1-RMB, the "
                  "authors' F-RmB,F-RGB,...: tooluse conditions lists them), 'paper' (the "
                  "draft's six), 'all' (the seven), 'authors' (the authors' eight), or paths "
                  "to condition files (their folders are named after the files)")
      ->required();
  cmd->add_option("--trials", o->settings.trials, "trials per condition")->capture_default_str();
  cmd->add_option("--iterations", o->settings.iterations, "N, iterations after the bootstrap")
      ->required();
  cmd->add_option("--out", o->settings.out, "sweep folder")->required();
  cmd->add_option("--jobs", o->jobs,
                  "trials run at a time: a number >= 1, or 'auto' (all cores, the default)")
      ->transform(jobs_validator())
      ->type_name("N|auto");
  cmd->add_option("--seed-base", o->settings.seed_base, "seed of trial 0; trial k gets base + k")
      ->capture_default_str()
      ->check(seed_validator());
  add_rule_options(*cmd, o->settings.rules);
  cmd->add_option("--measure-every", o->settings.measure_every,
                  "iterations between exploration rows")
      ->capture_default_str();
  cmd->add_option("--checkpoint-every", o->settings.checkpoint_every,
                  "iterations between resume snapshots of each trial (0: none)")
      ->capture_default_str();
  add_evaluation_options(*cmd, o->settings.evaluation, "--evaluate-at");
  CLI::Option* slurm =
      cmd->add_flag("--slurm", o->slurm,
                    "write Slurm scripts into DIR/slurm instead of running (see docs/slurm.md)");
  cmd->add_flag("--submit", o->cluster.submit, "with --slurm: submit both jobs with sbatch")
      ->needs(slurm);
  cmd->add_option("--partition", o->cluster.partition, "with --slurm: the jobs' partition")
      ->needs(slurm);
  cmd->add_option("--time", o->cluster.time,
                  "with --slurm: a trial task's time limit (default: from a measured trial)")
      ->needs(slurm);
  cmd->add_option("--mem", o->cluster.mem,
                  "with --slurm: a trial task's memory (default: from a measured trial)")
      ->needs(slurm);
  cmd->add_option("--task", o->task,
                  "run only trial TASK of the sweep (0-based, condition-major), as one array "
                  "task does")
      ->check(index_validator("task"))
      ->excludes(slurm)
      ->excludes("--jobs");  // one trial: nothing to run at a time
  slurm->excludes("--jobs");  // the cluster decides how many run at once
  cmd->callback([o] { run_sweep(*o); });
}

}  // namespace tooluse::apps
