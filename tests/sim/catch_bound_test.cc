#include "sim/catch_bound.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "sim/environment.h"

namespace tooluse::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The largest difference from libm's values of the engine's own argument.
double turn_error(double a) {
  const Vec2 u = approximate_turn(a);
  return std::max(std::abs(u.x - std::cos(kPi * a)), std::abs(u.y - std::sin(kPi * a)));
}

TEST(ApproximateTurn, WithinOneTrillionthOfLibmOverTheWholeRange) {
  double worst = 0;
  for (double a = -8; a <= 8; a += 1.0 / 4096) worst = std::max(worst, turn_error(a));
  // Around each quadrant's edge, where the reduction changes n.
  for (int k = -4000; k <= 4000; ++k) {
    const double edge = k / 4.0;
    for (double a : {std::nextafter(edge, -1e9), edge, std::nextafter(edge, 1e9)}) {
      if (std::abs(a) <= kMaxTurn) worst = std::max(worst, turn_error(a));
    }
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> far(-kMaxTurn, kMaxTurn);
  for (int i = 0; i < 200000; ++i) worst = std::max(worst, turn_error(far(rng)));
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(worst, 0) << "not libm itself";
}

TEST(ApproximateTurn, QuadrantsOfNegativeAngles) {
  // n mod 4 taken on the two's complement: -1 is the fourth quadrant.
  for (double a : {-0.5, -1.0, -1.5, -2.0, -0.3, -0.7, -1.2, -1.8}) {
    EXPECT_LT(turn_error(a), 1e-15) << a;
  }
}

struct Bound : ::testing::Test {
  Environment paper{load_profile("paper"), EngineKind::analytic};
  const EnvironmentDef& env() const { return paper.profile().environment; }
  // The engine's exact far end of stick i held at joints q.
  Vec2 exact_end(const JointAngles& q, int i) const {
    const ArmPose pose = arm_pose(env().arm, q);
    return far_end(pose.hand(), pose.hand_angle, env().sticks[i].length);
  }
};

TEST_F(Bound, OutsideOnlyWhereTheExactTestIsFalseAndUsuallyThere) {
  const CatchBound bound(env());
  ASSERT_TRUE(bound.usable());
  const double r = env().sphere.catch_radius;
  const double catch2 = r * r;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> joint(-1, 1), unit(0, 1);
  int outside = 0, far = 0, undecided_near_edge = 0;
  for (int n = 0; n < 200000; ++n) {
    const JointAngles q{joint(rng), joint(rng), joint(rng)};
    const int i = n % kSticks;
    const std::array<bool, kSticks> held{i == 0, i == 1};
    const Vec2 end = exact_end(q, i);
    // A sphere on a circle about the exact end: inside, at, or just beyond
    // the catch radius, or well away.
    const double angle = 2 * kPi * unit(rng);
    const double d = n % 4 == 0   ? r * (1 + 1e-12 * (unit(rng) - 0.5))  // at the edge
                     : n % 4 == 1 ? r * unit(rng)                        // inside
                                  : r * (1 + 3 * unit(rng));             // outside
    const Vec2 sphere = end + Vec2{d * std::cos(angle), d * std::sin(angle)};
    const bool exact_catch = squared_norm(end - sphere) < catch2;
    const bool says_outside = bound.outside(q, held, sphere);
    if (says_outside) {
      ++outside;
      EXPECT_FALSE(exact_catch) << "q " << q[0] << " " << q[1] << " " << q[2] << ", d " << d;
    }
    if (d > r * 1.001) {
      ++far;
      EXPECT_TRUE(says_outside) << "a thousandth of the radius is beyond the margin";
    }
    if (n % 4 == 0 && !says_outside) ++undecided_near_edge;
  }
  EXPECT_GT(far, 90000);
  EXPECT_GE(outside, far);
  EXPECT_GT(undecided_near_edge, 49000) << "spheres within 1e-12 of the radius stay undecided";
}

TEST_F(Bound, EveryHeldStickMustBeOutside) {
  const CatchBound bound(env());
  const JointAngles q{0.1, -0.2, 0.3};
  const Vec2 near_one = exact_end(q, 0);  // the sphere on stick 1's far end
  EXPECT_FALSE(bound.outside(q, {true, false}, near_one));
  EXPECT_FALSE(bound.outside(q, {true, true}, near_one));
  // Stick 2 alone is shorter by 0.3, its end that far from stick 1's.
  EXPECT_TRUE(bound.outside(q, {false, true}, near_one));
  EXPECT_TRUE(bound.outside(q, {false, false}, near_one)) << "nothing held: nothing can catch";
}

TEST_F(Bound, NaNsAndHugeAnglesAreNeverOutside) {
  const CatchBound bound(env());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Vec2 far_away{100, 100};
  EXPECT_TRUE(bound.outside({0, 0, 0}, {true, false}, far_away));
  EXPECT_FALSE(bound.outside({nan, 0, 0}, {true, false}, far_away));
  EXPECT_FALSE(bound.outside({0, 0, 0}, {true, false}, Vec2{nan, 0}));

  EnvironmentDef turned = env();
  turned.arm.base_angle = kMaxTurn;  // beyond kMaxTurn - kJoints
  const CatchBound unusable(turned);
  EXPECT_FALSE(unusable.usable());
  EXPECT_FALSE(unusable.outside({0, 0, 0}, {true, false}, far_away));

  EnvironmentDef huge = env();
  huge.arm.link_lengths[0] = std::numeric_limits<double>::max();
  EXPECT_FALSE(CatchBound(huge).usable());
}

}  // namespace
}  // namespace tooluse::sim
