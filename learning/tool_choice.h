#pragma once
// Which tool module produces an S_Object point (SPEC §4.5): mod3 (stick 1)
// or mod6 (stick 2).
#include <span>
#include <string_view>

#include "learning/module.h"
#include "learning/random.h"

namespace tooluse::learning {

enum class ToolChoice {
  interest,    // eps = 0.1 random, else the larger local interest around the point
  competence,  // the larger -(distance to the nearest S_Object outcome), no random choice
};
std::string_view to_string(ToolChoice c);

inline constexpr double kToolEpsilon = 0.1;

// Returns 0 for `tools[0]`, 1 for `tools[1]`. Ties at random. Draw order:
// by interest one u in [0,1), then an index if random or tied; by
// competence an index only on a tie. A module with no data has competence
// -infinity.
int choose_tool(ToolChoice choice, const Module& stick1, const Module& stick2,
                std::span<const double> point, Random& random);

}  // namespace tooluse::learning
