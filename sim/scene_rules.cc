#include "sim/scene_rules.h"

#include <algorithm>
#include <cmath>

#include "sim/kinematics.h"

namespace tooluse::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

void place_stick(const SceneStick& def, StickFrame& s) {
  if (def.bend_at >= 1) {
    s.end = far_end(s.handle, s.angle, def.length);
    s.bend = s.end;
    return;
  }
  const double a = kPi * s.angle;
  s.bend = {s.handle.x + std::cos(a) * def.length * def.bend_at,
            s.handle.y + std::sin(a) * def.length * def.bend_at};
  const double rest = def.length * (1.0 - def.bend_at);
  s.end = {s.bend.x + std::cos(a + kPi * def.bend_angle) * rest,
           s.bend.y + std::sin(a + kPi * def.bend_angle) * rest};
}

bool moves(const SceneObject& o, const SceneStick& s) {
  return std::any_of(o.moved_by.begin(), o.moved_by.end(),
                     [&](const std::string& k) { return k == "any" || k == s.end; });
}

int catching_stick(const SceneDef& scene, int object, Vec2 position,
                   const std::vector<StickFrame>& sticks) {
  const SceneObject& def = scene.objects[object];
  const double r2 = def.catch_radius * def.catch_radius;
  for (std::size_t k = 0; k < sticks.size(); ++k) {
    if (moves(def, scene.sticks[k]) && squared_norm(sticks[k].end - position) < r2) {
      return static_cast<int>(k);
    }
  }
  return -1;
}

void walk(const SceneObject& def, Vec2& p, SceneRandom& random) {
  const double dx = random.gaussian();
  const double dy = random.gaussian();
  p = {p.x + def.walk_sigma * dx, p.y + def.walk_sigma * dy};
  if (def.walk_bounded) p = {def.walk_x.clip(p.x), def.walk_y.clip(p.y)};
}

void joint_targets(const SceneArm& arm, const double* row, std::vector<double>& joints) {
  const int links = arm.links();
  joints.resize(links);
  for (int j = 0; j < links; ++j) {
    double c = row[j];
    if (!arm.joint_offsets.empty()) c += arm.joint_offsets[j];
    joints[j] = std::clamp(c, -1.0, 1.0);
  }
  for (int j : arm.fixed_joints) joints[j] = 0.0;
}

double gripper_state(const SceneArm& arm, const double* row) {
  return arm.gripper ? (std::clamp(row[arm.links()], -1.0, 1.0) >= 0 ? 1.0 : -1.0) : 1.0;
}

}  // namespace tooluse::sim
