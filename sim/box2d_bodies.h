#pragma once
// The Box2D bodies both Box2D engines build alike (sim/box2d_engine.cc, the
// classic scene's, and sim/box2d_scene_engine.cc, any scene's; docs/model.md §3):
// conversions, poses mirrored in double precision, static bodies, welds,
// kinematic sticks aimed at the hand, the table's walls, stick boxes and
// discs. Included only by the sim/box2d_*.cc files: Box2D stays private to sim.
#include <box2d/box2d.h>

#include "sim/box2d_settings.h"
#include "sim/vec2.h"

namespace tooluse::sim::box2d {

inline b2Vec2 to_b2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }
inline Vec2 to_vec(b2Vec2 v) { return {v.x, v.y}; }

// A body's pose mirrored in double precision: Box2D works in float, but a
// body that has not moved since we placed it reports the double pose we gave
// it, so the rest state of every engine agrees to the last bit.
struct Pose {
  Vec2 position;
  double angle = 0;  // radians, continuous (not wrapped)
  void read(const b2Body& body) {
    const b2Vec2 p = body.GetPosition();
    if (!(p == to_b2(position))) position = to_vec(p);
    const float a = body.GetAngle();
    if (a != static_cast<float>(angle)) angle = a;
  }
};

b2Body* make_static_body(b2World& world, Vec2 position, double angle);

// Kinematic contact: makes `body` a light dynamic body (settings.carried_*),
// rigidly welded to `parent` at parent's local point `anchor` with the
// current relative angle, moving with its parent from the start so that
// the weld has nothing to absorb.
b2Joint* weld(b2World& world, b2Body* parent, b2Vec2 anchor, b2Body* body,
              const Box2dSettings& settings);

// Physical contact: velocities that bring a kinematic stick from its pose
// onto (p, a) in `time` seconds, turning the short way. Box2D caps a body's
// rotation at pi/2 and its translation at 2 per Step: a stick that has to go
// further catches up over the next sub-steps.
void aim(b2Body* body, b2Vec2 p, float a, double time);

// Physical contact's collision categories.
inline constexpr uint16 kDiscBit = 0x0002;
inline constexpr uint16 kStickBit = 0x0004;
inline constexpr uint16 kWallBit = 0x0008;

// Four thick walls just outside [-e, e]^2 (e = wall_half_extent), touching
// discs only: a body of their own, since a disc's friction joint to the
// ground turns off its collisions with the ground body's shapes.
void add_walls(b2World& world, const Box2dSettings& settings);

// A stick's box (or one straight part of a bent stick): half_length along
// its direction `angle` around `centre`, in the body's frame; touching
// nothing until set_stick_contact turns it on.
void add_stick_box(b2Body* body, b2Vec2 centre, float half_length, float angle,
                   const Box2dSettings& settings);
// A held stick touches discs; a free one nothing.
void set_stick_contact(b2Body* body, bool on);

// A pushed disc at rest until touched (asleep), of radius sphere_radius,
// with its damping and a friction joint to `ground` (the top-down version
// of sliding friction); it collides with the categories of `mask`.
b2Body* add_disc(b2World& world, b2Body* ground, Vec2 at, uint16 mask,
                 const Box2dSettings& settings);

}  // namespace tooluse::sim::box2d
