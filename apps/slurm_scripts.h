#pragma once
// The two batch scripts of a sweep on Slurm (docs/slurm.md): a job array
// with one task per (condition, trial), each running `tooluse sweep ...
// --task I` so that a task uses exactly the folders, seeds and resume rules
// of a local sweep, and an aggregation job that runs `tooluse report`.
// Pure text: written by `tooluse sweep --slurm`, checked by tests against
// their documented form.
#include <filesystem>
#include <string>
#include <vector>

#include "apps/sweep_plan.h"

namespace tooluse::apps {

struct SlurmJobs {
  SweepSettings settings;          // resolved (plan_sweep), `out` as given
  std::vector<int> tasks;          // plan indices to run (the unfinished ones)
  int planned = 0;                 // all trials of the sweep
  std::string tooluse;             // absolute path of the binary the tasks run
  std::filesystem::path workdir;   // where relative paths (--out, --profile) resolve
  std::filesystem::path folder;    // absolute DIR/slurm: scripts and logs
  std::string time;                // --time of a trial task, as Slurm reads it
  std::string mem;                 // --mem of a trial task
  std::string partition;           // empty: the cluster's default
  std::vector<std::string> notes;  // comment lines: how the resources were chosen
};

inline constexpr const char* kTrialsScript = "trials.sbatch";
inline constexpr const char* kReportScript = "report.sbatch";

// "0-3", "0,2-5,9": Slurm's --array syntax for sorted, distinct indices.
std::string array_spec(const std::vector<int>& tasks);

std::string trials_script(const SlurmJobs& jobs);
std::string report_script(const SlurmJobs& jobs);

// Whether the file at `path` is a script of the two above: its first line
// is "#!/bin/bash" and its header says it was written by `tooluse sweep
// --slurm` (what `--slurm` may replace or remove; not a user's script that
// happens to have the name).
bool is_slurm_script(const std::filesystem::path& path);

}  // namespace tooluse::apps
