#pragma once
// The profile's [learning] table (docs/model.md §1), validated here: the simulator
// never reads it. Unknown, missing or mistyped keys are errors with file:line.
// Every rule here is also a run and sweep option, recorded in config.json.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "learning/agents/choice_ties.h"
#include "learning/interest/progress_interest.h"
#include "learning/interest/sagg_riac.h"
#include "learning/models/neighbour_ties.h"
#include "sim/profile.h"

namespace tooluse::learning {

// Which modules learn from a trial (docs/model.md §4.6).
enum class LearningRule {
  informative,  // `paper`: a sensory-input module only when its input left rest
  chain,        // the published code: the production chain and every module using its output
  all,          // every module learns from every trial (the authors' IROS 2016 code)
};
LearningRule parse_learning_rule(std::string_view name);  // InputError lists the known
std::string_view to_string(LearningRule r);

// Where a noisy motor command (docs/model.md §4.2) is clipped to the motor bounds.
enum class MotorClip {
  inverse,    // in the inverse, as first specified: the model stores the clipped command
  execution,  // only when executed (the DMP clips): the model stores the command as
              // produced, which may lie outside [-1,1] (the authors' explauto did so)
};
MotorClip parse_motor_clip(std::string_view name);  // InputError lists the known
std::string_view to_string(MotorClip c);

struct LearningParams {
  LearningRule rule = LearningRule::informative;
  InterestMeasure interest = InterestMeasure::progress;
  int progress_window = 1000;  // the interest window of each measure
  int deviation_window = 200;
  // The `deviation` measure's competence -max(floor, |g - r|)/D (docs/model.md §4.3).
  double competence_floor = 0.1;
  NeighbourTies neighbour_ties = NeighbourTies::oldest;  // docs/model.md §4.2
  ChoiceTies choice_ties = ChoiceTies::random;           // docs/model.md §4.4, §4.5
  MotorClip motor_clip = MotorClip::inverse;             // docs/model.md §4.2
  // The steps whose hand and stick positions the exploration grids count
  // (docs/model.md §6): sample steps of the profile, or its last step (the final
  // position).
  std::vector<int> exploration_steps;
  // The learners' own knobs: a condition file's [learning] table sets them
  // (condition_learning.h); these defaults are the study's.
  double exploration_noise = 0.01;      // sigma of the motor noise, a fraction of each dim's range
  int bootstrap_iterations = 100;       // random motor commands before the condition
  int deviation_neighbours = ProgressInterest::kDeviationNeighbours;  // k of `deviation`
  int local_interest_neighbours = ProgressInterest::kLocalNeighbours;  // k of the local interest
  SaggRiacParams sagg_riac;             // the goals of a flat `sagg-riac` condition
  int window() const {
    return interest == InterestMeasure::progress ? progress_window : deviation_window;
  }
};

// Reads and validates profile.learning().
LearningParams read_learning_params(const sim::Profile& profile);

// The rules a run sets over its profile's defaults: the options of
// `tooluse run` and `tooluse sweep`, the keyword arguments of tooluse.run.
// Empty (unset) = the profile's.
struct RuleOptions {
  std::string learning_rule;               // --learning-rule
  std::string interest;                    // --interest
  std::string neighbour_ties;              // --neighbour-ties
  std::string choice_ties;                 // --choice-ties
  std::string motor_clip;                  // --motor-clip
  std::optional<double> competence_floor;  // --competence-floor
};
// Throws core::InputError on an unknown name or a floor that is negative
// or not finite.
void validate(const RuleOptions& options);
// The profile's parameters with the options applied; `options` is completed
// with the values in force (what config.json records). A competence floor
// given with the `progress` measure, which has none, is an InputError.
LearningParams resolve_learning_params(const sim::Profile& profile, RuleOptions& options);

}  // namespace tooluse::learning
