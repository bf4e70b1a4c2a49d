#include "sim/box2d_engine.h"

#include <box2d/box2d.h>

#include "core/error.h"

namespace tooluse::sim {

// Placeholder until the Box2D engine lands: refuses clearly.
std::unique_ptr<Engine> make_box2d_engine(const EnvironmentDef&, ContactMode) {
  throw core::InputError("the box2d engine is not built yet");
}

}  // namespace tooluse::sim
