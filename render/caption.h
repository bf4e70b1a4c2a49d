#pragma once
// The caption of a picture, in words: a first line naming the profile, the
// engine and what is shown ("paper profile · box2d engine (kinematic
// contact) · step 49"), then, if anything is held or the sphere is on a
// stick or in a box, a line saying so. `tooluse render` and the Python
// module caption their pictures with it, so both say the same.
#include <optional>
#include <string>
#include <vector>

#include "sim/engine_kind.h"
#include "sim/outcome.h"
#include "sim/profile.h"

namespace tooluse::render {

// "analytic engine", "box2d engine (physical contact)".
std::string engine_words(sim::EngineKind engine, std::optional<sim::ContactMode> contact);

// "<profile> profile · <engine words>": what every caption of a run starts with.
std::string caption_head(const std::string& profile, sim::EngineKind engine,
                         std::optional<sim::ContactMode> contact);

// What is held and where the sphere is ("holding the long stick · sphere on
// the long stick, in box 3"); empty when nothing is held and the sphere is
// free and in no box.
std::string state_words(const sim::EnvironmentDef& env, const sim::SceneState& state);

// A state by its index into Outcome::states: "rest" (0) or "step T" (T + 1).
std::string step_words(int index);

// A snapshot's "what": "steps 0-49, 8 earlier poses".
std::string snapshot_words(int steps, int ghosts);

// The caption's lines: head · what, then state_words if not empty.
std::vector<std::string> caption_lines(const std::string& head, const std::string& what,
                                       const sim::EnvironmentDef& env,
                                       const sim::SceneState& state);

}  // namespace tooluse::render
