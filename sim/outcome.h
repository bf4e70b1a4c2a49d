#pragma once
// What an execution returns (docs/model.md §2.6): the sensory vector, the true final
// state and, on request, the state of every step for rendering.
#include <array>
#include <string_view>
#include <vector>

#include "sim/kinematics.h"

namespace tooluse::sim {

struct StickState {
  Vec2 handle;
  double angle = 0;  // units of pi
  bool held = false;
};

// The scene at one instant (the rest state, or after a movement step).
struct SceneState {
  JointAngles joints{};  // relative joint positions of the arm, units of pi
  double gripper = 0;    // +1 open, -1 closed, 0 before step 0
  std::array<StickState, kSticks> sticks;
  Vec2 sphere;
  double sphere_angle = 0;   // radians, physical contact mode only
  int sphere_caught_by = 0;  // 0 free, 1 stick 1, 2 stick 2 (rule of docs/model.md §2.4)
};

// The 10 final-state columns of `tooluse execute --final-state`.
struct FinalState {
  Vec2 hand;
  std::array<Vec2, kSticks> stick_ends;
  Vec2 sphere;
  int held = 0;  // 0 none, 1 stick 1, 2 stick 2, 3 both
  int box = 0;   // id of the first box holding the sphere, 0 if none
};
inline constexpr int kFinalStateColumns = 10;

// A stick at one instant, in any scene.
struct StickFrame {
  Vec2 handle;
  double angle = 0;  // units of pi
  Vec2 end;          // its far end
  Vec2 bend;         // where it is bent (its far end if straight)
  bool held = false;
};

// Any scene at one instant (the scene engine's; the classic engines fill
// SceneState).
struct SceneFrame {
  std::vector<Vec2> arm;  // base, each joint, the hand
  double gripper = 0;     // +1 open, -1 closed, 0 before step 0
  std::vector<StickFrame> sticks;
  std::vector<Vec2> objects;
};

struct Outcome {
  std::vector<double> sensory;  // the clipped sensory vector (25 values in the classic scene)
  FinalState final;             // the classic scene's
  std::vector<SceneState> states;  // empty, or the rest state then one per step (classic)
  // Any other scene's: its final-state columns (scene_final_column_names)
  // and, on request, its frames (the rest, then one per step).
  std::vector<double> final_columns;
  std::vector<SceneFrame> frames;
};

// The scene before step 0, as the profile describes it.
SceneState rest_state(const EnvironmentDef& env);

// The final-state columns in their documented order.
std::array<double, kFinalStateColumns> final_state_columns(const FinalState& f);
// Their names, in the same order ("final_hand_x", ..., "held", "box"): the
// header of `tooluse execute --final-state` and the Python module's final_names.
const std::array<std::string_view, kFinalStateColumns>& final_state_column_names();

}  // namespace tooluse::sim
