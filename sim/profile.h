#pragma once
// A profile: every number of the environment, parsed and validated once from
// assets/profiles/<name>.toml, then const (MuJoCo's model/data split: this is
// the model). The [learning] table is kept raw for the learning layer, which
// validates it; the simulator never reads it.
#include <toml++/toml.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "sim/box2d_settings.h"
#include "sim/scene.h"
#include "sim/vec2.h"

namespace tooluse::sim {

inline constexpr int kDofs = 4;  // joint 1, joint 2, joint 3, gripper
inline constexpr int kJoints = 3;
inline constexpr int kSticks = 2;

struct DmpDef {
  int basis_per_dof = 3;       // n Gaussian basis functions per DOF
  double weight_scale = 200;   // motor value in [-1,1] -> basis weight
  bool goal_in_motor = false;  // true: m[n*dofs + d] is the (unscaled) goal of DOF d
  double alpha_y = 25;
  double beta_y = 6.25;
  double alpha_x = 1;
  double tau = 1;
  double dt = 0.04;
  int steps = 50;  // output rows
  // Degrees of freedom: the arm's joints, then its gripper if it has one.
  // Four in the classic scene; a scene file's arm sets it.
  int dofs = kDofs;
  int motor_dims() const { return basis_per_dof * dofs + (goal_in_motor ? dofs : 0); }
};

struct ArmDef {
  Vec2 base;                // (0, 0)
  double base_angle = 0.5;  // units of pi; 0.5 = vertical
  std::array<double, kJoints> link_lengths{0.5, 0.3, 0.2};
  double reach() const { return link_lengths[0] + link_lengths[1] + link_lengths[2]; }
};

struct StickDef {
  double length = 0;
  Vec2 handle;           // at rest
  double angle = 0;      // at rest, units of pi
  Vec2 far_end() const;  // at rest
};

struct SphereDef {
  Vec2 rest{0, 1.2};
  double catch_radius = 0.1;  // a free sphere is caught when |end - sphere| < this
};

struct BoxesDef {
  double side = 0.2;          // closed squares
  std::vector<Vec2> centres;  // ids 1..N in this order
  double distance_cap = 0.3;  // d = min(cap, distance to nearest centre)
};

struct SensoryDef {
  std::vector<int> sample_steps;  // of 0..steps-1, increasing
  Interval hand;                  // hand x and y
  Interval gripper;
  Interval stick_x;  // far end x of either stick
  Interval stick_y;
  Interval sphere;  // final x and y
  Interval box_id;
  Interval box_distance;
};

struct EnvironmentDef {
  DmpDef dmp;
  ArmDef arm;
  double grasp_tolerance = 0.1;  // |hand - handle| < this when the gripper closes
  std::array<StickDef, kSticks> sticks;
  SphereDef sphere;
  BoxesDef boxes;
  SensoryDef sensory;
  Box2dSettings box2d;
};

struct Profile {
  std::string name;    // file stem: "paper", "cogsci2016", ...
  std::string source;  // the file it was read from
  // The classic scene's numbers (only the DMP's in another scene, which
  // the classic engines do not run).
  EnvironmentDef environment;
  // The scene as data: every profile's (the classic one's from scene_of_classic).
  SceneDef scene;
  std::shared_ptr<const toml::table> document;  // the whole file, for [learning]
  const toml::table& learning() const;          // the [learning] table
};

// Loads a profile by name (assets/profiles/<name>.toml) or by path (anything
// with a '/' or ending in ".toml"). Throws core::InputError naming the file,
// the line and the key on any unknown, missing, mistyped or impossible value.
std::shared_ptr<const Profile> load_profile(const std::string& name_or_path);

// Parses an already-read document (tests build profiles from strings).
std::shared_ptr<const Profile> parse_profile(std::shared_ptr<const toml::table> document,
                                             std::string source, std::string name);

// The assets folder: $TOOLUSE_ASSETS if set, else the default: the source
// tree's assets/, or the folder given to set_default_assets_dir.
std::string assets_dir();
// Replaces the default (not $TOOLUSE_ASSETS, which still wins): a copy
// installed away from the source tree (the Python module under a prefix)
// points it at the assets installed with it. Call before loading profiles.
void set_default_assets_dir(std::string dir);
// The profile names found in assets/profiles, sorted.
std::vector<std::string> known_profiles();

}  // namespace tooluse::sim
