#include "learning/agents/module_choice.h"

#include <string>
#include <vector>

#include "core/error.h"

namespace tooluse::learning {

std::string_view to_string(ModuleChoice c) {
  switch (c) {
    case ModuleChoice::epsilon_prop:
      return "epsilon-prop";
    case ModuleChoice::epsilon_greedy:
      return "epsilon-greedy";
    case ModuleChoice::random:
      return "random";
  }
  return "?";
}

ModuleChoice parse_module_choice(std::string_view name) {
  for (ModuleChoice c : {ModuleChoice::epsilon_prop, ModuleChoice::epsilon_greedy,
                         ModuleChoice::random}) {
    if (to_string(c) == name) return c;
  }
  throw core::InputError("unknown module choice '" + std::string(name) +
                         "' (known: epsilon-prop, epsilon-greedy, random)");
}

int argmax(std::span<const double> values, ChoiceTies ties, Random& random) {
  std::vector<int> best;
  for (int k = 0; k < static_cast<int>(values.size()); ++k) {
    if (best.empty() || values[k] > values[best[0]]) {
      best.assign(1, k);
    } else if (values[k] == values[best[0]]) {
      best.push_back(k);
    }
  }
  if (best.size() == 1 || ties == ChoiceTies::first) return best[0];
  return best[random.index(static_cast<int>(best.size()))];
}

int choose_module(ModuleChoice choice, std::span<const double> interests, ChoiceTies ties,
                  Random& random, double epsilon) {
  const int n = static_cast<int>(interests.size());
  if (choice == ModuleChoice::random) return random.index(n);
  const double u = random.uniform01();
  if (choice == ModuleChoice::epsilon_prop) {
    double sum = 0;
    for (double i : interests) sum += i;
    if (u < epsilon || sum <= 0) return random.index(n);
    double x = random.uniform01() * sum;
    for (int k = 0; k < n; ++k) {
      if (x < interests[k]) return k;
      x -= interests[k];
    }
    // Rounding left x at the very end: the last module with interest.
    for (int k = n - 1; k >= 0; --k) {
      if (interests[k] > 0) return k;
    }
    return n - 1;
  }
  if (u < epsilon) return random.index(n);
  return argmax(interests, ties, random);
}

}  // namespace tooluse::learning
