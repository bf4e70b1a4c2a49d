#pragma once
// Behaviour of each iteration (docs/model.md §6), from the final positions as in the
// authors' analysis, counted per 100 iterations (the overlapping waves).
#include <array>

#include "sim/outcome.h"

namespace tooluse::learning {

enum class Behaviour { hand = 0, stick = 1, object = 2 };

// "object" if |sphere x| > 0.01, else "stick" if stick 1's far end x differs
// from -1.17 (stick 2's from 0.96) by more than 0.01, else "hand".
Behaviour classify_behaviour(const sim::FinalState& f);

class BehaviourMeasure {
 public:
  static constexpr int kWindow = 100;
  void observe(const sim::FinalState& f) { ++counts_[static_cast<int>(classify_behaviour(f))]; }
  const std::array<int, 3>& counts() const { return counts_; }
  void reset() { counts_ = {}; }

 private:
  std::array<int, 3> counts_{};
};

}  // namespace tooluse::learning
