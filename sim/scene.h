#pragma once
// A scene as data (docs/scenes.md): an arm of any number of links, any
// number of sticks whose far ends are of a kind, objects that the ends of
// some kinds catch, distractors on a random walk, immovable objects, boxes,
// and the sensory vector those elements give. One compiled model, like
// MuJoCo's: read and checked once from the profile, then const.
//
// The classic scene of the 2016 study (a 3-link arm, two sticks, one sphere
// that either stick catches, ten boxes) is a scene too: scene_of_classic()
// gives it, and the classic engines are its fast path.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/vec2.h"

namespace tooluse::core {
class TableReader;
}

namespace tooluse::sim {

struct EnvironmentDef;
struct DmpDef;

struct SceneArm {
  Vec2 base;
  double base_angle = 0.5;  // units of pi; 0.5 = vertical
  std::vector<double> link_lengths;
  bool gripper = true;            // a last DOF, closed when its command is < 0
  double grasp_tolerance = 0.1;   // the default of its sticks
  std::vector<int> fixed_joints;  // 0-based: their command is 0 whatever the DMP says
  std::vector<double> joint_offsets;  // added to each joint's command before the clip
  int links() const { return static_cast<int>(link_lengths.size()); }
  int dofs() const { return links() + (gripper ? 1 : 0); }
};

struct SceneStick {
  std::string name;            // "stick1", ...: its sensory space and columns
  std::string end = "any";     // the kind of its far end
  double length = 0;
  Vec2 handle;                 // at rest
  double angle = 0;            // at rest, units of pi
  double grasp_tolerance = 0;  // |hand - handle| < this as the gripper closes
  double angle_noise = 0;      // sigma (units of pi) added to its angle at each held step
  double bend_at = 1;          // fraction of the length where it is bent (1: straight)
  double bend_angle = 0;       // units of pi, the far part's turn
};

struct SceneObject {
  std::string name;                   // "magnetic1", "cat", ...
  std::string space;                  // its sensory space (its name, "object" for the sphere)
  Vec2 rest;
  std::vector<std::string> moved_by;  // stick end kinds ("any": every stick); empty: never
  double catch_radius = 0;            // caught when |end - object| < this; 0: never
  double walk_sigma = 0;              // > 0: a Gaussian random walk, sigma per step
  bool walk_bounded = false;          // the walk is kept in walk_box (clamped)
  Interval walk_x, walk_y;
  std::string shape = "square";       // drawn as: square | disc
  bool movable() const { return !moved_by.empty() && catch_radius > 0; }
  bool walks() const { return walk_sigma > 0; }
};

struct SceneBoxes {
  double side = 0.2;
  double distance_cap = 0.3;
  std::vector<Vec2> centres;  // ids 1..N
  int object = -1;            // the index of the object they hold; -1: no boxes
};

// What the sensory vector holds: channels sampled at the sample steps
// (grouped by channel: a channel's samples are consecutive), then values at
// the end of the movement.
struct SceneSensory {
  std::vector<int> sample_steps;
  bool sample_hand = true, sample_gripper = true, sample_sticks = true, sample_objects = true;
  bool end_objects = false, end_boxes = false;
  Interval hand, gripper, stick_x, stick_y, object, box_id, box_distance;
  double uniform_noise = 0;  // U[0, this) added to every sampled value
};

struct SceneDef {
  SceneArm arm;
  std::vector<SceneStick> sticks;
  std::vector<SceneObject> objects;
  SceneBoxes boxes;
  SceneSensory sensory;
  // Which engine runs it: the classic analytic and Box2D engines, or the
  // scene engine (every element kind, analytic).
  bool classic = false;
  bool random() const;  // it draws: a walk, a noisy stick or sensory noise
};

// The classic scene as data, with the classic names: spaces hand, stick1,
// stick2, object, boxes; columns as SensoryLayout's.
SceneDef scene_of_classic(const EnvironmentDef& env);

// Reads a scene from a profile's [environment] table (any element but the
// classic [environment.sphere]); `dmp` gets the arm's DOFs.
SceneDef read_scene(core::TableReader& env, DmpDef& dmp);

}  // namespace tooluse::sim
