#pragma once
// What the sensors read of the scene at rest, as if nothing moved: the arm,
// the sticks and the objects where the profile puts them, the gripper at 0
// as before step 0. Without sensory noise and without a draw from the
// scene's random stream, so that asking for it changes nothing. (A zero
// motor vector is not the rest: it is a movement, the DMP's own, and its
// vector differs.)
#include "sim/outcome.h"
#include "sim/scene.h"

namespace tooluse::sim {

// What the sensors read of `rest`, the scene's rest frame (scene_rest_frame,
// or the classic rest state as a frame: classic_frame), held through the
// movement: out.sensory, the vector in the scene's layout
// (SensoryLayout(scene)), clipped to its bounds; out.final_columns, the
// final-state columns (scene_final_column_names' order, which is the
// classic ten's in the classic scene); out.frames, {rest}. `steps`: the
// profile's movement steps (which of the sample steps exist).
Outcome rest_outcome(const SceneDef& scene, const SceneFrame& rest, int steps);

}  // namespace tooluse::sim
