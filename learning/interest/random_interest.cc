#include "learning/interest/random_interest.h"

namespace tooluse::learning {

void RandomInterest::sample_goal(Random& random, std::vector<double>& goal) {
  random.uniform_in(space_.bounds, goal);
}

}  // namespace tooluse::learning
