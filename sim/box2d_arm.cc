#include "sim/box2d_arm.h"

#include <box2d/box2d.h>

#include <cmath>

namespace tooluse::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
b2Vec2 to_b2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }
}  // namespace

Box2dArm::Box2dArm(std::vector<double> link_lengths, Vec2 base, double base_angle,
                   const Box2dSettings& settings)
    : lengths_(std::move(link_lengths)),
      base_(base),
      base_angle_(base_angle),
      settings_(settings),
      links_(lengths_.size(), nullptr),
      joints_(lengths_.size(), nullptr) {}

void Box2dArm::build(b2World& world, b2Body* ground) {
  const int n = links();
  // Every joint is at 0 at rest, so each link starts along the base angle;
  // the joint points are where Box2D's float arithmetic puts each link's
  // end, so that the chain starts exactly connected.
  const float angle = static_cast<float>(kPi * base_angle_);
  std::vector<b2Vec2> joint_points(n);
  joint_points[0] = to_b2(base_);
  for (int i = 0; i + 1 < n; ++i) {
    const b2Transform xf(joint_points[i], b2Rot(angle));
    joint_points[i + 1] = b2Mul(xf, b2Vec2(static_cast<float>(lengths_[i]), 0));
  }
  // Created tip first, so that Box2D's island search starts at link 1 and
  // lists the joints from the base out: its velocity solver then settles
  // the joints in that order, each motor moving mostly its own (lighter)
  // link, and a few iterations track the targets (docs/architecture.md §4).
  for (int i = n - 1; i >= 0; --i) {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position = joint_points[i];
    bd.angle = angle;
    links_[i] = world.CreateBody(&bd);
    b2MassData mass;
    const double taper = std::pow(settings_.link_taper, i);
    mass.mass = static_cast<float>(settings_.link_mass * taper);
    mass.center.SetZero();
    mass.I = static_cast<float>(settings_.link_inertia * taper);
    links_[i]->SetMassData(&mass);
  }
  for (int i = n - 1; i >= 0; --i) {
    b2Body* parent = i == 0 ? ground : links_[i - 1];
    b2RevoluteJointDef jd;
    jd.bodyA = parent;
    jd.bodyB = links_[i];
    jd.localAnchorA = parent->GetLocalPoint(joint_points[i]);
    jd.localAnchorB.SetZero();
    jd.referenceAngle = i == 0 ? angle : 0.0f;
    jd.enableMotor = true;
    jd.maxMotorTorque = static_cast<float>(settings_.max_motor_torque);
    jd.collideConnected = false;
    joints_[i] = static_cast<b2RevoluteJoint*>(world.CreateJoint(&jd));
  }
}

void Box2dArm::steer(std::span<const double> target, double h) {
  for (int j = 0; j < links(); ++j) {
    const double error = kPi * target[j] - joints_[j]->GetJointAngle();
    joints_[j]->SetMotorSpeed(static_cast<float>(error / h));
  }
}

Vec2 Box2dArm::hand() const {
  const b2Vec2 p = links_.back()->GetWorldPoint(b2Vec2(static_cast<float>(lengths_.back()), 0));
  return {p.x, p.y};
}

double Box2dArm::hand_angle() const { return links_.back()->GetAngle(); }

Vec2 Box2dArm::joint(int j) const {
  const b2Vec2 p = links_[j]->GetPosition();
  return {p.x, p.y};
}

double Box2dArm::joint_angle(int j) const { return joints_[j]->GetJointAngle() / kPi; }

}  // namespace tooluse::sim
