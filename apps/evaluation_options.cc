#include "apps/evaluation_options.h"

#include "core/error.h"

namespace tooluse::apps {

void add_evaluation_options(CLI::App& command, EvaluationTexts& texts,
                            const std::string& at_option) {
  const bool required = at_option == "--at";
  auto* at = command.add_option(
      at_option, texts.at,
      "competence on test goals after these main iterations (0: after the bootstrap), e.g. "
      "0,25000,50000: competence.csv (docs/competence.md)");
  if (required) at->required();
  command.add_option("--goals", texts.goals,
                     "the goal sets, comma-separated: shipped names (hand, object) or files "
                     "(docs/competence.md); default: the shipped sets the condition can be asked");
  command.add_option("--answer", texts.answer,
                     "how goals are answered, comma-separated: exploit (the learner's own models, "
                     "the default), dataset (every iteration the trial made), or both");
}

std::optional<learning::EvaluationPlan> evaluation_plan(const EvaluationTexts& texts,
                                                        const std::string& at_option) {
  if (texts.at.empty()) {
    if (!texts.goals.empty()) throw core::InputError("--goals needs " + at_option);
    if (!texts.answer.empty()) throw core::InputError("--answer needs " + at_option);
    return std::nullopt;
  }
  learning::EvaluationPlan plan;
  plan.option = at_option;
  plan.at = learning::parse_checkpoints(texts.at, at_option);
  if (!texts.goals.empty()) plan.sets = learning::load_goal_sets(texts.goals);
  if (!texts.answer.empty()) plan.rules = learning::parse_answer_rules(texts.answer);
  return plan;
}

std::vector<std::string> evaluation_arguments(const EvaluationTexts& texts,
                                              const std::string& at_option) {
  std::vector<std::string> args;
  if (texts.at.empty()) return args;
  args.insert(args.end(), {at_option, texts.at});
  if (!texts.goals.empty()) args.insert(args.end(), {"--goals", texts.goals});
  if (!texts.answer.empty()) args.insert(args.end(), {"--answer", texts.answer});
  return args;
}

}  // namespace tooluse::apps
