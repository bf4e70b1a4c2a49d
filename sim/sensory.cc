#include "sim/sensory.h"

#include <cmath>
#include <iterator>

#include "core/error.h"

namespace tooluse::sim {

SensoryLayout::SensoryLayout(const EnvironmentDef& env) {
  const SensoryDef& s = env.sensory;
  const int k = static_cast<int>(s.sample_steps.size());
  samples_ = k;
  // In the order of the Channel enumeration, which column() relies on.
  struct ChannelDef {
    const char* name;
    Interval bounds;
  };
  const ChannelDef channels[] = {{"hand_x", s.hand},      {"hand_y", s.hand},
                                 {"gripper", s.gripper},  {"stick1_x", s.stick_x},
                                 {"stick1_y", s.stick_y}, {"stick2_x", s.stick_x},
                                 {"stick2_y", s.stick_y}};
  static_assert(std::size(channels) == static_cast<std::size_t>(Channel::stick2_y) + 1);
  for (const ChannelDef& c : channels) {
    for (int step : s.sample_steps) {
      bounds_.push_back(c.bounds);
      names_.push_back(std::string(c.name) + "_" + std::to_string(step));
    }
  }
  bounds_.push_back(s.sphere);
  names_.push_back("sphere_x");
  bounds_.push_back(s.sphere);
  names_.push_back("sphere_y");
  bounds_.push_back(s.box_id);
  names_.push_back("box_id");
  bounds_.push_back(s.box_distance);
  names_.push_back("box_distance");
  spaces_ = {{"hand", 0, 3 * k},
             {"stick1", 3 * k, 2 * k},
             {"stick2", 5 * k, 2 * k},
             {"object", 7 * k, 2},
             {"boxes", 7 * k + 2, 2}};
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
  const double half = boxes.side / 2;
  for (std::size_t i = 0; i < boxes.centres.size(); ++i) {
    const Vec2 c = boxes.centres[i];
    if (std::abs(p.x - c.x) <= half && std::abs(p.y - c.y) <= half) return static_cast<int>(i) + 1;
  }
  return 0;
}

double box_distance(const BoxesDef& boxes, Vec2 p) {
  double best = boxes.distance_cap;
  for (const Vec2 c : boxes.centres) best = std::min(best, distance(p, c));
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
