#include "sim/scene_engine.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "sim/kinematics.h"

namespace tooluse::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The far end of a stick held or lying at (handle, angle): straight, or bent
// at a fraction of its length (the far part turned by bend_angle).
void place(const SceneStick& def, StickFrame& s) {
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

}  // namespace

SceneEngine::SceneEngine(const SceneDef& scene, int steps, std::uint64_t seed)
    : scene_(scene), steps_(steps), layout_(scene), random_(seed) {
  sampled_.assign(steps, 0);
  for (int t : scene.sensory.sample_steps) {
    if (t < steps) sampled_[t] = 1;
  }
  samples_.resize(scene.sensory.sample_steps.size());
}

void SceneEngine::seed(std::uint64_t seed) {
  random_.seed(seed);
  normal_.reset();
}

std::string SceneEngine::random_state() const {
  std::ostringstream out;
  out << random_ << ' ' << normal_;
  return out.str();
}

void SceneEngine::set_random_state(const std::string& state) {
  std::istringstream in(state);
  std::mt19937_64 r;
  std::normal_distribution<double> n;
  in >> r >> n;
  if (!in) throw core::InputError("a scene's random state is malformed");
  random_ = r;
  normal_ = n;
}

void SceneEngine::run(std::span<const double> commands, bool record_states, Outcome& out) {
  const SceneArm& arm = scene_.arm;
  const int links = arm.links();
  const int dofs = arm.dofs();
  const int steps = static_cast<int>(commands.size()) / dofs;
  const SceneSensory& sens = scene_.sensory;

  // The rest.
  joints_.assign(links, 0.0);
  points_.assign(links + 1, arm.base);
  sticks_.resize(scene_.sticks.size());
  for (std::size_t i = 0; i < sticks_.size(); ++i) {
    StickFrame& s = sticks_[i];
    s.handle = scene_.sticks[i].handle;
    s.angle = scene_.sticks[i].angle;
    s.held = false;
    place(scene_.sticks[i], s);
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
  double gripper_state = 0;
  out.frames.clear();
  auto record = [&]() {
    out.frames.push_back({points_, gripper_state, sticks_, objects_});
  };
  if (record_states) record();

  double previous_gripper = 0;  // before step 0: no grasp or release at step 0
  int sample = 0;
  for (int t = 0; t < steps; ++t) {
    const double* row = &commands[static_cast<std::size_t>(t) * dofs];
    for (int j = 0; j < links; ++j) {
      double c = row[j];
      if (!arm.joint_offsets.empty()) c += arm.joint_offsets[j];
      joints_[j] = std::clamp(c, -1.0, 1.0);
    }
    for (int j : arm.fixed_joints) joints_[j] = 0.0;
    const double gripper =
        arm.gripper ? (std::clamp(row[links], -1.0, 1.0) >= 0 ? 1.0 : -1.0) : 1.0;
    const double change = arm.gripper ? (previous_gripper - gripper) / 2 : 0.0;
    const double hand_angle = arm_points();
    const Vec2 hand = points_[links];

    for (std::size_t i = 0; i < sticks_.size(); ++i) {
      const SceneStick& def = scene_.sticks[i];
      StickFrame& s = sticks_[i];
      auto follow = [&]() {
        s.handle = hand;
        s.angle = hand_angle;
        if (def.angle_noise > 0) s.angle = wrap_angle(hand_angle + def.angle_noise * normal_(random_));
        place(def, s);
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
        const double dx = normal_(random_);
        const double dy = normal_(random_);
        objects_[i] = {objects_[i].x + def.walk_sigma * dx, objects_[i].y + def.walk_sigma * dy};
        if (def.walk_bounded) objects_[i] = {def.walk_x.clip(objects_[i].x), def.walk_y.clip(objects_[i].y)};
        continue;
      }
      if (!def.movable()) continue;
      int& by = caught_by_[i];
      if (by < 0) {
        const double r2 = def.catch_radius * def.catch_radius;
        for (std::size_t k = 0; k < sticks_.size(); ++k) {
          if (moves(def, scene_.sticks[k]) && squared_norm(sticks_[k].end - objects_[i]) < r2) {
            by = static_cast<int>(k);
            break;
          }
        }
      }
      if (by >= 0) objects_[i] = sticks_[by].end;
    }

    gripper_state = gripper;
    previous_gripper = gripper;
    if (sampled_[t]) {
      std::vector<double>& v = samples_[sample++];
      v.clear();
      if (sens.sample_hand) {
        v.push_back(hand.x);
        v.push_back(hand.y);
      }
      if (sens.sample_gripper) v.push_back(gripper);
      if (sens.sample_sticks) {
        for (const StickFrame& s : sticks_) {
          v.push_back(s.end.x);
          v.push_back(s.end.y);
        }
      }
      if (sens.sample_objects) {
        for (const Vec2 o : objects_) {
          v.push_back(o.x);
          v.push_back(o.y);
        }
      }
      if (sens.uniform_noise > 0) {
        std::uniform_real_distribution<double> noise(0.0, sens.uniform_noise);
        for (double& x : v) x += noise(random_);
      }
    }
    if (record_states) record();
  }

  // The vector: each sampled channel's samples together, then the end.
  const int k = static_cast<int>(sens.sample_steps.size());
  out.sensory.resize(layout_.dims());
  const std::size_t channels = k > 0 && sample == k ? samples_[0].size() : 0;
  std::size_t i = 0;
  for (std::size_t c = 0; c < channels; ++c) {
    for (int s = 0; s < k; ++s) out.sensory[i++] = samples_[s][c];
  }
  if (sens.end_objects) {
    for (const Vec2 o : objects_) {
      out.sensory[i++] = o.x;
      out.sensory[i++] = o.y;
    }
  }
  if (sens.end_boxes) {
    const Vec2 p = objects_[scene_.boxes.object];
    out.sensory[i++] = box_containing(scene_.boxes.side, scene_.boxes.centres, p);
    out.sensory[i++] = box_distance(scene_.boxes.distance_cap, scene_.boxes.centres, p);
  }
  const auto& bounds = layout_.bounds();
  for (std::size_t j = 0; j < out.sensory.size(); ++j) out.sensory[j] = bounds[j].clip(out.sensory[j]);

  std::vector<double>& f = out.final_columns;
  f.clear();
  f.push_back(points_[links].x);
  f.push_back(points_[links].y);
  int held = 0;
  for (std::size_t s = 0; s < sticks_.size(); ++s) {
    f.push_back(sticks_[s].end.x);
    f.push_back(sticks_[s].end.y);
    if (sticks_[s].held) held |= 1 << s;
  }
  for (const Vec2 o : objects_) {
    f.push_back(o.x);
    f.push_back(o.y);
  }
  f.push_back(held);
  if (scene_.boxes.object >= 0) f.push_back(box_containing(scene_.boxes.side, scene_.boxes.centres, objects_[scene_.boxes.object]));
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
