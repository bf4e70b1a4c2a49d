#pragma once
// Which module babbles (docs/model.md §4.4), from the interests of all modules.
#include <span>
#include <string_view>

#include "learning/agents/choice_ties.h"
#include "learning/models/random.h"

namespace tooluse::learning {

enum class ModuleChoice {
  epsilon_prop,    // eps = 0.1 (or sum I = 0) uniform, else proportional to I
  epsilon_greedy,  // eps = 0.1 uniform, else argmax I (ties by the tie rule)
  random,          // uniform
};
std::string_view to_string(ModuleChoice c);
ModuleChoice parse_module_choice(std::string_view name);  // InputError lists the known

inline constexpr double kModuleEpsilon = 0.1;

// Draw order: epsilon-prop and epsilon-greedy draw u in [0,1) first; then
// one uniform index (random choice, a tie broken at random) or one more u
// (proportional).
// `epsilon`: the share of uniform choices (the condition file's; the
// study's is kModuleEpsilon).
int choose_module(ModuleChoice choice, std::span<const double> interests, ChoiceTies ties,
                  Random& random, double epsilon = kModuleEpsilon);

// The index of the largest value; ties by `ties` (an index drawn among the
// tied, or the first of them).
int argmax(std::span<const double> values, ChoiceTies ties, Random& random);

}  // namespace tooluse::learning
