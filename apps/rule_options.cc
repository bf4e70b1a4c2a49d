#include "apps/rule_options.h"

#include <charconv>
#include <cmath>

namespace tooluse::apps {

namespace {

// CLI11 would read "nan" and "inf" and print its own conversion error for
// "abc"; the floor is a finite number >= 0.
CLI::Validator floor_validator() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        double v = 0;
        const char* end = value.data() + value.size();
        const auto [ptr, ec] = std::from_chars(value.data(), end, v);
        if (!value.empty() && ec == std::errc() && ptr == end && std::isfinite(v) && v >= 0) {
          return "";
        }
        if (ec == std::errc::result_out_of_range) {
          return "'" + value + "' is out of the range of a double";
        }
        return "the competence floor is a finite number >= 0, got '" + value + "'";
      },
      "FLOOR");
}

// "" would mean "the profile's", silently: an option given is given a name.
CLI::Validator name_validator() {
  return CLI::Validator(
      [](std::string& value) -> std::string { return value.empty() ? "a name is needed" : ""; },
      "NAME");
}

}  // namespace

void add_rule_options(CLI::App& command, learning::RuleOptions& r) {
  command
      .add_option("--learning-rule", r.learning_rule,
                  "which modules learn from a trial: informative, chain or all (default: the "
                  "profile's)")
      ->check(name_validator());
  command
      .add_option("--interest", r.interest,
                  "module interest measure: progress or deviation (default: the profile's)")
      ->check(name_validator());
  command
      .add_option("--neighbour-ties", r.neighbour_ties,
                  "which copy of a repeated outcome a nearest-neighbour inverse takes: oldest "
                  "or rebuild (default: the profile's)")
      ->check(name_validator());
  command
      .add_option("--choice-ties", r.choice_ties,
                  "argmax ties of the module and tool choices: random or first (default: the "
                  "profile's)")
      ->check(name_validator());
  command
      .add_option("--motor-clip", r.motor_clip,
                  "where a noisy motor command is clipped to [-1,1]: inverse (the model stores "
                  "it clipped) or execution (stored as produced) (default: the profile's)")
      ->check(name_validator());
  command
      .add_option("--competence-floor", r.competence_floor,
                  "the deviation measure's distance floor in -max(floor, d)/D (default: the "
                  "profile's)")
      ->check(floor_validator());
}

std::vector<std::string> rule_arguments(const learning::RuleOptions& r) {
  std::vector<std::string> args;
  auto add = [&](const char* option, const std::string& value) {
    if (!value.empty()) args.insert(args.end(), {option, value});
  };
  add("--learning-rule", r.learning_rule);
  add("--interest", r.interest);
  add("--neighbour-ties", r.neighbour_ties);
  add("--choice-ties", r.choice_ties);
  add("--motor-clip", r.motor_clip);
  if (r.competence_floor) {
    char text[32];
    // The shortest text that reads back as the same double.
    const auto end = std::to_chars(text, text + sizeof text, *r.competence_floor).ptr;
    add("--competence-floor", std::string(text, end));
  }
  return args;
}

}  // namespace tooluse::apps
