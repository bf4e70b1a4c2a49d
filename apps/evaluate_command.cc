// `tooluse evaluate`: competence on test goals of finished runs, after the
// fact (docs/competence.md): one run folder, or every run under a folder (a
// sweep), several at a time. Each run is rebuilt from its config.json and
// checked against its tables; a run whose competence file already holds
// this evaluation is skipped, so a stopped evaluation goes on where it was.
#include <atomic>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "apps/commands.h"
#include "apps/evaluation_options.h"
#include "apps/integer_validators.h"
#include "core/error.h"
#include "core/output_folder.h"
#include "learning/experiment/run_evaluation.h"

namespace tooluse::apps {

namespace {

namespace fs = std::filesystem;

struct EvaluateOptions {
  std::string folder;
  EvaluationTexts texts;
  std::string out;
  std::string profile, condition;
  int jobs = 0;
};

// The run folders at or under `root`, sorted (not inside a run's own
// folders, nor in report folders).
std::vector<fs::path> run_folders(const fs::path& root) {
  std::vector<fs::path> runs;
  if (core::is_run_folder(root)) return {root};
  std::error_code ec;
  fs::recursive_directory_iterator it(root, fs::directory_options::follow_directory_symlink, ec);
  if (ec) throw core::InputError("cannot read '" + root.string() + "': " + ec.message());
  for (; it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) throw core::InputError("cannot read under '" + root.string() + "': " + ec.message());
    if (!it->is_directory(ec)) continue;
    const fs::path p = it->path();
    if (fs::exists(p / core::kReportMarkerName) || p.filename().string().starts_with(".")) {
      it.disable_recursion_pending();
    } else if (core::is_run_folder(p)) {
      runs.push_back(p);
      it.disable_recursion_pending();
    }
  }
  std::sort(runs.begin(), runs.end());
  return runs;
}

void evaluate(const EvaluateOptions& o) {
  const auto plan = evaluation_plan(o.texts, "--at");
  const fs::path root(o.folder);
  if (!fs::is_directory(root)) throw core::InputError("'" + o.folder + "' is not a folder");
  const bool single = core::is_run_folder(root);
  const std::vector<fs::path> runs = run_folders(root);
  if (runs.empty()) {
    throw core::InputError("no run folder (a folder with tooluse's config.json) at or under '" +
                           o.folder + "'");
  }
  const bool bare_name = o.out.find('/') == std::string::npos;
  if (!single && !o.out.empty() && !bare_name) {
    throw core::InputError("--out '" + o.out + "': with a folder of runs, give a file name (each "
                           "run's file of that name), not a path");
  }
  auto out_of = [&](const fs::path& run) {
    if (o.out.empty()) return run / "competence.csv";
    return single && !bare_name ? fs::path(o.out) : run / o.out;
  };
  const int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::vector<std::string> failures;
  int done = 0, skipped = 0;
  std::vector<std::string> notes;
  auto work = [&] {
    while (true) {
      const std::size_t i = next++;
      if (i >= runs.size()) return;
      learning::RunEvaluationOptions e;
      e.run = runs[i];
      e.plan = *plan;
      e.out = out_of(runs[i]);
      e.profile = o.profile;
      e.condition = o.condition;
      std::string line;
      try {
        const learning::RunEvaluationResult r = learning::evaluate_run(e);
        std::lock_guard lock(mutex);
        ++done;
        if (r.already_written) ++skipped;
        for (const std::string& n : r.not_evaluated) {
          if (std::find(notes.begin(), notes.end(), n) == notes.end()) {
            notes.push_back(n);
            std::cerr << "tooluse evaluate: note: " << n << "\n";
          }
        }
        char when[64];
        std::snprintf(when, sizeof when, "%.1f s", r.seconds);
        std::cerr << "tooluse evaluate: " << done << "/" << runs.size() << " " << runs[i].string()
                  << (r.already_written ? ": already evaluated so" : std::string(": ") + when)
                  << "\n";
      } catch (const core::InputError& err) {
        std::lock_guard lock(mutex);
        if (single) {
          failures.push_back(err.what());
        } else {
          failures.push_back(runs[i].string() + ": " + err.what());
          std::cerr << "tooluse evaluate: " << runs[i].string() << ": not evaluated: "
                    << err.what() << "\n";
        }
      }
    }
  };
  std::vector<std::thread> pool;
  const int workers = std::min<int>(jobs, static_cast<int>(runs.size()));
  for (int k = 1; k < workers; ++k) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (single && !failures.empty()) throw core::InputError(failures.front());
  if (!failures.empty()) {
    throw core::InputError(std::to_string(failures.size()) + " of " + std::to_string(runs.size()) +
                           " runs not evaluated (each named above); the " +
                           std::to_string(runs.size() - failures.size()) + " others were");
  }
}

}  // namespace

void add_evaluate_command(CLI::App& app) {
  auto o = std::make_shared<EvaluateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "Competence on test goals of finished runs, after the fact");
  cmd->footer(
      "FOLDER is a run folder, or a folder of runs (a sweep): each finished run is rebuilt\n"
      "from its config.json, checked against its tables byte for byte, and evaluated at the\n"
      "checkpoints of --at, giving the numbers `tooluse run --evaluate-at` writes. A run\n"
      "whose file already holds this evaluation is skipped: run it again to go on.\n"
      "See docs/competence.md.");
  cmd->add_option("FOLDER", o->folder, "a run folder or a folder of runs")->required();
  add_evaluation_options(*cmd, o->texts, "--at");
  cmd->add_option("--out", o->out,
                  "the competence file (default: competence.csv in the run folder; its "
                  "description goes beside it as .json); with a folder of runs, a file name "
                  "in each");
  cmd->add_option("--jobs", o->jobs, "runs evaluated at a time (default: all cores)")
      ->transform(jobs_validator());
  cmd->add_option("--profile", o->profile,
                  "the profile's file, for a run of a user's profile (config.json names it only)");
  cmd->add_option("--condition", o->condition,
                  "the condition's file, where the path config.json records no longer holds it");
  cmd->callback([o] { evaluate(*o); });
}

}  // namespace tooluse::apps
