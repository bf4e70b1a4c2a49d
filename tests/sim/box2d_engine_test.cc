// The box2d engine (docs/model.md §3) against the analytic oracle (kinematic contact),
// the physical contact mode's invariants, determinism, and hand-built cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "sim/box2d_engine.h"
#include "sim/environment.h"
#include "sim/kinematics.h"

namespace tooluse::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Motor = std::vector<double>;

std::vector<Motor> random_motors(int n, int dims, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Motor> m(n, Motor(dims));
  for (Motor& v : m)
    for (double& x : v) x = u(rng);
  return m;
}

std::string tool_data_path(const std::string& profile) {
  return std::string(TOOLUSE_TEST_DATA) + "/tool_movements_" + profile + ".csv";
}

std::vector<Motor> read_motors(const std::string& path, int dims) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::vector<Motor> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    Motor m;
    double v;
    while (fields >> v) m.push_back(v);
    EXPECT_EQ(static_cast<int>(m.size()), dims) << path << ": " << line;
    rows.push_back(m);
  }
  return rows;
}

std::string format_row(const std::vector<double>& values) {
  std::string s;
  char buf[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", values[i]);
    if (i > 0) s += ',';
    s += buf;
  }
  return s;
}

// What happened in a movement, as the learning layer sees it.
struct Events {
  std::array<bool, kSticks> stick_moved{};  // held at some step
  int sphere_by = 0;                        // the stick that carries the sphere, 0 none
  int box = 0;
  bool operator==(const Events&) const = default;
};

Events events_of(const Outcome& o) {
  Events e;
  for (const SceneState& s : o.states)
    for (int i = 0; i < kSticks; ++i) e.stick_moved[i] = e.stick_moved[i] || s.sticks[i].held;
  e.sphere_by = o.states.back().sphere_caught_by;
  e.box = o.final.box;
  return e;
}

// How close a movement came to flipping one of its events, from the
// analytic engine's states: the grasp distance against the grasp tolerance
// at every gripper closing, every free-sphere distance to a far end against
// the catch radius, and the final sphere against every box edge.
double threshold_margin(const EnvironmentDef& env, const Outcome& o) {
  double margin = 1e9;
  for (std::size_t t = 1; t < o.states.size(); ++t) {
    const SceneState& before = o.states[t - 1];
    const SceneState& now = o.states[t];
    const Vec2 hand = arm_pose(env.arm, now.joints).hand();
    if (before.gripper == 1 && now.gripper == -1) {
      for (int i = 0; i < kSticks; ++i) {
        if (before.sticks[i].held) continue;
        margin = std::min(margin,
                          std::abs(distance(hand, before.sticks[i].handle) - env.grasp_tolerance));
      }
    }
    if (before.sphere_caught_by == 0) {
      for (int i = 0; i < kSticks; ++i) {
        const Vec2 end = far_end(now.sticks[i].handle, now.sticks[i].angle, env.sticks[i].length);
        margin = std::min(margin, std::abs(distance(end, before.sphere) - env.sphere.catch_radius));
      }
    }
  }
  const Vec2 o_final = o.final.sphere;
  for (const Vec2 c : env.boxes.centres) {
    const double chebyshev = std::max(std::abs(o_final.x - c.x), std::abs(o_final.y - c.y));
    margin = std::min(margin, std::abs(chebyshev - env.boxes.side / 2));
  }
  return margin;
}

// ---- 1. kinematic contact against the analytic engine --------------------

struct Agreement {
  int movements = 0;
  int events_agree = 0;
  int clear = 0;  // decided more than 0.01 from every threshold
  int clear_agree = 0;
  int within = 0;  // every sensory coordinate within 0.02
  double max_error = 0;
  int tool_events = 0;  // movements in which the analytic engine moved a stick
};

void compare(Environment& analytic, Environment& box2d, const std::vector<Motor>& motors,
             Agreement& a) {
  const EnvironmentDef& env = analytic.profile().environment;
  Outcome oa, ob;
  for (const Motor& m : motors) {
    analytic.execute(m, true, oa);
    box2d.execute(m, true, ob);
    const Events ea = events_of(oa);
    const bool agree = ea == events_of(ob);
    ++a.movements;
    a.events_agree += agree;
    a.tool_events += ea.stick_moved[0] || ea.stick_moved[1];
    if (threshold_margin(env, oa) > 0.01) {
      ++a.clear;
      a.clear_agree += agree;
    }
    double e = 0;
    for (std::size_t j = 0; j < oa.sensory.size(); ++j)
      e = std::max(e, std::abs(oa.sensory[j] - ob.sensory[j]));
    a.within += e <= 0.02;
    a.max_error = std::max(a.max_error, e);
  }
}

void report(const std::string& name, const Agreement& a) {
  const double events = 100.0 * a.events_agree / a.movements;
  const double clear = 100.0 * a.clear_agree / std::max(1, a.clear);
  const double within = 100.0 * a.within / a.movements;
  std::cout << "[box2d kinematic vs analytic] " << name << ": " << a.movements << " movements ("
            << a.tool_events << " grasp a stick), events agree " << events
            << " %, away from thresholds " << clear << " % of " << a.clear
            << ", all 25 coordinates within 0.02 in " << within << " %, max error " << a.max_error
            << "\n";
  testing::Test::RecordProperty(name + "_event_agreement_pct", std::to_string(events));
  testing::Test::RecordProperty(name + "_clear_event_agreement_pct", std::to_string(clear));
  testing::Test::RecordProperty(name + "_coordinate_agreement_pct", std::to_string(within));
  testing::Test::RecordProperty(name + "_max_error", std::to_string(a.max_error));
}

class Box2dAgreement : public testing::TestWithParam<const char*> {};

TEST_P(Box2dAgreement, KinematicMatchesAnalytic) {
  const std::string name = GetParam();
  auto profile = load_profile(name);
  Environment analytic(profile, EngineKind::analytic);
  Environment box2d(profile, EngineKind::box2d, ContactMode::kinematic);
  const int dims = analytic.motor_dims();
  const std::vector<Motor> tools = read_motors(tool_data_path(name), dims);
  ASSERT_GE(tools.size(), 300u);

  Agreement random, tool;
  compare(analytic, box2d, random_motors(1000, dims, 7), random);
  compare(analytic, box2d, tools, tool);
  report(name + "_random", random);
  report(name + "_tools", tool);
  EXPECT_GE(tool.tool_events, 300) << "the tool data must grasp a stick";
  for (const Agreement* a : {&random, &tool}) {
    EXPECT_GE(a->clear_agree, 0.99 * a->clear);
    EXPECT_GE(a->within, 0.97 * a->movements);
  }
}

INSTANTIATE_TEST_SUITE_P(Box2dEngine, Box2dAgreement, testing::Values("paper", "cogsci2016"));

// Finds, with the analytic engine, random motor vectors that grasp a stick
// and commits them as test data (random vectors rarely do: a stick moves in
// about 0.4 % of them). Run by hand: build/bin/sim_tests
// --gtest_also_run_disabled_tests --gtest_filter='*WriteToolMovements'
TEST(Box2dEngine, DISABLED_WriteToolMovements) {
  for (const std::string name : {"paper", "cogsci2016"}) {
    Environment analytic(load_profile(name), EngineKind::analytic);
    const std::uint64_t seed = 2016;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Motor m(analytic.motor_dims());
    Outcome o;
    const int want_stick = 200, want_sphere = 150;
    int sticks = 0, spheres = 0;
    long draws = 0;
    std::string rows;
    while ((sticks < want_stick || spheres < want_sphere) && draws < 20000000) {
      for (double& x : m) x = u(rng);
      ++draws;
      analytic.execute(m, true, o);
      const Events e = events_of(o);
      if (!e.stick_moved[0] && !e.stick_moved[1]) continue;
      if (e.sphere_by != 0 ? spheres++ >= want_sphere : sticks++ >= want_stick) continue;
      rows += format_row(m) + "\n";
    }
    std::ofstream out(tool_data_path(name));
    out << "# Motor vectors (profile " << name
        << ") with which the analytic engine grasps a stick: the first " << want_stick
        << " that move no sphere and the first " << want_sphere
        << " that move it, among uniform [-1,1] draws of std::mt19937_64(" << seed << ") (" << draws
        << " draws).\n# Written by the disabled test "
        << "Box2dEngine.DISABLED_WriteToolMovements of tests/sim/box2d_engine_test.cc.\n"
        << rows;
    std::cout << name << ": " << draws << " draws\n";
  }
}

// ---- 2. physical contact ---------------------------------------------------

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double f =
      std::clamp(((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / squared_norm(ab), 0.0, 1.0);
  return distance(p, a + f * ab);
}

struct PhysicalStats {
  int movements = 0;
  int sphere_moved = 0;
  int pushes = 0;        // steps with the sphere within 0.1 of a held stick
  double max_speed = 0;  // units per second over one movement step
  double max_hand_gap = 0;
  double min_clearance = 1e9;  // sphere centre to a held stick's axis, while held
};

bool finite_state(const SceneState& s) {
  bool ok = std::isfinite(s.gripper) && std::isfinite(s.sphere.x) && std::isfinite(s.sphere.y) &&
            std::isfinite(s.sphere_angle);
  for (double q : s.joints) ok = ok && std::isfinite(q);
  for (const StickState& st : s.sticks)
    ok = ok && std::isfinite(st.handle.x) && std::isfinite(st.handle.y) && std::isfinite(st.angle);
  return ok;
}

// Checks the physical invariants of one movement; `what` names it.
void check_physical(const Environment& environment, const Outcome& o, const std::string& what,
                    PhysicalStats& stats) {
  const EnvironmentDef& env = environment.profile().environment;
  const double radius = env.box2d.sphere_radius;
  const double wall = env.box2d.wall_half_extent;
  ++stats.movements;
  for (double v : o.sensory) ASSERT_TRUE(std::isfinite(v)) << what;
  for (double v : final_state_columns(o.final)) ASSERT_TRUE(std::isfinite(v)) << what;
  ASSERT_EQ(o.states.size(), static_cast<std::size_t>(env.dmp.steps + 1)) << what;
  stats.sphere_moved += !(o.final.sphere == env.sphere.rest);
  for (std::size_t t = 0; t < o.states.size(); ++t) {
    const SceneState& s = o.states[t];
    ASSERT_TRUE(finite_state(s)) << what << " step " << t;
    EXPECT_EQ(s.sphere_caught_by, 0) << what;
    // Box2D lets a fast sphere sink a little into a wall (its contact slop).
    EXPECT_LE(std::max(std::abs(s.sphere.x), std::abs(s.sphere.y)), wall - radius + 0.02)
        << what << " step " << t << ": the sphere left the walls";
    if (t == 0) continue;
    const SceneState& before = o.states[t - 1];
    stats.max_speed = std::max(stats.max_speed, distance(s.sphere, before.sphere) / env.dmp.dt);
    const ArmPose pose = arm_pose(env.arm, s.joints);
    for (int i = 0; i < kSticks; ++i) {
      const StickState& st = s.sticks[i];
      if (!st.held) continue;
      const double length = env.sticks[i].length;
      // A held stick is on the hand: its handle and its far end.
      const double gap = std::max(distance(st.handle, pose.hand()),
                                  distance(far_end(st.handle, st.angle, length),
                                           far_end(pose.hand(), pose.hand_angle, length)));
      stats.max_hand_gap = std::max(stats.max_hand_gap, gap);
      EXPECT_LE(gap, 0.01) << what << " step " << t << ": stick " << i + 1 << " left the hand";
      // It pushed the sphere through the whole step: the sphere never got
      // inside it (beyond Box2D's contact slop), and never crossed from one
      // side of it to the other while touching it.
      if (!before.sticks[i].held) continue;
      const Vec2 end = far_end(st.handle, st.angle, length);
      const double clearance = segment_distance(s.sphere, st.handle, end);
      stats.min_clearance = std::min(stats.min_clearance, clearance);
      stats.pushes += clearance < 0.1;
      EXPECT_GE(clearance, radius - 0.01)
          << what << " step " << t << ": the sphere is inside stick " << i + 1;
      auto frame = [&](const StickState& k, Vec2 p) {
        const double c = std::cos(kPi * k.angle), sn = std::sin(kPi * k.angle);
        const Vec2 d = p - k.handle;
        return Vec2{d.x * c + d.y * sn, -d.x * sn + d.y * c};  // along, across
      };
      const Vec2 a = frame(before.sticks[i], before.sphere);
      const Vec2 b = frame(st, s.sphere);
      const double touching = radius + 0.05;
      const bool alongside = a.x >= 0 && a.x <= length && b.x >= 0 && b.x <= length &&
                             std::abs(a.y) < touching && std::abs(b.y) < touching;
      EXPECT_FALSE(alongside && (a.y > 0) != (b.y > 0))
          << what << " step " << t << ": the sphere crossed stick " << i + 1;
    }
  }
}

void report(const std::string& name, const PhysicalStats& s) {
  std::cout << "[box2d physical] " << name << ": " << s.movements << " movements, sphere moved in "
            << s.sphere_moved << ", " << s.pushes << " pushing steps, max sphere speed "
            << s.max_speed << " units/s, max held-stick gap to the hand " << s.max_hand_gap
            << ", min sphere-to-held-stick distance " << s.min_clearance << "\n";
  testing::Test::RecordProperty(name + "_max_sphere_speed", std::to_string(s.max_speed));
}

class Box2dPhysical : public testing::TestWithParam<const char*> {};

TEST_P(Box2dPhysical, RandomMovementsKeepTheInvariants) {
  const std::string name = GetParam();
  Environment env(load_profile(name), EngineKind::box2d, ContactMode::physical);
  PhysicalStats stats;
  Outcome o;
  int i = 0;
  for (const Motor& m : random_motors(5000, env.motor_dims(), 11)) {
    env.execute(m, true, o);
    check_physical(env, o, name + " random " + std::to_string(i++), stats);
    if (HasFatalFailure()) return;
  }
  report(name + "_random", stats);
}

TEST_P(Box2dPhysical, ExtremeMotorVectorsKeepTheInvariants) {
  // Every motor value at -1 or +1: the fastest movements a DMP makes.
  const std::string name = GetParam();
  Environment env(load_profile(name), EngineKind::box2d, ContactMode::physical);
  const int dims = env.motor_dims();
  PhysicalStats stats;
  Outcome o;
  Motor m(dims);
  for (int bits = 0; bits < (1 << dims); ++bits) {
    for (int d = 0; d < dims; ++d) m[d] = (bits >> d) & 1 ? 1.0 : -1.0;
    env.execute(m, true, o);
    check_physical(env, o, name + " extreme " + std::to_string(bits), stats);
    if (HasFatalFailure()) return;
  }
  report(name + "_extreme", stats);
}

// Degenerate command trajectories, named: tool movements (every third of the
// committed data) with the gripper toggling every step, or with every joint
// jumping between -1 and +1 (alternating, or at random) from the step at
// which the analytic engine grasps, so that a stick is in the hand near the
// sphere, or from the step at which it catches the sphere; and constant rows
// at the limits, where the arm jumps to a corner.
std::vector<std::pair<std::string, CommandTrajectory>> degenerate_commands(
    const std::string& name) {
  auto profile = load_profile(name);
  Environment analytic(profile, EngineKind::analytic);
  const std::vector<Motor> tools = read_motors(tool_data_path(name), analytic.motor_dims());
  std::vector<std::pair<std::string, CommandTrajectory>> cases;
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> coin(0, 1);
  for (std::size_t n = 0; n < tools.size(); n += 3) {
    const CommandTrajectory base = analytic.commands(tools[n]);
    const Outcome reference = analytic.execute(tools[n], true);
    std::size_t grasp = 0;  // the first step with a stick in the hand
    while (grasp + 1 < base.size() && !reference.states[grasp + 1].sticks[0].held &&
           !reference.states[grasp + 1].sticks[1].held)
      ++grasp;
    CommandTrajectory toggling = base;
    for (std::size_t t = 0; t < toggling.size(); ++t) toggling[t][kJoints] = t % 2 ? -1.0 : 1.0;
    CommandTrajectory jumping = base, random = base;
    for (std::size_t t = grasp + 1; t < base.size(); ++t) {
      for (int j = 0; j < kJoints; ++j) {
        jumping[t][j] = ((t + j) % 2 ? 1.0 : -1.0);
        random[t][j] = coin(rng) ? 1.0 : -1.0;
      }
      jumping[t][kJoints] = random[t][kJoints] = -1.0;  // held all along
    }
    const std::string what = name + " tool " + std::to_string(n);
    cases.emplace_back(what + " toggling", toggling);
    cases.emplace_back(what + " jumping", jumping);
    cases.emplace_back(what + " random jumps", random);
    // Once the analytic engine has caught the sphere: jumping joints from there.
    std::size_t caught = grasp;
    while (caught + 1 < base.size() && reference.states[caught + 1].sphere_caught_by == 0) ++caught;
    if (caught + 1 < base.size()) {
      CommandTrajectory carrying = base;
      for (std::size_t t = caught + 1; t < base.size(); ++t) {
        for (int j = 0; j < kJoints; ++j) carrying[t][j] = ((t + j) % 2 ? 1.0 : -1.0);
      }
      cases.emplace_back(what + " jumping with the sphere", carrying);
    }
  }
  for (int bits = 0; bits < 16; ++bits) {
    CommandTrajectory corner(profile->environment.dmp.steps);
    for (CommandRow& row : corner)
      for (int d = 0; d < kDofs; ++d) row[d] = (bits >> d) & 1 ? 1.0 : -1.0;
    cases.emplace_back(name + " corner " + std::to_string(bits), corner);
  }
  return cases;
}

TEST_P(Box2dPhysical, DegenerateCommandsKeepTheInvariants) {
  const std::string name = GetParam();
  Environment env(load_profile(name), EngineKind::box2d, ContactMode::physical);
  PhysicalStats stats;
  for (const auto& [what, commands] : degenerate_commands(name)) {
    check_physical(env, env.execute_commands(commands, true), what, stats);
    if (HasFatalFailure()) return;
  }
  report(name + "_degenerate", stats);
  EXPECT_GT(stats.sphere_moved, 0) << "the degenerate cases must hit the sphere";
}

// Kinematic contact under the same commands: finite, a held stick on the
// hand, a caught sphere on its stick's far end.
TEST_P(Box2dPhysical, DegenerateCommandsInKinematicContact) {
  const std::string name = GetParam();
  auto profile = load_profile(name);
  const EnvironmentDef& env = profile->environment;
  Environment box2d(profile, EngineKind::box2d, ContactMode::kinematic);
  double max_gap = 0;
  int caught = 0;
  for (const auto& [what, commands] : degenerate_commands(name)) {
    const Outcome o = box2d.execute_commands(commands, true);
    for (double v : o.sensory) ASSERT_TRUE(std::isfinite(v)) << what;
    for (std::size_t t = 1; t < o.states.size(); ++t) {
      const SceneState& s = o.states[t];
      ASSERT_TRUE(finite_state(s)) << what << " step " << t;
      const ArmPose pose = arm_pose(env.arm, s.joints);
      for (int i = 0; i < kSticks; ++i) {
        if (!s.sticks[i].held) continue;
        const double gap = distance(s.sticks[i].handle, pose.hand());
        max_gap = std::max(max_gap, gap);
        EXPECT_LE(gap, 0.01) << what << " step " << t;
      }
      if (s.sphere_caught_by != 0) {
        const int i = s.sphere_caught_by - 1;
        const StickState& st = s.sticks[i];
        EXPECT_LT(distance(s.sphere, far_end(st.handle, st.angle, env.sticks[i].length)), 1e-9)
            << what << " step " << t;
      }
    }
    caught += o.states.back().sphere_caught_by != 0;
  }
  std::cout << "[box2d kinematic] " << name << " degenerate: max held-stick gap to the hand "
            << max_gap << ", sphere caught in " << caught << "\n";
  EXPECT_GT(caught, 0);
}

TEST_P(Box2dPhysical, ToolMovementsPushTheSphere) {
  const std::string name = GetParam();
  auto profile = load_profile(name);
  Environment analytic(profile, EngineKind::analytic);
  Environment env(profile, EngineKind::box2d, ContactMode::physical);
  const std::vector<Motor> tools = read_motors(tool_data_path(name), env.motor_dims());
  PhysicalStats stats;
  int analytic_moved = 0, both_moved = 0;
  Outcome oa, o;
  for (std::size_t n = 0; n < tools.size(); ++n) {
    analytic.execute(tools[n], false, oa);
    env.execute(tools[n], true, o);
    const int before = stats.sphere_moved;
    check_physical(env, o, name + " tool " + std::to_string(n), stats);
    if (HasFatalFailure()) return;
    if (!(oa.final.sphere == profile->environment.sphere.rest)) {
      ++analytic_moved;
      both_moved += stats.sphere_moved > before;
    }
  }
  report(name + "_tools", stats);
  std::cout << "[box2d physical] " << name << ": the sphere moved in " << both_moved << " of the "
            << analytic_moved << " tool movements that move it analytically\n";
  EXPECT_GE(analytic_moved, 100);
  EXPECT_GE(both_moved, analytic_moved / 4);
}

INSTANTIATE_TEST_SUITE_P(Box2dEngine, Box2dPhysical, testing::Values("paper", "cogsci2016"));

// ---- 3. determinism ----------------------------------------------------------

void expect_identical(const Outcome& a, const Outcome& b, const std::string& what) {
  EXPECT_EQ(a.sensory, b.sensory) << what;
  EXPECT_EQ(final_state_columns(a.final), final_state_columns(b.final)) << what;
  ASSERT_EQ(a.states.size(), b.states.size()) << what;
  for (std::size_t t = 0; t < a.states.size(); ++t) {
    const SceneState& x = a.states[t];
    const SceneState& y = b.states[t];
    bool same = x.joints == y.joints && x.gripper == y.gripper && x.sphere == y.sphere &&
                x.sphere_angle == y.sphere_angle && x.sphere_caught_by == y.sphere_caught_by;
    for (int i = 0; i < kSticks; ++i) {
      same = same && x.sticks[i].handle == y.sticks[i].handle &&
             x.sticks[i].angle == y.sticks[i].angle && x.sticks[i].held == y.sticks[i].held;
    }
    EXPECT_TRUE(same) << what << " step " << t;
  }
}

class Box2dDeterminism : public testing::TestWithParam<ContactMode> {};

TEST_P(Box2dDeterminism, SameInputSameOutput) {
  auto profile = load_profile("paper");
  Environment one(profile, EngineKind::box2d, GetParam());
  Environment two(profile, EngineKind::box2d, GetParam());
  std::vector<Motor> motors = read_motors(tool_data_path("paper"), one.motor_dims());
  motors.resize(40);
  for (const Motor& m : random_motors(20, one.motor_dims(), 3)) motors.push_back(m);
  // Twice in one instance, and in a second instance that ran the motors in
  // the opposite order: no history may leak from one movement to the next.
  std::vector<Outcome> first;
  for (const Motor& m : motors) first.push_back(one.execute(m, true));
  std::vector<Outcome> reversed(motors.size());
  for (std::size_t i = motors.size(); i-- > 0;) reversed[i] = two.execute(motors[i], true);
  for (std::size_t i = 0; i < motors.size(); ++i) {
    expect_identical(first[i], one.execute(motors[i], true), "again " + std::to_string(i));
    expect_identical(first[i], reversed[i], "other instance " + std::to_string(i));
  }
}

std::string run_command(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  EXPECT_EQ(pclose(pipe), 0) << command;
  return out;
}

TEST_P(Box2dDeterminism, SameOutputAcrossProcesses) {
  const std::string contact(to_string(GetParam()));
  auto profile = load_profile("paper");
  Environment env(profile, EngineKind::box2d, GetParam());
  std::vector<Motor> motors = read_motors(tool_data_path("paper"), env.motor_dims());
  motors.resize(30);
  const std::string input = testing::TempDir() + "box2d_determinism_" + contact + ".csv";
  std::string expected;
  {
    std::ofstream in(input);
    for (const Motor& m : motors) {
      in << format_row(m) << "\n";
      const Outcome o = env.execute(m);
      std::vector<double> row = o.sensory;
      for (double v : final_state_columns(o.final)) row.push_back(v);
      expected += format_row(row) + "\n";
    }
  }
  const std::string command = std::string(TOOLUSE_BIN) +
                              " execute --profile paper --engine box2d --contact " + contact +
                              " --final-state --input " + input;
  const std::string a = run_command(command);
  const std::string b = run_command(command);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, expected) << "another process computes what this one does";
}

INSTANTIATE_TEST_SUITE_P(Box2dEngine, Box2dDeterminism,
                         testing::Values(ContactMode::kinematic, ContactMode::physical),
                         [](const auto& info) { return std::string(to_string(info.param)); });

// ---- 4. hand-built cases -------------------------------------------------------

class Box2dHandBuilt : public testing::TestWithParam<ContactMode> {};

TEST_P(Box2dHandBuilt, ZeroCommandsGiveTheRestVector) {
  for (const char* name : {"paper", "cogsci2016"}) {
    auto profile = load_profile(name);
    Environment analytic(profile, EngineKind::analytic);
    Environment box2d(profile, EngineKind::box2d, GetParam());
    const CommandTrajectory zero(profile->environment.dmp.steps, CommandRow{0, 0, 0, 0});
    const Outcome a = analytic.execute_commands(zero, true);
    const Outcome b = box2d.execute_commands(zero, true);
    ASSERT_EQ(a.sensory.size(), b.sensory.size());
    for (std::size_t j = 0; j < a.sensory.size(); ++j)
      EXPECT_NEAR(a.sensory[j], b.sensory[j], 1e-6) << name << " dim " << j;
    // Only the hand goes through Box2D's float arithmetic; the sticks and the
    // sphere never move and keep their exact rest values.
    for (std::size_t j = 9; j < a.sensory.size(); ++j)
      EXPECT_EQ(a.sensory[j], b.sensory[j]) << name << " dim " << j;
    for (const SceneState& s : b.states) {
      EXPECT_EQ(s.joints, (JointAngles{0, 0, 0}));
      EXPECT_EQ(s.sphere_caught_by, 0);
    }
  }
}

// Joint angles (units of pi) that put the hand at `hand` with the last link
// pointing at `direction` (units of pi), elbow `sign`.
JointAngles inverse_kinematics(const ArmDef& arm, Vec2 hand, double direction, double sign) {
  const auto& l = arm.link_lengths;
  const Vec2 wrist = hand - l[2] * Vec2{std::cos(kPi * direction), std::sin(kPi * direction)};
  const double d2 = squared_norm(wrist);
  const double elbow = sign * std::acos((d2 - l[0] * l[0] - l[1] * l[1]) / (2 * l[0] * l[1]));
  const double a1 = std::atan2(wrist.y, wrist.x) -
                    std::atan2(l[1] * std::sin(elbow), l[0] + l[1] * std::cos(elbow));
  JointAngles q;
  q[0] = a1 / kPi - arm.base_angle;
  q[1] = elbow / kPi;
  q[2] = direction - (a1 + elbow) / kPi;
  for (double& v : q) v = wrap_angle(v);
  return q;
}

// Reach stick 2's handle with the gripper open, close it there, then carry
// the stick so that its far end ends on the sphere.
TEST_P(Box2dHandBuilt, GraspOfStickTwoAndTheSphere) {
  auto profile = load_profile("paper");
  const EnvironmentDef& env = profile->environment;
  const JointAngles at_handle = inverse_kinematics(env.arm, env.sticks[1].handle, 0.0, -1);
  const double up = 0.5;
  const Vec2 under_sphere = env.sphere.rest - env.sticks[1].length * Vec2{0, 1};
  const JointAngles at_sphere = inverse_kinematics(env.arm, under_sphere, up, -1);
  ASSERT_LT(distance(arm_pose(env.arm, at_handle).hand(), env.sticks[1].handle), 1e-9);
  ASSERT_LT(distance(arm_pose(env.arm, at_sphere).hand(), under_sphere), 1e-9);

  CommandTrajectory commands(env.dmp.steps);
  for (int t = 0; t < env.dmp.steps; ++t) {
    JointAngles q;
    for (int j = 0; j < kJoints; ++j) {
      if (t < 20) {
        q[j] = at_handle[j] * (t + 1) / 20.0;
      } else if (t < 30) {
        q[j] = at_handle[j];
      } else {
        q[j] = at_handle[j] + (at_sphere[j] - at_handle[j]) * std::min(1.0, (t - 29) / 15.0);
      }
    }
    commands[t] = {q[0], q[1], q[2], t < 20 ? 1.0 : -1.0};
  }
  Environment analytic(profile, EngineKind::analytic);
  Environment box2d(profile, EngineKind::box2d, GetParam());
  const Outcome a = analytic.execute_commands(commands, true);
  const Outcome b = box2d.execute_commands(commands, true);
  EXPECT_EQ(a.final.held, 2);
  EXPECT_EQ(b.final.held, 2) << "box2d grasps stick 2 as the analytic engine does";
  EXPECT_FALSE(b.states[20].sticks[1].held);
  EXPECT_TRUE(b.states[21].sticks[1].held) << "grasped when the gripper closes, at step 20";
  EXPECT_FALSE(events_of(b).stick_moved[0]);
  EXPECT_EQ(a.states.back().sphere_caught_by, 2);
  if (GetParam() == ContactMode::kinematic) {
    EXPECT_EQ(events_of(b), events_of(a));
    EXPECT_LT(distance(b.final.sphere, a.final.sphere), 0.01);
  } else {
    // Pushed by the far end, not carried: it moved, towards the push.
    EXPECT_GT(distance(b.final.sphere, env.sphere.rest), 0.05);
    EXPECT_EQ(b.states.back().sphere_caught_by, 0);
  }
}

// Physical contact: stick 2, held on the stretched arm, sweeps through where
// the sphere lies, from a quarter turn to its right to a quarter turn to its
// left, in 8 movement steps down to 1 (the far end then moves 0.5 per
// world step, five sphere diameters). A tunnelling stick would leave the
// sphere where it was; a pushing one drives it along, to the left.
TEST(Box2dEngine, FastSweepPushesTheSphereInsteadOfTunnelling) {
  auto profile = load_profile("paper");
  const EnvironmentDef& env = profile->environment;
  const JointAngles at_handle = inverse_kinematics(env.arm, env.sticks[1].handle, 0.0, -1);
  const JointAngles right{-0.25, 0, 0}, left{0.25, 0, 0};  // stretched, at 45 and 135 degrees
  Environment box2d(profile, EngineKind::box2d, ContactMode::physical);
  for (int sweep = 1; sweep <= 8; sweep *= 2) {
    CommandTrajectory commands(env.dmp.steps);
    for (int t = 0; t < env.dmp.steps; ++t) {
      auto blend = [](const JointAngles& a, const JointAngles& b, double f) {
        f = std::clamp(f, 0.0, 1.0);
        return JointAngles{a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f,
                           a[2] + (b[2] - a[2]) * f};
      };
      JointAngles q = blend({0, 0, 0}, at_handle, (t + 1) / 20.0);  // reach the handle
      if (t >= 25) q = blend(at_handle, right, (t - 24) / 10.0);    // carry it to the right
      if (t >= 36) q = blend(right, left, (t - 35.0) / sweep);      // the sweep
      commands[t] = {q[0], q[1], q[2], t < 20 ? 1.0 : -1.0};
    }
    const Outcome o = box2d.execute_commands(commands, true);
    const std::string what = "sweep over " + std::to_string(sweep) + " steps";
    ASSERT_TRUE(o.states[36].sticks[1].held) << what;
    EXPECT_EQ(o.states[36].sphere, env.sphere.rest) << what << ": untouched before the sweep";
    const Vec2 s = o.final.sphere;
    EXPECT_GT(distance(s, env.sphere.rest), env.box2d.sphere_radius) << what;
    EXPECT_LT(s.x, env.sphere.rest.x - env.box2d.sphere_radius) << what << ": pushed to the left";
    EXPECT_LT(distance(o.states[env.dmp.steps - 1].sphere, s), 1e-6)
        << what << ": the table's friction stops it once nothing pushes it";
    std::cout << "[box2d physical] " << what << ": sphere pushed to (" << s.x << ", " << s.y
              << ")\n";
  }
}

INSTANTIATE_TEST_SUITE_P(Box2dEngine, Box2dHandBuilt,
                         testing::Values(ContactMode::kinematic, ContactMode::physical),
                         [](const auto& info) { return std::string(to_string(info.param)); });

// ---- settings -------------------------------------------------------------------

TEST(Box2dEngine, SettingsAreValidated) {
  std::ifstream in(assets_dir() + "/profiles/paper.toml");
  std::stringstream text;
  text << in.rdbuf();
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string s = text.str();
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
    auto doc = std::make_shared<const toml::table>(toml::parse(s));
    return parse_profile(doc, "edited.toml", "edited");
  };
  EXPECT_NO_THROW(edited("link_taper = 0.3", "link_taper = 1.0"));
  EXPECT_THROW(edited("link_taper = 0.3", "link_taper = 1.5"), core::InputError);
  EXPECT_THROW(edited("carried_mass = 1.0e-5", "carried_mass = 0.0"), core::InputError);
  EXPECT_THROW(edited("wall_half_extent = 2.5", "wall_half_extent = 0.01"), core::InputError);
  // Walls a held stick could reach are refused when the engine is made.
  auto near_walls = edited("wall_half_extent = 2.5", "wall_half_extent = 1.2");
  // The error names the profile's file and the line of the value.
  const std::string before = text.str().substr(0, text.str().find("wall_half_extent = 2.5"));
  const auto line = 1 + std::count(before.begin(), before.end(), '\n');
  try {
    Environment e(near_walls, EngineKind::box2d, ContactMode::physical);
    ADD_FAILURE() << "walls within reach accepted";
  } catch (const core::InputError& e) {
    // 0 + 1.0 (the arm) + 0.6 (the long stick) + 2 x 0.05 (the sphere).
    EXPECT_EQ(std::string(e.what()),
              "edited.toml:" + std::to_string(line) +
                  ": environment.box2d.wall_half_extent: 1.2 puts the walls within reach of a "
                  "held stick (1.7) under physical contact");
  }
  // The library's own check, for an environment built without a file.
  try {
    make_box2d_engine(near_walls->environment, ContactMode::physical);
    ADD_FAILURE() << "walls within reach accepted by make_box2d_engine";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "box2d.wall_half_extent = 1.2 puts the walls within reach of a held stick (1.7)");
  }
  EXPECT_NO_THROW(Environment(near_walls, EngineKind::box2d, ContactMode::kinematic));
}

}  // namespace
}  // namespace tooluse::sim
