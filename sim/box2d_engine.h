#pragma once
// The Box2D engine of the classic scene (docs/model.md §3), kinematic or physical
// contact. Box2D itself is included only by the sim/box2d_*.cc files.
#include <memory>
#include <string>

#include "sim/engine.h"
#include "sim/engine_kind.h"
#include "sim/sensory.h"

namespace tooluse::sim {

// `env` must outlive the engine (it lives in the shared Profile). Throws
// core::InputError when physical contact is asked for and
// walls_within_reach() says why it cannot be.
std::unique_ptr<Engine> make_box2d_engine(const EnvironmentDef& env, ContactMode contact);

// Under physical contact a held stick must never reach a wall: pinned
// between an infinite mass and a static wall, the sphere would be pushed
// through one of them. Empty when it cannot, else why, e.g. "1.2 puts the
// walls within reach of a held stick (1.7)" (box2d.wall_half_extent first).
std::string walls_within_reach(const EnvironmentDef& env);

}  // namespace tooluse::sim
