#include "render/caption.h"

#include "sim/sensory.h"

namespace tooluse::render {

std::string engine_words(sim::EngineKind engine, std::optional<sim::ContactMode> contact) {
  std::string s = std::string(sim::to_string(engine)) + " engine";
  if (contact) s += " (" + std::string(sim::to_string(*contact)) + " contact)";
  return s;
}

std::string caption_head(const std::string& profile, sim::EngineKind engine,
                         std::optional<sim::ContactMode> contact) {
  return profile + " profile \u00b7 " + engine_words(engine, contact);
}

std::string state_words(const sim::EnvironmentDef& env, const sim::SceneState& s) {
  std::vector<std::string> parts;
  const bool long_held = s.sticks[0].held;
  const bool short_held = s.sticks[1].held;
  if (long_held && short_held) parts.push_back("holding both sticks");
  if (long_held != short_held) {
    parts.push_back(std::string("holding the ") + (long_held ? "long" : "short") + " stick");
  }
  std::string sphere;
  if (s.sphere_caught_by != 0) {
    sphere =
        std::string("sphere on the ") + (s.sphere_caught_by == 1 ? "long" : "short") + " stick";
  }
  if (const int box = sim::box_containing(env.boxes, s.sphere); box > 0) {
    sphere += (sphere.empty() ? "sphere in box " : ", in box ") + std::to_string(box);
  }
  if (!sphere.empty()) parts.push_back(sphere);
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : " \u00b7 ") + p;
  return out;
}

std::string step_words(int index) {
  return index == 0 ? std::string("rest") : "step " + std::to_string(index - 1);
}

std::string snapshot_words(int steps, int ghosts) {
  return "steps 0-" + std::to_string(steps - 1) + ", " + std::to_string(ghosts) + " earlier poses";
}

std::vector<std::string> caption_lines(const std::string& head, const std::string& what,
                                       const sim::EnvironmentDef& env,
                                       const sim::SceneState& state) {
  std::vector<std::string> lines{head + " \u00b7 " + what};
  if (std::string facts = state_words(env, state); !facts.empty()) lines.push_back(facts);
  return lines;
}

}  // namespace tooluse::render
