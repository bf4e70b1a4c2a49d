#include "apps/slurm_scripts.h"

#include <fstream>

#include "apps/shell_words.h"

namespace tooluse::apps {

std::string array_spec(const std::vector<int>& tasks) {
  std::string spec;
  for (std::size_t i = 0; i < tasks.size();) {
    std::size_t j = i;
    while (j + 1 < tasks.size() && tasks[j + 1] == tasks[j] + 1) ++j;
    if (!spec.empty()) spec += ',';
    spec += std::to_string(tasks[i]);
    if (j > i) {
      spec += '-';
      spec += std::to_string(tasks[j]);
    }
    i = j + 1;
  }
  return spec;
}

namespace {

std::string job_name(const SlurmJobs& j) {
  // The sweep folder's name tells jobs of different sweeps apart in squeue.
  std::string name = std::filesystem::absolute(j.workdir / j.settings.out).lexically_normal()
                         .filename().string();
  if (name.empty()) name = "sweep";
  return "tooluse-" + name;
}

// What is_slurm_script looks for, on the 4th line of every script.
constexpr const char* kSignature = "# Written by `tooluse sweep --slurm` (tooluse ";

std::string header(const SlurmJobs& j, const std::string& what) {
  std::string s = "#!/bin/bash\n";
  s += "# " + what + "\n";
  s += "# of the sweep: " + sweep_command_line(j.settings) + "\n";
  s += std::string(kSignature) + TOOLUSE_VERSION "); docs/slurm.md.\n";
  return s;
}

}  // namespace

std::string trials_script(const SlurmJobs& j) {
  std::string s = header(j, "One Slurm array task per (condition, trial):");
  s += "# task I runs trial I mod " + std::to_string(j.settings.trials) + " (seed " +
       std::to_string(j.settings.seed_base) + " + trial) of condition I div " +
       std::to_string(j.settings.trials) + " in the order";
  for (const auto& c : j.settings.conditions) s += " " + c;
  s += ".\n# Tasks to run: " + std::to_string(j.tasks.size()) + " of " + std::to_string(j.planned);
  if (static_cast<int>(j.tasks.size()) < j.planned) {
    s += " (the other " + std::to_string(j.planned - static_cast<int>(j.tasks.size())) +
         " are finished)";
  }
  s += ".\n";
  for (const auto& n : j.notes) s += "# " + n + "\n";
  s += "# A failed or cancelled task resumes from its last snapshot when it is submitted again.\n";
  s += "#SBATCH --job-name=" + job_name(j) + "\n";
  s += "#SBATCH --array=" + array_spec(j.tasks) + "\n";
  s += "#SBATCH --ntasks=1\n";
  s += "#SBATCH --cpus-per-task=1\n";
  s += "#SBATCH --time=" + j.time + "\n";
  s += "#SBATCH --mem=" + j.mem + "\n";
  if (!j.partition.empty()) s += "#SBATCH --partition=" + j.partition + "\n";
  s += "#SBATCH --chdir=" + j.workdir.string() + "\n";
  s += "#SBATCH --output=" + (j.folder / "logs" / "trial-%A_%a.log").string() + "\n";
  s += "set -euo pipefail\n";
  std::vector<std::string> words = {j.tooluse, "sweep"};
  for (const auto& a : sweep_arguments(j.settings)) words.push_back(a);
  s += "exec " + shell_join(words) + " --task \"$SLURM_ARRAY_TASK_ID\"\n";
  return s;
}

std::string report_script(const SlurmJobs& j) {
  std::string s = header(j, "The aggregation job: the report of the sweep, once its trials have ended");
  s += "# (submitted with --dependency=afterany:<trials job>, so that a report is written\n"
       "# even if a trial failed; the report lists the runs it found).\n";
  s += "#SBATCH --job-name=" + job_name(j) + "-report\n";
  s += "#SBATCH --ntasks=1\n";
  s += "#SBATCH --cpus-per-task=1\n";
  // The full paper sweep's report (60 runs x 300 000 iterations) takes 9-13 s
  // and at most 480 MB here (docs/benchmarks.md); this leaves ample room.
  s += "#SBATCH --time=0-00:30:00\n";
  s += "#SBATCH --mem=2G\n";
  if (!j.partition.empty()) s += "#SBATCH --partition=" + j.partition + "\n";
  s += "#SBATCH --chdir=" + j.workdir.string() + "\n";
  s += "#SBATCH --output=" + (j.folder / "logs" / "report-%j.log").string() + "\n";
  s += "set -euo pipefail\n";
  s += "exec " + shell_join({j.tooluse, "report", j.settings.out.string()}) + "\n";
  return s;
}

bool is_slurm_script(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(std::filesystem::symlink_status(path, ec))) return false;
  std::ifstream in(path);
  std::string line;
  // The header is four lines; the command line on the third may be long.
  if (!std::getline(in, line) || line != "#!/bin/bash") return false;
  for (int k = 0; k < 3 && std::getline(in, line); ++k) {
    if (line.rfind(kSignature, 0) == 0) return true;
  }
  return false;
}

}  // namespace tooluse::apps
