#include "apps/slurm_sweep.h"

#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <ostream>
#include <regex>

#include <nlohmann/json.hpp>

#include "apps/shell_words.h"
#include "apps/slurm_scripts.h"
#include "apps/trial_sizing.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/host.h"
#include "core/subprocess.h"
#include "learning/experiment/experiment.h"

namespace tooluse::apps {

namespace fs = std::filesystem;

void validate(const SlurmOptions& o) {
  // Slurm's own forms: minutes, M:S, H:M:S, D-H, D-H:M, D-H:M:S.
  static const std::regex time(R"(\d+|\d+:\d+|\d+:\d+:\d+|\d+-\d+|\d+-\d+:\d+|\d+-\d+:\d+:\d+)");
  static const std::regex mem(R"(\d+[KMGT]?)");
  static const std::regex partition(R"([A-Za-z0-9_.,-]+)");
  if (!o.time.empty() && !std::regex_match(o.time, time)) {
    throw core::InputError("--time '" + o.time +
                           "': expected a Slurm time limit: MINUTES, H:M:S, D-H or D-H:M:S");
  }
  if (!o.mem.empty() && !std::regex_match(o.mem, mem)) {
    throw core::InputError("--mem '" + o.mem + "': expected a size such as 500M or 2G");
  }
  if (!o.partition.empty() && !std::regex_match(o.partition, partition)) {
    throw core::InputError("--partition '" + o.partition +
                           "': expected a partition name (letters, digits, _ . , -)");
  }
}

namespace {

// #SBATCH lines are not shell words: a path with blanks or quotes cannot be
// written into them reliably, so it is refused rather than mangled.
void check_script_path(const std::string& what, const std::string& path) {
  if (path.find_first_of(" \t\n\"'\\$`%") != std::string::npos) {
    throw core::InputError(what + " '" + path +
                           "': a path written into Slurm scripts cannot hold blanks, quotes, "
                           "'\\', '$', '`' or '%' (Slurm expands %A, %a, ... in log paths); "
                           "choose another folder");
  }
}

std::string self_path() {
  const std::string self = core::executable_path();
  if (self.empty()) throw core::InputError("cannot find the tooluse binary (/proc/self/exe)");
  return self;
}

void write_script(const fs::path& path, const std::string& text) {
  core::write_file_atomically(path, text);
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
}

// sbatch --parsable prints "<id>" or "<id>;<cluster>".
std::string submit(const std::vector<std::string>& args) {
  const core::ProcessResult r = core::run_process(args);
  std::string id = r.out.substr(0, r.out.find_first_of(";\n"));
  std::string err = r.err.empty() ? r.out : r.err;
  while (!err.empty() && err.back() == '\n') err.pop_back();
  if (r.exit_code != 0) {
    throw core::InputError(shell_join(args) + " failed (exit " + std::to_string(r.exit_code) +
                           "): " + err);
  }
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    // sbatch said it succeeded: the job may well be queued. Resubmitting
    // blindly would queue it twice.
    throw core::InputError(shell_join(args) + " exited 0 but printed no job id ('" + err +
                           "'); the job may have been submitted: check squeue before "
                           "submitting again");
  }
  return id;
}

// DIR/slurm holds what an earlier --slurm wrote there, its two scripts
// (replaced, or the trials' removed when no trial is left), and Slurm's logs
// (never touched). A file of a script's name that --slurm did not write, or
// a file where a folder goes, is refused before anything is written.
void check_slurm_folder(const fs::path& folder) {
  std::error_code ec;
  for (const fs::path& f : {folder, folder / "logs"}) {
    if (fs::exists(fs::symlink_status(f, ec)) && !fs::is_directory(f, ec)) {
      throw core::InputError("'" + f.string() + "' exists and is not a folder; --slurm writes "
                             "its scripts and logs there: move it, or use another --out");
    }
  }
  for (const char* name : {kTrialsScript, kReportScript}) {
    const fs::path script = folder / name;
    if (fs::exists(fs::symlink_status(script, ec)) && !is_slurm_script(script)) {
      throw core::InputError("'" + script.string() + "' was not written by `tooluse sweep "
                             "--slurm`, which would replace it: move it, or use another --out");
    }
  }
}

}  // namespace

void prepare_slurm_sweep(SweepSettings& s, const SlurmOptions& o, std::ostream& out,
                         std::ostream& log) {
  validate(o);
  const std::vector<PlannedTrial> plan = plan_sweep(s);
  for (const PlannedTrial& t : plan) check_trial_folder(t);  // the tasks' folders, as a sweep's
  const fs::path workdir = fs::current_path();
  const fs::path root = fs::absolute(s.out).lexically_normal();
  check_script_path("--out", root.string());
  check_script_path("the working folder", workdir.string());
  const std::string tooluse = self_path();
  check_script_path("the tooluse binary", tooluse);
  check_script_path("--profile", s.profile);

  SlurmJobs jobs;
  jobs.settings = s;
  jobs.planned = static_cast<int>(plan.size());
  jobs.tooluse = tooluse;
  jobs.workdir = workdir;
  jobs.folder = root / "slurm";
  check_slurm_folder(jobs.folder);
  jobs.partition = o.partition;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (!learning::run_finished(plan[i].folder)) jobs.tasks.push_back(static_cast<int>(i));
  }

  // Resources: measured unless both are given.
  jobs.time = o.time;
  jobs.mem = o.mem;
  if (!jobs.tasks.empty() && (o.time.empty() || o.mem.empty())) {
    std::vector<TrialSizing> sizings;
    for (const std::string& c : s.conditions) {
      // Sized on its first trial still to run; a condition with none left is not sized.
      PlannedTrial first;
      for (const int t : jobs.tasks) {
        if (plan[static_cast<std::size_t>(t)].condition == c) {
          first = plan[static_cast<std::size_t>(t)];
          break;
        }
      }
      if (first.condition.empty()) continue;
      TrialSizing z = size_trial(run_options(s, first).trial, kSizingIterations, o.sizing_seconds);
      char line[256];
      std::snprintf(line, sizeof line,
                    "%s: %lld iterations measured in %.2f s, heap %.0f MB; whole trial "
                    "estimated %.0f s, %.0f MB",
                    c.c_str(), static_cast<long long>(z.measured_iterations), z.measured_seconds,
                    z.measured_bytes / 1048576.0, z.estimated_seconds,
                    z.estimated_bytes / 1048576.0);
      log << "slurm: sizing " << line << "\n";
      jobs.notes.push_back(std::string("sized on ") + core::host_name() + ": " + line);
      sizings.push_back(z);
    }
    const TaskResources r = task_resources(sizings);
    if (jobs.time.empty()) jobs.time = slurm_time(r.minutes);
    if (jobs.mem.empty()) jobs.mem = std::to_string(r.megabytes) + "M";
    std::string given = !o.time.empty() ? "--time" : (!o.mem.empty() ? "--mem" : "none");
    jobs.notes.push_back("--time and --mem: the largest estimate, time x 2 + 5 min, memory x 1.5 + "
                         "128 MB (given on the command line: " + given + ")");
  } else if (!jobs.tasks.empty()) {
    jobs.notes.push_back("--time and --mem as given on the command line");
  }

  std::error_code ec;
  fs::create_directories(jobs.folder / "logs", ec);
  if (ec) throw core::InputError("cannot create '" + (jobs.folder / "logs").string() + "': " +
                                 ec.message());
  const fs::path trials = jobs.folder / kTrialsScript;
  const fs::path report = jobs.folder / kReportScript;
  if (!jobs.tasks.empty()) {
    write_script(trials, trials_script(jobs));
  } else {
    fs::remove(trials, ec);  // nothing left to run: no stale array to submit by mistake
  }
  write_script(report, report_script(jobs));

  nlohmann::json m = manifest_head(s, sweep_command_line(s) + " --slurm");
  m["scheduler"] = "slurm";
  m["prepared"] = core::utc_now_iso();
  nlohmann::json slurm = {{"folder", jobs.folder.string()},
                          {"array", array_spec(jobs.tasks)},
                          {"time", jobs.time},
                          {"mem", jobs.mem},
                          {"partition", o.partition},
                          {"notes", jobs.notes}};
  auto write_manifest = [&](const std::string& status) {
    nlohmann::json runs = nlohmann::json::array();
    std::size_t t = 0;
    for (std::size_t i = 0; i < plan.size(); ++i) {
      const bool queued = t < jobs.tasks.size() && jobs.tasks[t] == static_cast<int>(i);
      if (queued) ++t;
      runs.push_back({{"task", i},
                      {"condition", plan[i].condition},
                      {"trial", plan[i].trial},
                      {"seed", plan[i].seed},
                      {"folder", plan[i].folder.string()},
                      {"status", queued ? status : "finished"}});
    }
    m["slurm"] = slurm;
    m["runs"] = runs;
    core::write_file_atomically(s.out / kManifestName, m.dump(2) + "\n");
  };
  write_manifest("prepared");

  log << "slurm: " << jobs.tasks.size() << " of " << plan.size() << " trials to run";
  if (!jobs.tasks.empty()) log << " (array " << array_spec(jobs.tasks) << ", --time " << jobs.time
                               << ", --mem " << jobs.mem << ")";
  log << "\nslurm: scripts in " << jobs.folder.string() << "\n";
  if (!o.submit) {
    log << "slurm: submit them with\n";
    if (!jobs.tasks.empty()) {
      log << "  id=$(sbatch --parsable " << trials.string() << ")\n"
          << "  sbatch --dependency=afterany:$id " << report.string() << "\n";
    } else {
      log << "  sbatch " << report.string() << "   (every trial is finished)\n";
    }
    return;
  }

  if (jobs.tasks.empty()) {
    const std::string rid = submit({"sbatch", "--parsable", report.string()});
    slurm["jobs"] = {{"report", rid}};
    write_manifest("submitted");
    log << "slurm: every trial is finished; submitted only the report\n";
    out << "report " << rid << "\n";
    return;
  }
  const std::string tid = submit({"sbatch", "--parsable", trials.string()});
  slurm["jobs"] = {{"trials", tid}};
  write_manifest("submitted");
  out << "trials " << tid << "\n" << std::flush;
  std::string rid;
  try {
    rid = submit({"sbatch", "--parsable", "--dependency=afterany:" + tid, report.string()});
  } catch (const core::InputError& e) {
    throw core::InputError(std::string(e.what()) + "\nthe trials were submitted as job " + tid +
                           "; submit the report by hand: sbatch --dependency=afterany:" + tid +
                           " " + report.string());
  }
  slurm["jobs"]["report"] = rid;
  write_manifest("submitted");
  out << "report " << rid << "\n";
  log << "slurm: submitted the trials as job " << tid << " and the report as job " << rid
      << " (after the trials)\n";
}

}  // namespace tooluse::apps
