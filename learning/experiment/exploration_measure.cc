#include "learning/experiment/exploration_measure.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace tooluse::learning {

const std::array<std::string, ExplorationMeasure::kSpaces>& ExplorationMeasure::names() {
  static const std::array<std::string, kSpaces> n = {"hand", "stick1", "stick2", "object", "boxes"};
  return n;
}

ExplorationMeasure::ExplorationMeasure(const sim::EnvironmentDef& env,
                                       const sim::SensoryLayout& layout,
                                       const std::vector<int>& steps)
    : hand_(env.sensory.hand),
      stick_x_(env.sensory.stick_x),
      stick_y_(env.sensory.stick_y),
      sphere_(env.sensory.sphere) {
  const std::vector<int>& sampled = env.sensory.sample_steps;
  for (int step : steps) {
    // The last step is the final state, also when it is a sample step: the
    // same values once clipped, and the measure as first specified.
    if (step == env.dmp.steps - 1) {
      final_ = true;
      continue;
    }
    const auto it = std::find(sampled.begin(), sampled.end(), step);
    assert(it != sampled.end());
    const int k = static_cast<int>(it - sampled.begin());
    using sim::Channel;
    columns_.push_back({layout.column(Channel::hand_x, k), layout.column(Channel::hand_y, k),
                        layout.column(Channel::stick1_x, k), layout.column(Channel::stick1_y, k),
                        layout.column(Channel::stick2_x, k), layout.column(Channel::stick2_y, k)});
  }
  for (int s = 0; s < 4; ++s) reached_[s].assign(kGrid * kGrid, 0);
  reached_[4].assign(env.boxes.centres.size(), 0);
}

int ExplorationMeasure::cell(double v) {
  const double c = std::trunc((v - kGridMin) / kCell);
  if (!(c >= 0)) return 0;  // NaN too: a cast of NaN to int is undefined
  return static_cast<int>(std::min(c, double(kGrid - 1)));
}

void ExplorationMeasure::mark(int space, int index) {
  std::uint8_t& r = reached_[space][index];
  if (!r) {
    r = 1;
    ++counts_[space];
  }
}

void ExplorationMeasure::observe(const sim::FinalState& f, std::span<const double> sensory) {
  auto grid = [](double x, double y) { return cell(x) * kGrid + cell(y); };
  // The sensory vector is clipped to the same bounds already.
  for (const auto& c : columns_) {
    for (int space = 0; space < 3; ++space) {
      mark(space, grid(sensory[c[2 * space]], sensory[c[2 * space + 1]]));
    }
  }
  if (final_) {
    mark(0, grid(hand_.clip(f.hand.x), hand_.clip(f.hand.y)));
    for (int i = 0; i < 2; ++i) {
      mark(1 + i, grid(stick_x_.clip(f.stick_ends[i].x), stick_y_.clip(f.stick_ends[i].y)));
    }
  }
  mark(3, grid(sphere_.clip(f.sphere.x), sphere_.clip(f.sphere.y)));
  if (f.box >= 1 && f.box <= total(4)) mark(4, f.box - 1);
}

}  // namespace tooluse::learning
