#include "sim/catch_bound.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace tooluse::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRelativeMargin = 1e-9;
}  // namespace

Vec2 approximate_turn(double a) {
  // a = n / 2 + x with |x| <= 1/4 (2a and n are exact, and so is a - n/2
  // for |a| < 2^51), then the Taylor series of sin and cos at |pi x| <=
  // pi/4, whose first omitted terms are below 2e-14 and 1e-15, and a
  // quarter turn per unit of n.
  const double n = std::nearbyint(2 * a);
  const double t = kPi * (a - 0.5 * n);
  const double t2 = t * t;
  // Horner's rule in t^2, highest coefficient first.
  constexpr double kSin[] = {1.0 / 6227020800, -1.0 / 39916800, 1.0 / 362880, -1.0 / 5040,
                             1.0 / 120,        -1.0 / 6,        1};
  constexpr double kCos[] = {-1.0 / 87178291200, 1.0 / 479001600, -1.0 / 3628800, 1.0 / 40320,
                             -1.0 / 720,         1.0 / 24,        -0.5,           1};
  double s = 0, c = 0;
  for (double k : kSin) s = s * t2 + k;
  for (double k : kCos) c = c * t2 + k;
  s *= t;
  switch (static_cast<std::int64_t>(n) & 3) {  // n mod 4, also for n < 0
    case 0: return {c, s};
    case 1: return {-s, c};
    case 2: return {-c, -s};
    default: return {s, -c};
  }
}

CatchBound::CatchBound(const EnvironmentDef& env) : env_(env) {
  // The scale of every coordinate the catch test compares: a far end lies
  // within |base| + reach + stick length of the origin. The errors to cover
  // are relative to it: libm's sincos and the engine's wrap_angle are within
  // a few 1e-16 of the true values at these angles (|a| <= kMaxTurn: the
  // rounding of pi * a adds |a| * 2e-16), approximate_turn within 1e-12,
  // and a dozen roundings of sums and products each 1.1e-16 of the scale.
  double scale = std::abs(env.arm.base.x) + std::abs(env.arm.base.y) + env.arm.reach() +
                 env.sphere.catch_radius;
  double longest = 0;
  for (const StickDef& s : env.sticks) longest = std::max(longest, std::abs(s.length));
  scale += longest;
  usable_ = std::isfinite(scale) && scale > 1e-100 && scale < 1e100 &&
            std::abs(env.arm.base_angle) + kJoints <= kMaxTurn;
  margin_scale_ = kRelativeMargin * scale;
}

bool CatchBound::outside(const JointAngles& q, const std::array<bool, kSticks>& held,
                         Vec2 sphere) const {
  if (!usable_) return false;
  // The hand as arm_pose computes it, each unit vector approximated.
  const ArmDef& arm = env_.arm;
  Vec2 hand = arm.base;
  double a = arm.base_angle;
  Vec2 last{};
  for (int i = 0; i < kJoints; ++i) {
    a += q[i];
    if (!(std::abs(a) <= kMaxTurn)) return false;  // also a NaN joint
    last = approximate_turn(a);
    hand = hand + arm.link_lengths[i] * last;
  }
  // A far end's direction is the last link's (far_end() of wrap_angle(a),
  // the same direction up to a turn and a few roundings, covered above).
  const double margin = margin_scale_ + kRelativeMargin * (std::abs(sphere.x) + std::abs(sphere.y));
  const double reach = env_.sphere.catch_radius + margin;
  const double reach2 = reach * reach;
  for (int i = 0; i < kSticks; ++i) {
    if (!held[i]) continue;
    const Vec2 end = hand + env_.sticks[i].length * last;
    if (!(squared_norm(end - sphere) >= reach2)) return false;
  }
  return true;
}

}  // namespace tooluse::sim
