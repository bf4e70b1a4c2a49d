#pragma once
// The rules of a scene that do not depend on how the arm moves (docs/scenes.md),
// shared by its analytic and Box2D engines: where a stick's far end is, which
// stick ends move an object, a distractor's step, the joint commands.
#include <span>
#include <vector>

#include "sim/outcome.h"
#include "sim/scene.h"
#include "sim/scene_random.h"

namespace tooluse::sim {

// The far end (and bend) of a stick held or lying at (s.handle, s.angle):
// straight, or bent at a fraction of its length (the far part turned by
// bend_angle).
void place_stick(const SceneStick& def, StickFrame& s);

// Whether the far end of `stick` is of a kind that moves `object`.
bool moves(const SceneObject& object, const SceneStick& stick);

// Of the sticks whose ends move `object`, the first whose end is within its
// catch radius of `position`; -1 if none.
int catching_stick(const SceneDef& scene, int object, Vec2 position,
                   const std::vector<StickFrame>& sticks);

// One step of a distractor's Gaussian walk (two draws, x then y), kept in
// its box if it has one.
void walk(const SceneObject& def, Vec2& position, SceneRandom& random);

// The joint targets of one command row (units of pi): offset, clipped to
// [-1, 1], fixed joints at 0.
void joint_targets(const SceneArm& arm, const double* row, std::vector<double>& joints);

// The gripper's state at a row: +1 open, -1 closed; always open without a gripper.
double gripper_state(const SceneArm& arm, const double* row);

}  // namespace tooluse::sim
