#include "sim/box2d_settings.h"

#include <string>

namespace tooluse::sim {

Box2dSettings read_box2d_settings(core::TableReader t) {
  Box2dSettings s;
  // At least 2 sub-steps: Box2D caps a body's rotation at pi/2 per Step and
  // the last link can turn 2.06 rad in one movement step (docs/architecture.md §4).
  s.substeps = static_cast<int>(t.integer_in("substeps", 2, 1000));
  s.velocity_iterations = static_cast<int>(t.integer_in("velocity_iterations", 1, 1000));
  s.position_iterations = static_cast<int>(t.integer_in("position_iterations", 1, 1000));
  s.link_mass = t.positive("link_mass");
  s.link_inertia = t.positive("link_inertia");
  s.link_taper = t.positive("link_taper");
  if (s.link_taper > 1)
    t.fail("link_taper", "must be in (0, 1], got " + std::to_string(s.link_taper));
  s.max_motor_torque = t.positive("max_motor_torque");
  s.link_width = t.positive("link_width");
  s.carried_mass = t.positive("carried_mass");
  s.carried_inertia = t.positive("carried_inertia");
  s.sphere_radius = t.positive("sphere_radius");
  s.sphere_density = t.positive("sphere_density");
  s.stick_width = t.positive("stick_width");
  s.contact_friction = t.non_negative("contact_friction");
  s.table_friction_force = t.non_negative("table_friction_force");
  s.table_friction_torque = t.non_negative("table_friction_torque");
  s.sphere_linear_damping = t.non_negative("sphere_linear_damping");
  s.sphere_angular_damping = t.non_negative("sphere_angular_damping");
  s.wall_half_extent = t.positive("wall_half_extent");
  // The walls must leave room for the sphere: a centre inside them is where
  // the sensory bounds and the boxes live.
  if (s.wall_half_extent <= s.sphere_radius) {
    t.fail("wall_half_extent", "must be larger than sphere_radius");
  }
  t.finish();
  return s;
}

}  // namespace tooluse::sim
