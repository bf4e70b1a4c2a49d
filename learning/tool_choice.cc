#include "learning/tool_choice.h"

#include <limits>

namespace tooluse::learning {

std::string_view to_string(ToolChoice c) {
  return c == ToolChoice::interest ? "interest" : "competence";
}

namespace {

double competence_near(const Module& m, std::span<const double> point) {
  auto d = m.model.nearest_output_distance(point);
  return d ? -*d : -std::numeric_limits<double>::infinity();
}

}  // namespace

int choose_tool(ToolChoice choice, const Module& stick1, const Module& stick2,
                std::span<const double> point, Random& random) {
  double a, b;
  if (choice == ToolChoice::interest) {
    if (random.uniform01() < kToolEpsilon) return random.index(2);
    a = stick1.interest->local_interest(point);
    b = stick2.interest->local_interest(point);
  } else {
    a = competence_near(stick1, point);
    b = competence_near(stick2, point);
  }
  if (a == b) return random.index(2);
  return a > b ? 0 : 1;
}

}  // namespace tooluse::learning
