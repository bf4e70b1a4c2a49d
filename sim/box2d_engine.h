#pragma once
// The Box2D engine (SPEC §3), kinematic or physical contact. Box2D itself is
// included only by box2d_engine.cc.
#include <memory>

#include "sim/engine.h"
#include "sim/engine_kind.h"
#include "sim/sensory.h"

namespace tooluse::sim {

// `env` must outlive the engine (it lives in the shared Profile).
std::unique_ptr<Engine> make_box2d_engine(const EnvironmentDef& env, ContactMode contact);

}  // namespace tooluse::sim
