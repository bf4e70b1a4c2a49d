#include "sim/box2d_bodies.h"

#include <cmath>

namespace tooluse::sim::box2d {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

b2Body* make_static_body(b2World& world, Vec2 position, double angle) {
  b2BodyDef bd;
  bd.type = b2_staticBody;
  bd.position = to_b2(position);
  bd.angle = static_cast<float>(angle);
  return world.CreateBody(&bd);
}

b2Joint* weld(b2World& world, b2Body* parent, b2Vec2 anchor, b2Body* body,
              const Box2dSettings& settings) {
  body->SetType(b2_dynamicBody);
  b2MassData mass;
  mass.mass = static_cast<float>(settings.carried_mass);
  mass.center.SetZero();
  mass.I = static_cast<float>(settings.carried_inertia);
  body->SetMassData(&mass);
  const b2Vec2 at = parent->GetWorldPoint(anchor);
  body->SetLinearVelocity(parent->GetLinearVelocityFromWorldPoint(at));
  body->SetAngularVelocity(parent->GetAngularVelocity());
  b2WeldJointDef wd;
  wd.bodyA = parent;
  wd.bodyB = body;
  wd.localAnchorA = anchor;
  wd.localAnchorB.SetZero();
  wd.referenceAngle = body->GetAngle() - parent->GetAngle();
  return world.CreateJoint(&wd);
}

void aim(b2Body* body, b2Vec2 p, float a, double time) {
  const b2Vec2 d = p - body->GetPosition();
  const double turn = std::remainder(static_cast<double>(a) - body->GetAngle(), 2 * kPi);
  body->SetLinearVelocity(b2Vec2(static_cast<float>(d.x / time), static_cast<float>(d.y / time)));
  body->SetAngularVelocity(static_cast<float>(turn / time));
}

void add_walls(b2World& world, const Box2dSettings& settings) {
  b2Body* walls = make_static_body(world, {}, 0);
  const float e = static_cast<float>(settings.wall_half_extent);
  const float thick = 1.0f;
  const b2Vec2 centres[4] = {{e + thick, 0}, {-e - thick, 0}, {0, e + thick}, {0, -e - thick}};
  for (int w = 0; w < 4; ++w) {
    b2PolygonShape box;
    const bool vertical = w < 2;
    box.SetAsBox(vertical ? thick : e + 2 * thick, vertical ? e + 2 * thick : thick, centres[w], 0);
    b2FixtureDef fd;
    fd.shape = &box;
    fd.filter.categoryBits = kWallBit;
    fd.filter.maskBits = kDiscBit;
    walls->CreateFixture(&fd);
  }
}

void add_stick_box(b2Body* body, b2Vec2 centre, float half_length, float angle,
                   const Box2dSettings& settings) {
  b2PolygonShape box;
  box.SetAsBox(half_length, static_cast<float>(settings.stick_width / 2), centre, angle);
  b2FixtureDef fd;
  fd.shape = &box;
  fd.friction = static_cast<float>(settings.contact_friction);
  fd.filter.categoryBits = kStickBit;
  fd.filter.maskBits = 0;  // free: touches nothing
  body->CreateFixture(&fd);
}

void set_stick_contact(b2Body* body, bool on) {
  b2Filter f;
  f.categoryBits = kStickBit;
  f.maskBits = on ? kDiscBit : 0;
  for (b2Fixture* fx = body->GetFixtureList(); fx; fx = fx->GetNext()) fx->SetFilterData(f);
}

b2Body* add_disc(b2World& world, b2Body* ground, Vec2 at, uint16 mask,
                 const Box2dSettings& settings) {
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position = to_b2(at);
  bd.linearDamping = static_cast<float>(settings.sphere_linear_damping);
  bd.angularDamping = static_cast<float>(settings.sphere_angular_damping);
  bd.awake = false;  // at rest until touched: no island to solve until then
  b2Body* disc_body = world.CreateBody(&bd);
  b2CircleShape disc;
  disc.m_radius = static_cast<float>(settings.sphere_radius);
  b2FixtureDef fd;
  fd.shape = &disc;
  fd.density = static_cast<float>(settings.sphere_density);
  fd.friction = static_cast<float>(settings.contact_friction);
  fd.filter.categoryBits = kDiscBit;
  fd.filter.maskBits = mask;
  disc_body->CreateFixture(&fd);
  b2FrictionJointDef fj;
  fj.bodyA = ground;
  fj.bodyB = disc_body;
  fj.localAnchorA = disc_body->GetPosition();
  fj.localAnchorB.SetZero();
  fj.maxForce = static_cast<float>(settings.table_friction_force);
  fj.maxTorque = static_cast<float>(settings.table_friction_torque);
  world.CreateJoint(&fj);
  return disc_body;
}

}  // namespace tooluse::sim::box2d
