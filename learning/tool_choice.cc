#include "learning/tool_choice.h"

#include <array>
#include <limits>

#include "learning/module_choice.h"

namespace tooluse::learning {

std::string_view to_string(ToolChoice c) {
  switch (c) {
    case ToolChoice::interest:
      return "interest";
    case ToolChoice::competence:
      return "competence";
    case ToolChoice::global_interest:
      return "global-interest";
    case ToolChoice::random:
      return "random";
  }
  return "?";
}

namespace {

double competence_near(const Module& m, std::span<const double> point) {
  auto d = m.model.nearest_output_distance(point);
  return d ? -*d : -std::numeric_limits<double>::infinity();
}

}  // namespace

int choose_tool(ToolChoice choice, ChoiceTies ties, const Module& stick1, const Module& stick2,
                std::span<const double> point, Random& random) {
  std::array<double, 2> v;
  switch (choice) {
    case ToolChoice::random:
      return random.index(2);
    case ToolChoice::global_interest:
      if (random.uniform01() < kToolEpsilon) return random.index(2);
      v = {stick1.interest->interest(), stick2.interest->interest()};
      return choose_module(ModuleChoice::epsilon_prop, v, ties, random);
    case ToolChoice::interest:
      if (random.uniform01() < kToolEpsilon) return random.index(2);
      v = {stick1.interest->local_interest(point), stick2.interest->local_interest(point)};
      return argmax(v, ties, random);
    case ToolChoice::competence:
      v = {competence_near(stick1, point), competence_near(stick2, point)};
      return argmax(v, ties, random);
  }
  return 0;
}

}  // namespace tooluse::learning
