#include "sim/scene_engine.h"

#include <algorithm>
#include <cmath>

#include "sim/kinematics.h"
#include "sim/scene_rules.h"

namespace tooluse::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

SceneEngine::SceneEngine(const SceneDef& scene, int steps, std::uint64_t seed)
    : scene_(scene), readout_(scene, steps), random_(seed) {}

void SceneEngine::run(std::span<const double> commands, bool record_states, Outcome& out) {
  const SceneArm& arm = scene_.arm;
  const int links = arm.links();
  const int dofs = arm.dofs();
  const int steps = static_cast<int>(commands.size()) / dofs;

  // The rest.
  joints_.assign(links, 0.0);
  points_.assign(links + 1, arm.base);
  sticks_.resize(scene_.sticks.size());
  for (std::size_t i = 0; i < sticks_.size(); ++i) {
    StickFrame& s = sticks_[i];
    s.handle = scene_.sticks[i].handle;
    s.angle = scene_.sticks[i].angle;
    s.held = false;
    place_stick(scene_.sticks[i], s);
  }
  objects_.resize(scene_.objects.size());
  caught_by_.assign(scene_.objects.size(), -1);
  for (std::size_t i = 0; i < objects_.size(); ++i) objects_[i] = scene_.objects[i].rest;

  auto arm_points = [&]() {
    // The classic kinematics (sim/kinematics.cc) for any number of links.
    double a = arm.base_angle;
    for (int j = 0; j < links; ++j) {
      a += joints_[j];
      const double l = arm.link_lengths[j];
      points_[j + 1] = {points_[j].x + l * std::cos(kPi * a), points_[j].y + l * std::sin(kPi * a)};
    }
    return wrap_angle(a);
  };
  arm_points();
  gripper_state_ = 0;
  out.frames.clear();
  auto record = [&]() {
    out.frames.push_back({points_, gripper_state_, sticks_, objects_});
  };
  if (record_states) record();

  double previous_gripper = 0;  // before step 0: no grasp or release at step 0
  readout_.start();
  for (int t = 0; t < steps; ++t) {
    const double* row = &commands[static_cast<std::size_t>(t) * dofs];
    joint_targets(arm, row, joints_);
    const double gripper = gripper_state(arm, row);
    const double change = arm.gripper ? (previous_gripper - gripper) / 2 : 0.0;
    const double hand_angle = arm_points();
    const Vec2 hand = points_[links];

    for (std::size_t i = 0; i < sticks_.size(); ++i) {
      const SceneStick& def = scene_.sticks[i];
      StickFrame& s = sticks_[i];
      auto follow = [&]() {
        s.handle = hand;
        s.angle = hand_angle;
        if (def.angle_noise > 0) s.angle = wrap_angle(hand_angle + def.angle_noise * random_.gaussian());
        place_stick(def, s);
      };
      if (!s.held) {
        if (change == 1 && squared_norm(hand - s.handle) < def.grasp_tolerance * def.grasp_tolerance) {
          s.held = true;
          follow();
        }
      } else if (change == 0) {
        follow();
      } else {
        s.held = false;  // released: it stays where it was at the previous step
      }
    }

    for (std::size_t i = 0; i < objects_.size(); ++i) {
      const SceneObject& def = scene_.objects[i];
      if (def.walks()) {
        walk(def, objects_[i], random_);
        continue;
      }
      if (!def.movable()) continue;
      int& by = caught_by_[i];
      if (by < 0) by = catching_stick(scene_, static_cast<int>(i), objects_[i], sticks_);
      if (by >= 0) objects_[i] = sticks_[by].end;
    }

    gripper_state_ = gripper;
    previous_gripper = gripper;
    if (readout_.samples_at(t)) readout_.sample(hand, gripper, sticks_, objects_, random_);
    if (record_states) record();
  }
  readout_.finish(points_[links], sticks_, objects_, out);
}

SceneFrame scene_rest_frame(const SceneDef& scene) {
  SceneEngine engine(scene, 0);
  Outcome o;
  engine.run({}, true, o);
  return o.frames.front();
}

std::vector<std::string> scene_final_column_names(const SceneDef& scene) {
  std::vector<std::string> names = {"final_hand_x", "final_hand_y"};
  for (const SceneStick& s : scene.sticks) {
    names.push_back("final_" + s.name + "_x");
    names.push_back("final_" + s.name + "_y");
  }
  for (const SceneObject& o : scene.objects) {
    names.push_back("final_" + o.name + "_x");
    names.push_back("final_" + o.name + "_y");
  }
  names.push_back("held");
  if (scene.boxes.object >= 0) names.push_back("box");
  return names;
}

}  // namespace tooluse::sim
