#include "learning/interest/competence.h"

#include <algorithm>
#include <cmath>

#include "learning/models/space.h"

namespace tooluse::learning {

double floored_competence(std::span<const double> goal, std::span<const double> reached,
                          double diagonal, double floor) {
  return -std::max(floor, distance(goal, reached)) / diagonal;
}

double plain_competence(std::span<const double> goal, std::span<const double> reached,
                        double diagonal) {
  return -distance(goal, reached) / diagonal;
}

double sagg_competence(std::span<const double> goal, std::span<const double> reached) {
  return std::exp(-10.0 * distance(goal, reached));
}

double half_progress(std::span<const double> values) {
  const std::size_t n = values.size();
  if (n < 2) return 0;
  const std::size_t half = n / 2;
  double earlier = 0, later = 0;
  for (std::size_t i = 0; i < half; ++i) earlier += values[i];
  for (std::size_t i = half; i < n; ++i) later += values[i];
  return std::abs(later / double(n - half) - earlier / double(half));
}

}  // namespace tooluse::learning
