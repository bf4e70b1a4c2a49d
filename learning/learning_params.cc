#include "learning/learning_params.h"

#include "core/error.h"
#include "core/toml_reader.h"

namespace tooluse::learning {

LearningRule parse_learning_rule(std::string_view name) {
  if (name == "informative") return LearningRule::informative;
  if (name == "chain") return LearningRule::chain;
  throw core::InputError("unknown learning rule '" + std::string(name) +
                         "' (known: informative, chain)");
}

std::string_view to_string(LearningRule r) {
  return r == LearningRule::informative ? "informative" : "chain";
}

LearningParams read_learning_params(const sim::Profile& profile) {
  core::TableReader t(profile.learning(), profile.source, "learning");
  LearningParams p;
  const std::string rule = t.string("rule");
  try {
    p.rule = parse_learning_rule(rule);
  } catch (const core::InputError& e) {
    t.fail("rule", e.what());
  }
  const std::string interest = t.string("interest");
  try {
    p.interest = parse_interest_measure(interest);
  } catch (const core::InputError& e) {
    t.fail("interest", e.what());
  }
  p.progress_window = static_cast<int>(t.integer_in("progress_window", 1, 100000000));
  p.deviation_window = static_cast<int>(t.integer_in("deviation_window", 1, 100000000));
  t.finish();
  return p;
}

}  // namespace tooluse::learning
