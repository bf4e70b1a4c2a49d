#pragma once
// Exploration of a space (docs/model.md §6): reached cells / total cells, cumulative
// over every trial of the run. hand, stick1, stick2: the 2-D positions at
// the profile's exploration steps (a sample step's from the sensory vector,
// the last step's from the final state); object: the final position; all
// clipped to their sensory bounds, on a 100 x 100 grid over [-2,2]^2;
// boxes: the ids 1..10 reached ("no box" is not a cell).
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sim/outcome.h"
#include "sim/profile.h"
#include "sim/sensory.h"

namespace tooluse::learning {

class ExplorationMeasure {
 public:
  static constexpr int kSpaces = 5;  // hand, stick1, stick2, object, boxes
  static constexpr int kGrid = 100;
  static constexpr double kGridMin = -2.0;
  static constexpr double kCell = 0.04;
  static const std::array<std::string, kSpaces>& names();

  // `steps`: the counted steps, each a sample step of the profile or its
  // last step (LearningParams::exploration_steps, validated there).
  ExplorationMeasure(const sim::EnvironmentDef& env, const sim::SensoryLayout& layout,
                     const std::vector<int>& steps);
  void observe(const sim::FinalState& final, std::span<const double> sensory);
  int cells(int space) const { return counts_[space]; }
  int total(int space) const { return static_cast<int>(reached_[space].size()); }
  // The grid cell of a coordinate: trunc((v - min)/0.04), clipped to the grid.
  static int cell(double v);

 private:
  void mark(int space, int index);
  // Per counted sample step, the sensory columns of hand x, y, stick 1's
  // far end x, y and stick 2's; the last step reads the final state.
  std::vector<std::array<int, 6>> columns_;
  bool final_ = false;
  sim::Interval hand_, stick_x_, stick_y_, sphere_;
  std::array<std::vector<std::uint8_t>, kSpaces> reached_;
  std::array<int, kSpaces> counts_{};
};

}  // namespace tooluse::learning
