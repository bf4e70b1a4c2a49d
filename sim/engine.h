#pragma once
// What the engines implement (internal to sim; the rest of the project uses
// Environment). An engine executes a command trajectory from the rest state.
#include "sim/dmp.h"
#include "sim/outcome.h"

namespace tooluse::sim {

class Engine {
 public:
  virtual ~Engine() = default;
  // `commands` has one row per movement step; rows are clipped by the arm.
  // Fills out.sensory, out.final and, if record_states, out.states.
  virtual void run(const CommandTrajectory& commands, bool record_states, Outcome& out) = 0;
};

}  // namespace tooluse::sim
