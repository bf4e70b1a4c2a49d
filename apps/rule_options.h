#pragma once
// The learning-rule options shared by `tooluse run` and `tooluse sweep`
// (--learning-rule, --interest, --neighbour-ties, --choice-ties,
// --motor-clip, --competence-floor): unset, each takes the profile's
// [learning] default.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "learning/agents/learning_params.h"

namespace tooluse::apps {

void add_rule_options(CLI::App& command, learning::RuleOptions& rules);
// The options that re-create `rules` on a command line (the set ones only).
std::vector<std::string> rule_arguments(const learning::RuleOptions& rules);

}  // namespace tooluse::apps
