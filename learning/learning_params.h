#pragma once
// The profile's [learning] table (SPEC §1), validated here: the simulator
// never reads it. Unknown, missing or mistyped keys are errors with file:line.
#include <string>
#include <string_view>

#include "learning/progress_interest.h"
#include "sim/profile.h"

namespace tooluse::learning {

// Which modules learn from a trial (SPEC §4.6).
enum class LearningRule {
  informative,  // `paper`: a sensory-input module only when its input left rest
  chain,        // `cogsci2016`: the production chain and every module using its output
};
LearningRule parse_learning_rule(std::string_view name);  // InputError lists the known
std::string_view to_string(LearningRule r);

struct LearningParams {
  LearningRule rule = LearningRule::informative;
  InterestMeasure interest = InterestMeasure::progress;
  int progress_window = 1000;   // the interest window of each measure
  int deviation_window = 200;
  int window() const {
    return interest == InterestMeasure::progress ? progress_window : deviation_window;
  }
};

// Reads and validates profile.learning().
LearningParams read_learning_params(const sim::Profile& profile);

}  // namespace tooluse::learning
