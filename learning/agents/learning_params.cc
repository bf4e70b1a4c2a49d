#include "learning/agents/learning_params.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/named_values.h"
#include "core/toml_reader.h"

namespace tooluse::learning {

namespace {

constexpr std::array<core::NamedValue<LearningRule>, 3> kRules = {{
    {"informative", LearningRule::informative},
    {"chain", LearningRule::chain},
    {"all", LearningRule::all},
}};

constexpr std::array<core::NamedValue<MotorClip>, 2> kClips = {{
    {"inverse", MotorClip::inverse},
    {"execution", MotorClip::execution},
}};

std::vector<int> read_exploration_steps(core::TableReader& t, const sim::EnvironmentDef& env) {
  const std::vector<int>& samples = env.sensory.sample_steps;
  const int last = env.dmp.steps - 1;
  std::vector<int> steps;
  for (std::int64_t s : t.integers("exploration_steps")) {
    const bool sampled = std::find(samples.begin(), samples.end(), s) != samples.end();
    if (!sampled && s != last) {
      std::string known;
      for (int k : samples) known += std::to_string(k) + ", ";
      t.fail("exploration_steps", "step " + std::to_string(s) + " is neither a sample step (" +
                                      known +
                                      "environment.sensory."
                                      "sample_steps) nor the last step (" +
                                      std::to_string(last) + ")");
    }
    if (!steps.empty() && s <= steps.back()) {
      t.fail("exploration_steps", "steps must be strictly increasing");
    }
    steps.push_back(static_cast<int>(s));
  }
  return steps;
}

}  // namespace

LearningRule parse_learning_rule(std::string_view name) {
  return core::parse_named<LearningRule>(kRules, name, "learning rule");
}

std::string_view to_string(LearningRule r) { return core::name_of<LearningRule>(kRules, r); }

MotorClip parse_motor_clip(std::string_view name) {
  return core::parse_named<MotorClip>(kClips, name, "motor clip rule");
}

std::string_view to_string(MotorClip c) { return core::name_of<MotorClip>(kClips, c); }

LearningParams read_learning_params(const sim::Profile& profile) {
  core::TableReader t(profile.learning(), profile.source, "learning");
  LearningParams p;
  p.rule = t.named("rule", parse_learning_rule);
  p.interest = t.named("interest", parse_interest_measure);
  p.progress_window = static_cast<int>(t.integer_in("progress_window", 1, 100000000));
  p.deviation_window = static_cast<int>(t.integer_in("deviation_window", 1, 100000000));
  p.competence_floor = t.non_negative("competence_floor");
  p.neighbour_ties = t.named("neighbour_ties", parse_neighbour_ties);
  p.choice_ties = t.named("choice_ties", parse_choice_ties);
  p.motor_clip = t.named("motor_clip", parse_motor_clip);
  p.exploration_steps = read_exploration_steps(t, profile.environment);
  t.finish();
  return p;
}

void validate(const RuleOptions& o) {
  if (!o.learning_rule.empty()) parse_learning_rule(o.learning_rule);
  if (!o.interest.empty()) parse_interest_measure(o.interest);
  if (!o.neighbour_ties.empty()) parse_neighbour_ties(o.neighbour_ties);
  if (!o.choice_ties.empty()) parse_choice_ties(o.choice_ties);
  if (!o.motor_clip.empty()) parse_motor_clip(o.motor_clip);
  if (o.competence_floor && !(std::isfinite(*o.competence_floor) && *o.competence_floor >= 0)) {
    std::ostringstream m;
    m << "--competence-floor must be a finite number >= 0 (got " << *o.competence_floor << ")";
    throw core::InputError(m.str());
  }
}

LearningParams resolve_learning_params(const sim::Profile& profile, RuleOptions& o) {
  validate(o);
  LearningParams p = read_learning_params(profile);
  auto resolve = [](std::string& option, auto& value, auto parse) {
    if (option.empty()) {
      option = std::string(to_string(value));
    } else {
      value = parse(option);
    }
  };
  resolve(o.learning_rule, p.rule, parse_learning_rule);
  resolve(o.interest, p.interest, parse_interest_measure);
  resolve(o.neighbour_ties, p.neighbour_ties, parse_neighbour_ties);
  resolve(o.choice_ties, p.choice_ties, parse_choice_ties);
  resolve(o.motor_clip, p.motor_clip, parse_motor_clip);
  if (o.competence_floor) {
    if (p.interest != InterestMeasure::deviation) {
      throw core::InputError(
          "--competence-floor applies to the deviation interest measure only (the interest "
          "measure in force is " +
          std::string(to_string(p.interest)) + ")");
    }
    p.competence_floor = *o.competence_floor;
  } else {
    o.competence_floor = p.competence_floor;
  }
  return p;
}

}  // namespace tooluse::learning
