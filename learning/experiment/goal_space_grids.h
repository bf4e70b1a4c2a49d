#pragma once
// The exploration grids of a condition's goal spaces beyond the study's five
// (hand, stick1, stick2, object, boxes: ExplorationMeasure): every space a
// module babbles in (each hierarchy module's output, a flat condition's
// goal space) whose name is not one of the five, then any other space the
// architecture file declares a grid for ([grids.<space>]), each with the
// file's grid or the default rule (learning/experiment/space_grid.h).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "learning/agents/condition.h"
#include "learning/experiment/space_grid.h"
#include "learning/models/space.h"
#include "sim/sensory.h"

namespace tooluse::learning {

struct GoalSpaceGrid {
  SpaceDef space;
  SpaceGrid grid;
};

// Checks the declared grids against the layout, with file:line: a space the
// file can name, a cell count for one or every dimension, [min, max] bounds
// for every dimension, at most SpaceGrid::kMaxCells cells, and none of the
// study's five (their grids are fixed).
// `study_spaces`: the classic scene, whose five have grids of their own;
// in any other scene every element's space (the layout's spaces, in order)
// comes first, by the default rule, then the condition's.
std::vector<GoalSpaceGrid> goal_space_grids(const Condition& condition,
                                            const sim::SensoryLayout& layout, int motor_dims,
                                            bool study_spaces = true);

// config.json's "exploration_grids": per grid its space, cells per
// dimension and bounds.
nlohmann::json to_json(const std::vector<GoalSpaceGrid>& grids);

}  // namespace tooluse::learning
