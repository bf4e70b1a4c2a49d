#pragma once
// An arm of Box2D bodies driven by revolute-joint motors (docs/architecture.md §4),
// of any number of links: the classic Box2D engine's and any scene's. The
// links have their mass at their own joint and a large inertia, tapered
// from the base out, and no shapes: they touch nothing. Box2D's types are
// only declared here; box2d_*.cc files include Box2D.
#include <span>
#include <vector>

#include "sim/box2d_settings.h"
#include "sim/vec2.h"

class b2World;
class b2Body;
class b2RevoluteJoint;

namespace tooluse::sim {

class Box2dArm {
 public:
  // `base_angle` in units of pi; `settings` must outlive the arm.
  Box2dArm(std::vector<double> link_lengths, Vec2 base, double base_angle,
           const Box2dSettings& settings);

  // Adds the links and joints to `world`, every joint at 0, the first link
  // jointed to `ground`.
  void build(b2World& world, b2Body* ground);
  // Motor speeds that bring every joint to `target` (units of pi, one per
  // link) at the end of a world step of `h` seconds; the torque bound keeps
  // it finite.
  void steer(std::span<const double> target, double h);

  Vec2 hand() const;          // the last link's end, as Box2D's floats give it
  double hand_angle() const;  // the last link's absolute angle, radians (a float)
  b2Body* last_link() const { return links_.back(); }
  double last_length() const { return lengths_.back(); }
  double joint_angle(int j) const;  // relative, units of pi
  Vec2 joint(int j) const;          // where link j starts (0: the base)
  int links() const { return static_cast<int>(lengths_.size()); }

 private:
  std::vector<double> lengths_;
  Vec2 base_;
  double base_angle_;
  const Box2dSettings& settings_;
  std::vector<b2Body*> links_;
  std::vector<b2RevoluteJoint*> joints_;
};

}  // namespace tooluse::sim
