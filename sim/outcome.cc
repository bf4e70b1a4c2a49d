#include "sim/outcome.h"

namespace tooluse::sim {

SceneState rest_state(const EnvironmentDef& env) {
  SceneState s;
  for (int i = 0; i < kSticks; ++i) {
    s.sticks[i].handle = env.sticks[i].handle;
    s.sticks[i].angle = env.sticks[i].angle;
  }
  s.sphere = env.sphere.rest;
  return s;
}

std::array<double, kFinalStateColumns> final_state_columns(const FinalState& f) {
  return {f.hand.x,
          f.hand.y,
          f.stick_ends[0].x,
          f.stick_ends[0].y,
          f.stick_ends[1].x,
          f.stick_ends[1].y,
          f.sphere.x,
          f.sphere.y,
          static_cast<double>(f.held),
          static_cast<double>(f.box)};
}

const std::array<std::string_view, kFinalStateColumns>& final_state_column_names() {
  static constexpr std::array<std::string_view, kFinalStateColumns> names = {
      "final_hand_x",   "final_hand_y",   "final_stick1_x", "final_stick1_y", "final_stick2_x",
      "final_stick2_y", "final_sphere_x", "final_sphere_y", "held",           "box"};
  return names;
}

}  // namespace tooluse::sim
