#pragma once
// A condition file's [learning] table (docs/experiments.md): the learning
// rule, interest measure and window it runs with over the profile's
// defaults, and the learners' own knobs (the exploration noise, the
// bootstrap, the neighbour counts of the interest measures, SAGG-RIAC's
// tree). Every key is optional: unset, the profile's value (rule, interest,
// window) or the study's (LearningParams' defaults). A run's options
// (--learning-rule, --interest) still win over the file's rule and measure.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/toml_reader.h"
#include "learning/agents/learning_params.h"

namespace tooluse::learning {

struct ConditionLearning {
  std::string rule;      // "" : the profile's
  std::string interest;  // "" : the profile's
  std::optional<int> interest_window;
  std::optional<double> exploration_noise;
  std::optional<int> bootstrap_iterations;
  std::optional<int> deviation_neighbours;
  std::optional<int> local_interest_neighbours;
  // [learning.sagg_riac]
  std::optional<int> sagg_split_size;        // SaggRiacParams::max_goals_per_leaf
  std::optional<int> sagg_max_depth;
  std::optional<int> sagg_progress_window;   // SaggRiacParams::progress_goals
  std::optional<int> sagg_split_candidates;  // SaggRiacParams::random_split_values
  std::optional<double> sagg_temperature;
};

// What the table may hold depends on the policy: `hierarchical` (a module
// choice: the interest keys apply) or flat, and `sagg_riac` (a flat
// condition with SAGG-RIAC goals: its table applies). A key that cannot
// apply is an error, not ignored.
ConditionLearning read_condition_learning(core::TableReader& table, bool hierarchical,
                                          bool sagg_riac);

// The knobs over `params` (the profile's under the run's options): window
// and knobs; the rule and measure are resolved with the run's options first.
void apply_knobs(const ConditionLearning& c, LearningParams& params);

// The keys the file set, as set (config.json: what made the condition).
nlohmann::json to_json(const ConditionLearning& c);

}  // namespace tooluse::learning
