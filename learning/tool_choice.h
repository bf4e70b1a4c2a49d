#pragma once
// Which tool module produces an S_Object point (SPEC §4.5): mod3 (stick 1)
// or mod6 (stick 2).
#include <span>
#include <string_view>

#include "learning/choice_ties.h"
#include "learning/module.h"
#include "learning/random.h"

namespace tooluse::learning {

enum class ToolChoice {
  interest,         // eps = 0.1 random, else the larger local interest around the point
  competence,       // the larger -(distance to the nearest S_Object outcome), no random choice
  global_interest,  // eps = 0.1 random, else epsilon-prop (SPEC §4.4) on the modules' interests
  random,           // uniform
};
std::string_view to_string(ToolChoice c);

inline constexpr double kToolEpsilon = 0.1;

// Returns 0 for `stick1`, 1 for `stick2`. Draw order: by interest one u in
// [0,1), then an index if random or tied (ties broken at random); by
// competence an index only on a tie broken at random; by global interest
// one u, then an index if random, else choose_module's epsilon-prop draws;
// random: one index. A module with no data has competence -infinity.
//
// `global_interest` is the authors' H-RGB-P-AMB-PGITC: their "interest_prop"
// child choice with "global" interest draws a random child with
// probability 0.1, else calls prop_choice(interests, eps=0.1), which is
// epsilon-prop (a second epsilon: a random child in 0.19 of the choices).
int choose_tool(ToolChoice choice, ChoiceTies ties, const Module& stick1, const Module& stick2,
                std::span<const double> point, Random& random);

}  // namespace tooluse::learning
