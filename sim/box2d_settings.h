#pragma once
// The Box2D engine's tuning, from [environment.box2d] of a profile
// (DESIGN.md §4 explains the measured defaults). Read by profile.cc,
// used only by box2d_engine.cc.
#include "core/toml_reader.h"

namespace tooluse::sim {

struct Box2dSettings {
  // World stepping.
  int substeps = 4;                // world steps per movement step (>= 2: rotation cap)
  int velocity_iterations = 8;     // Box2D solver iterations
  int position_iterations = 10;
  // Arm links: each link's mass sits at its own joint with a large inertia,
  // so that the revolute motors can follow fast DMP trajectories.
  double link_mass = 0.01;         // kg
  double link_inertia = 0.1;       // kg m^2, about the joint
  double max_motor_torque = 1e4;   // N m
  double link_width = 0.04;        // m, drawn and used for the link shapes
  // Physical contact mode.
  double sphere_radius = 0.05;     // m
  double sphere_density = 1.0;     // kg/m^2
  double stick_width = 0.02;       // m, thickness of the stick boxes
  double table_friction_force = 1.0;   // N, max force of the friction joint to the ground
  double table_friction_torque = 0.1;  // N m
  double sphere_linear_damping = 5.0;  // 1/s
  double wall_half_extent = 2.5;   // m, static walls at x, y = +-this
};

// Reads and validates the [environment.box2d] table (all keys required).
Box2dSettings read_box2d_settings(core::TableReader table);

}  // namespace tooluse::sim
