#pragma once
// `tooluse sweep --slurm`: instead of running the trials here, sizes one
// trial of each condition, writes the job-array and report scripts into
// DIR/slurm/ and, with --submit, submits both with sbatch.
#include <iosfwd>
#include <string>

#include "apps/sweep_plan.h"

namespace tooluse::apps {

struct SlurmOptions {
  bool submit = false;
  std::string partition;      // passed through to both jobs
  std::string time;           // a trial task's --time; empty: from the measured trial
  std::string mem;            // a trial task's --mem; empty: from the measured trial
  double sizing_seconds = 4;  // measuring budget per condition (apps/trial_sizing.h)
};

// Validates the Slurm options (core::InputError naming the option and value).
void validate(const SlurmOptions& options);

// Plans the sweep (same checks as a local one), writes the manifest and the
// scripts, and submits them if asked. Job ids go to `out` ("trials <id>",
// "report <id>"), everything else to `log`.
void prepare_slurm_sweep(SweepSettings& settings, const SlurmOptions& options, std::ostream& out,
                         std::ostream& log);

}  // namespace tooluse::apps
