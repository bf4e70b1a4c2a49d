#pragma once
// Competence files of a run folder (docs/competence.md): competence.csv and
// competence.json, written during a run (`tooluse run --evaluate-at`) or
// after the fact (`tooluse evaluate`). After the fact, the trial is
// rebuilt from its config.json by running it again (a trial is determined
// by its configuration), with the same evaluation attached; the rebuilt
// trial's tables must equal the run's byte for byte, or nothing is written:
// the numbers are those the run would have written with --evaluate-at.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "learning/evaluation/competence_evaluation.h"
#include "learning/experiment/trial.h"

namespace tooluse::learning {

// competence.json beside a competence CSV file (x.csv -> x.json).
std::filesystem::path competence_json_path(const std::filesystem::path& csv);
// Both files, each whole or not at all.
void write_competence(const CompetenceEvaluation& evaluation, const std::filesystem::path& csv);
// Whether `csv` and its JSON hold exactly this evaluation's description
// (its rows are then the ones it would write: they follow from it).
bool competence_written(const CompetenceEvaluation& evaluation, const std::filesystem::path& csv);

struct RunEvaluationOptions {
  std::filesystem::path run;
  EvaluationPlan plan;
  std::filesystem::path out;  // empty: run/competence.csv
  std::string profile;        // empty: the profile config.json names (a built-in's)
  std::string condition;      // empty: the condition config.json names, or its file
  std::function<void(std::int64_t, std::int64_t)> progress;  // iterations done, total
};

struct RunEvaluationResult {
  bool already_written = false;  // `out` held this evaluation: nothing done
  std::int64_t iterations = 0;   // stepped to rebuild the trial
  double seconds = 0;
  std::vector<std::string> not_evaluated;  // shipped sets the condition cannot be asked
};

// The trial configuration a run folder's config.json records, with the
// options given instead where set. InputError naming the file and key.
TrialConfig trial_config_of(const nlohmann::json& config, const std::filesystem::path& file,
                            const std::string& profile, const std::string& condition);

RunEvaluationResult evaluate_run(const RunEvaluationOptions& options);

}  // namespace tooluse::learning
