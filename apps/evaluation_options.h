#pragma once
// The options of competence on test goals (docs/competence.md), shared by
// `tooluse run`, `tooluse sweep` (--evaluate-at) and `tooluse evaluate`
// (--at): the checkpoints, the goal sets (--goals, default: the shipped
// ones) and the answer rule (--answer exploit|dataset).
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "learning/evaluation/competence_evaluation.h"

namespace tooluse::apps {

struct EvaluationTexts {
  std::string at;      // as given: "0,25000,50000"; empty: no evaluation
  std::string goals;   // "object,mine.toml"; empty: the shipped sets
  std::string answer;  // empty: exploit
};

// `at_option`: "--evaluate-at" (run, sweep) or "--at" (evaluate, where it
// is required).
void add_evaluation_options(CLI::App& command, EvaluationTexts& texts, const std::string& at_option);
// The plan, or none without checkpoints; InputError on a bad value, or on
// --goals or --answer without checkpoints.
std::optional<learning::EvaluationPlan> evaluation_plan(const EvaluationTexts& texts,
                                                        const std::string& at_option);
// The options that give the same plan again (the set ones only).
std::vector<std::string> evaluation_arguments(const EvaluationTexts& texts,
                                              const std::string& at_option);

}  // namespace tooluse::apps
