#pragma once
// What a sweep runs: its settings, the list of (condition, trial, seed,
// folder) it expands to, and its manifest. Shared by the local sweep and the
// cluster scripts, so that both use the same folders, seeds and resume rules.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/evaluation_options.h"
#include "learning/experiment/experiment.h"

namespace tooluse::apps {

inline constexpr const char* kManifestName = "sweep.json";

struct SweepSettings {
  std::string conditions_text;          // as given: "H1,H1-CL", "paper", "all", "authors", paths
  std::vector<std::string> conditions;  // resolved by plan_sweep
  int trials = 10;
  std::int64_t iterations = 0;
  std::filesystem::path out;
  std::uint64_t seed_base = 0;
  std::string profile = "paper";
  std::string engine = "analytic";
  std::string contact;
  learning::RuleOptions rules;  // unset: the profile's
  std::int64_t measure_every = 5000;
  std::int64_t checkpoint_every = 10000;
  // Competence on test goals in every trial: not part of what the trials
  // are (a sweep may be evaluated otherwise later), but of the command that
  // goes on with it.
  EvaluationTexts evaluation;
};

struct PlannedTrial {
  std::string condition;
  int trial = 0;                   // 0-based
  std::uint64_t seed = 0;          // seed_base + trial
  std::filesystem::path folder;    // out/<condition name>/trial-<kk> (a file: its stem)
  std::int64_t total = 0;          // its iterations, the condition's bootstrap included
};

// Whether more trials than the manifest records may be planned: a sweep
// (local or --slurm) grows by them; a cluster task runs only what the
// manifest records.
enum class SweepGrowth { allowed, refused };

// Validates the settings (conditions, trials >= 1, iterations >= 1, and that
// a trial of each condition can be built: profile, engine, contact, interest,
// rule), resolves the condition list and, if `out` already holds a manifest,
// checks that it was made with the same settings (else core::InputError
// saying what differs), but for more trials than it records, if `growth`
// allows them (fewer are refused: a sweep grows, it does not shrink).
// Writes nothing.
std::vector<PlannedTrial> plan_sweep(SweepSettings& settings,
                                     SweepGrowth growth = SweepGrowth::allowed);

// Throws InputError unless the trial's folder is new, empty (but for a lock
// file) or a run folder (holding config.json; run_experiment then compares
// it with the trial's), and lies inside no other run folder or report folder:
// a sweep never writes among files it did not write. Checked for every trial
// a command runs before anything is written.
void check_trial_folder(const PlannedTrial& trial);

// The settings that define the sweep's results (not jobs, not timings).
nlohmann::json sweep_settings_json(const SweepSettings& settings);
// What every manifest begins with: the settings, the command that made it,
// the version and the host.
nlohmann::json manifest_head(const SweepSettings& settings, const std::string& command);
// The canonical arguments of `tooluse sweep` that re-create (or resume) this
// sweep, and the command line made of them.
std::vector<std::string> sweep_arguments(const SweepSettings& settings);
std::string sweep_command_line(const SweepSettings& settings);
// The `tooluse run` options of one planned trial (always resumable).
learning::RunOptions run_options(const SweepSettings& settings, const PlannedTrial& trial);

}  // namespace tooluse::apps
