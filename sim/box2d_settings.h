#pragma once
// The Box2D engine's tuning, from [environment.box2d] of a profile
// (docs/architecture.md §4 explains the measured defaults). Read by profile.cc,
// used only by the box2d_*.cc files (and the renderer, for the widths).
#include "core/toml_reader.h"

namespace tooluse::sim {

struct Box2dSettings {
  // World stepping. A movement step lasts DmpDef::dt seconds of simulated
  // time, split into `substeps` world steps.
  int substeps = 4;              // world steps per movement step (>= 2: rotation cap)
  int velocity_iterations = 2;   // Box2D solver iterations
  int position_iterations = 10;  // Box2D stops early once the joints are within 5 mm
  // Arm links: each link's mass sits at its own joint with a large inertia,
  // so that the revolute motors can follow fast DMP trajectories; each link
  // is `link_taper` times its parent (mass and inertia), so that the solver,
  // which settles the joints from the base out, converges in few iterations.
  double link_mass = 0.01;        // kg, link 1
  double link_inertia = 0.1;      // kg m^2 about its joint, link 1
  double link_taper = 0.3;        // in (0, 1]: link i+1 / link i
  double max_motor_torque = 1e4;  // N m
  double link_width = 0.04;       // m, drawn only (the links have no shapes)
  // Kinematic contact: a held stick (welded to the last link) and a caught
  // sphere (welded to its stick) get this mass at their weld point; a weld
  // holds rigidly only when the welded body is light compared with its parent.
  double carried_mass = 1e-5;     // kg
  double carried_inertia = 1e-6;  // kg m^2, about the weld point
  // Physical contact mode.
  double sphere_radius = 0.05;          // m
  double sphere_density = 1.0;          // kg/m^2
  double stick_width = 0.02;            // m, thickness of the stick boxes
  double contact_friction = 0.0;        // Coulomb coefficient between the sphere and a stick
  double table_friction_force = 1.0;    // N, max force of the friction joint to the ground
  double table_friction_torque = 0.1;   // N m
  double sphere_linear_damping = 5.0;   // 1/s
  double sphere_angular_damping = 5.0;  // 1/s
  double wall_half_extent = 2.5;        // m, static walls at x, y = +-this
};

// Reads and validates the [environment.box2d] table (all keys required).
Box2dSettings read_box2d_settings(core::TableReader table);

}  // namespace tooluse::sim
