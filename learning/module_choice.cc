#include "learning/module_choice.h"

#include <vector>

namespace tooluse::learning {

std::string_view to_string(ModuleChoice c) {
  switch (c) {
    case ModuleChoice::epsilon_prop: return "epsilon-prop";
    case ModuleChoice::epsilon_greedy: return "epsilon-greedy";
    case ModuleChoice::random: return "random";
  }
  return "?";
}

int choose_module(ModuleChoice choice, std::span<const double> interests, Random& random) {
  const int n = static_cast<int>(interests.size());
  if (choice == ModuleChoice::random) return random.index(n);
  const double u = random.uniform01();
  if (choice == ModuleChoice::epsilon_prop) {
    double sum = 0;
    for (double i : interests) sum += i;
    if (u < kModuleEpsilon || sum <= 0) return random.index(n);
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
  if (u < kModuleEpsilon) return random.index(n);
  std::vector<int> best;
  for (int k = 0; k < n; ++k) {
    if (best.empty() || interests[k] > interests[best[0]]) {
      best.assign(1, k);
    } else if (interests[k] == interests[best[0]]) {
      best.push_back(k);
    }
  }
  return best.size() == 1 ? best[0] : best[random.index(static_cast<int>(best.size()))];
}

}  // namespace tooluse::learning
