#pragma once
// A cheap, certain test that no held stick's far end is within the sphere's
// catch radius, so that the analytic engine can skip the trigonometry of a
// step at which a stick is merely carried (sim/analytic_engine.cc).
//
// Why: while a stick is held, the exact rules (docs/model.md §2.4-2.5) need the
// hand's pose at every step only for the sphere's catch test, and a pose
// and a far end are four libm sincos calls. Counted over an H1 trial of
// 300 000 iterations, 6.0 million of the 15 million steps hold a stick;
// computing their poses a second time cost 8 % more (docs/benchmarks.md,
// 2026-12-24). Most of these steps are far from the sphere.
//
// How it stays exact: the far end is approximated with polynomial sines
// (approximate_turn, within 1e-12 of libm's values of the engine's own
// arguments), and a step counts as outside only when the approximate end is
// farther than the catch radius plus a margin of 1e-9 times the scene's
// scale, a thousand times anything the approximation and the rounding of
// either computation can add up to. So whenever outside() says so, the
// exact test on libm's values would have been false too, and the engine
// computes the exact pose wherever it is needed (an observed step, a
// release, a grasp, the last step, and every step the test cannot decide).
#include <array>

#include "sim/kinematics.h"

namespace tooluse::sim {

// Angles, in units of pi, that approximate_turn accepts.
inline constexpr double kMaxTurn = 1000;

// (cos(pi a), sin(pi a)) to within 1e-12 of std::cos and std::sin of
// (pi * a) as the engine computes it, for |a| <= kMaxTurn (not NaN).
Vec2 approximate_turn(double a);

class CatchBound {
 public:
  explicit CatchBound(const EnvironmentDef& env);

  // False when the scene's numbers are beyond the margin's argument (a base
  // angle beyond kMaxTurn - kJoints, a scale that overflows): then
  // outside() is always false and the engine computes every step.
  bool usable() const { return usable_; }

  // True only if, at joints q (each in [-1, 1], as the engine clamps them),
  // the far end of every stick i with held[i] is certainly at squared
  // distance catch_radius^2 or more from `sphere`, as the engine's exact
  // test computes it. False when unsure, for a NaN, and when not usable().
  bool outside(const JointAngles& q, const std::array<bool, kSticks>& held, Vec2 sphere) const;

 private:
  const EnvironmentDef& env_;
  bool usable_ = false;
  double margin_scale_ = 0;  // the scene's scale, times 1e-9
};

}  // namespace tooluse::sim
