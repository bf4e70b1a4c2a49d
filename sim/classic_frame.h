#pragma once
// A classic engine's state (SceneState: joint angles, sticks by handle and
// angle, the sphere) as the frame any scene's engine records (SceneFrame:
// the arm's points, each stick's far end, the objects), so that code that
// reads positions (the Python module's trajectories) has one shape of data
// for every scene.
#include "sim/outcome.h"

namespace tooluse::sim {

// The arm's points from the joints with the classic kinematics (as the
// renderer draws them), each stick's far end from its handle and angle, the
// sphere as the one object. A classic stick is straight: its bend is its end.
SceneFrame classic_frame(const EnvironmentDef& env, const SceneState& state);

}  // namespace tooluse::sim
