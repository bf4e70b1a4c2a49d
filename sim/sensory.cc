#include "sim/sensory.h"

#include <cmath>
#include <iterator>

#include "core/error.h"
#include "sim/scene.h"

namespace tooluse::sim {

SensoryLayout::SensoryLayout(const EnvironmentDef& env) : SensoryLayout(scene_of_classic(env)) {}

SensoryLayout::SensoryLayout(const SceneDef& scene) {
  const SceneSensory& s = scene.sensory;
  const int k = static_cast<int>(s.sample_steps.size());
  samples_ = k;
  auto sampled = [&](const std::string& name, Interval bounds) {
    for (int step : s.sample_steps) {
      bounds_.push_back(bounds);
      names_.push_back(name + "_" + std::to_string(step));
    }
  };
  auto space = [&](const std::string& name, int from) {
    spaces_.push_back({name, from, dims() - from});
  };
  if (s.sample_hand || s.sample_gripper) {
    const int from = dims();
    if (s.sample_hand) {
      sampled("hand_x", s.hand);
      sampled("hand_y", s.hand);
    }
    if (s.sample_gripper) sampled("gripper", s.gripper);
    space("hand", from);
  }
  if (s.sample_sticks) {
    for (const SceneStick& st : scene.sticks) {
      const int from = dims();
      sampled(st.name + "_x", s.stick_x);
      sampled(st.name + "_y", s.stick_y);
      space(st.name, from);
    }
  }
  if (s.sample_objects) {
    for (const SceneObject& o : scene.objects) {
      const int from = dims();
      sampled(o.name + "_x", s.object);
      sampled(o.name + "_y", s.object);
      space(o.space, from);
    }
  }
  if (s.end_objects) {
    for (const SceneObject& o : scene.objects) {
      const int from = dims();
      for (const char* axis : {"_x", "_y"}) {
        bounds_.push_back(s.object);
        names_.push_back(o.name + axis);
      }
      space(o.space, from);
    }
  }
  if (s.end_boxes) {
    const int from = dims();
    bounds_.push_back(s.box_id);
    names_.push_back("box_id");
    bounds_.push_back(s.box_distance);
    names_.push_back("box_distance");
    space("boxes", from);
  }
}

const Space& SensoryLayout::space(std::string_view name) const {
  std::string known;
  for (const Space& s : spaces_) {
    if (s.name == name) return s;
    known += (known.empty() ? "" : ", ") + s.name;
  }
  throw core::InputError("unknown sensory space '" + std::string(name) + "' (known: " + known +
                         ")");
}

int box_containing(const BoxesDef& boxes, Vec2 p) {
  return box_containing(boxes.side, boxes.centres, p);
}

int box_containing(double side, const std::vector<Vec2>& centres, Vec2 p) {
  const double half = side / 2;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const Vec2 c = centres[i];
    if (std::abs(p.x - c.x) <= half && std::abs(p.y - c.y) <= half) return static_cast<int>(i) + 1;
  }
  return 0;
}

double box_distance(const BoxesDef& boxes, Vec2 p) {
  return box_distance(boxes.distance_cap, boxes.centres, p);
}

double box_distance(double cap, const std::vector<Vec2>& centres, Vec2 p) {
  double best = cap;
  for (const Vec2 c : centres) best = std::min(best, distance(p, c));
  return best;
}

void assemble_sensory(const EnvironmentDef& env, const SensoryLayout& layout,
                      std::span<const StepObservation> steps, Vec2 sphere,
                      std::vector<double>& out) {
  out.resize(layout.dims());
  std::size_t i = 0;
  const auto& samples = env.sensory.sample_steps;
  auto put = [&](auto channel) {
    for (int t : samples) out[i++] = channel(steps[t]);
  };
  put([](const StepObservation& o) { return o.hand.x; });
  put([](const StepObservation& o) { return o.hand.y; });
  put([](const StepObservation& o) { return o.gripper; });
  put([](const StepObservation& o) { return o.stick_ends[0].x; });
  put([](const StepObservation& o) { return o.stick_ends[0].y; });
  put([](const StepObservation& o) { return o.stick_ends[1].x; });
  put([](const StepObservation& o) { return o.stick_ends[1].y; });
  out[i++] = sphere.x;
  out[i++] = sphere.y;
  out[i++] = box_containing(env.boxes, sphere);
  out[i++] = box_distance(env.boxes, sphere);
  const auto& bounds = layout.bounds();
  for (std::size_t j = 0; j < out.size(); ++j) out[j] = bounds[j].clip(out[j]);
}

}  // namespace tooluse::sim
