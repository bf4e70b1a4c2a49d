#include "learning/experiment/behaviour_measure.h"

#include <cmath>

namespace tooluse::learning {

Behaviour classify_behaviour(const sim::FinalState& f) {
  if (std::abs(f.sphere.x) > 0.01) return Behaviour::object;
  if (std::abs(f.stick_ends[0].x - -1.17) > 0.01 || std::abs(f.stick_ends[1].x - 0.96) > 0.01) {
    return Behaviour::stick;
  }
  return Behaviour::hand;
}

}  // namespace tooluse::learning
