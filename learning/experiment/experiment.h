#pragma once
// Runs one trial into a run folder (`tooluse run`, docs/run-outputs.md):
// checks the folder, writes config.json, steps the trial with dataset log
// and snapshots, writes the tables, the optional sample log and
// provenance.json. Resumable after a kill at any moment.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "learning/evaluation/competence_evaluation.h"
#include "learning/experiment/trial.h"

namespace tooluse::learning {

struct RunOptions {
  TrialConfig trial;
  std::filesystem::path out;
  std::int64_t checkpoint_every = 10000;  // iterations between snapshots; 0: none
  bool resume = false;
  bool log_samples = false;               // write samples.npy
  // Competence on test goals (competence.csv, docs/competence.md); a
  // finished run without it is evaluated after the fact.
  std::optional<EvaluationPlan> evaluation;
  // Called about every 0.2 s and at the end: (iterations done, total, seconds).
  std::function<void(std::int64_t, std::int64_t, double)> progress;
  // Tests: stop (as if killed) once this many iterations are done; 0 = never.
  std::int64_t stop_after = 0;
};

struct RunResult {
  bool already_complete = false;
  std::int64_t resumed_from = 0;   // iterations restored from a checkpoint
  bool evaluated_after = false;    // a finished run was evaluated after the fact
  double seconds = 0;              // stepping time of this process
  double iterations_per_second = 0;
};

// The configuration file's contents: the trial's resolved configuration plus
// the output options that change the set of files.
nlohmann::json run_config_json(const Trial& trial, const RunOptions& options);

RunResult run_experiment(const RunOptions& options);

// Whether `out` holds a finished run (its files final): what run_experiment
// skips on --resume, told without running anything.
bool run_finished(const std::filesystem::path& out);

// samples.npy: one float64 row per iteration (columns in docs/run-outputs.md).
// `choice_dims`: the columns of the choice point (2 for the study's S_Object;
// a condition file's shared space may have more).
void write_sample_log(const std::filesystem::path& run_dir, const std::filesystem::path& path,
                      int motor_dims, int sensory_dims, int choice_dims = 2);

}  // namespace tooluse::learning
