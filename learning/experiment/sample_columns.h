#pragma once
// The names of samples.npy's columns (docs/run-outputs.md), which the run
// folder writes beside it as samples.columns.txt, one name a line: numpy's
// array has no column names, and the layout depends on the profile (its
// sample steps name the sensory columns) and on the condition (the
// dimensions of the tool choice's point).
#include <filesystem>
#include <string>
#include <vector>

#include "sim/sensory.h"

namespace tooluse::learning {

inline constexpr const char* kSampleColumnsName = "samples.columns.txt";

// phase, iteration, module, tool; m0..m11 (sim/motor_columns.h); the
// sensory columns as `tooluse execute --header` names them (hand_x_12, ...,
// box_distance); the goal g0..g24 (the babbling module's output dimensions
// first, so numbered, not named after sensory columns); the point the tool
// was chosen for: tool_goal_x, tool_goal_y (tool_goal_1..n when the space
// is not a plane, as tool_choices.csv's goal_1..n).
std::vector<std::string> sample_columns(const sim::SensoryLayout& layout, int motor_dims,
                                        int choice_dims);

// Writes them, one a line, to `path` (whole or not at all).
void write_sample_columns(const std::filesystem::path& path,
                          const std::vector<std::string>& columns);

}  // namespace tooluse::learning
