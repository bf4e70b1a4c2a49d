// Numerical soak (docs/reliability.md §4): many random and degenerate
// movements through one engine and contact mode, with the invariants checked
// at every step the outcome records: every number finite, the sphere inside
// its bounds, a held stick on the hand; also that a movement repeated gives
// the same outcome, that out-of-range motor values are clipped (docs/model.md §2.7)
// and that non-finite ones are refused. Not a unit test: a million movements
// take minutes. Exit 0 only when no invariant was violated.
//
//   numerical_soak [--movements N] [--engine analytic|box2d]
//                  [--contact kinematic|physical] [--seed S] [--profile NAME]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "sim/environment.h"

namespace {

using namespace tooluse::sim;
using Motor = std::vector<double>;

// ---- movements ---------------------------------------------------------------

enum class Kind {
  random,         // uniform in [-1,1]^dims: what motor babbling executes
  all_minus_one,  // every value at a bound
  all_plus_one,
  all_zero,           // the rest movement
  alternating,        // +1,-1,+1,... and -1,+1,-1,...
  just_inside,        // every value one ulp inside a bound, random signs
  one_dof_extreme,    // the values of one DOF at +1 or -1, the others 0
  repeated,           // the previous random movement again: the same outcome
  out_of_range,       // finite values beyond [-1,1]: the same outcome as clipped
  refused,            // NaN, infinite, wrong length: must throw, never execute
  extreme_commands,   // a command trajectory of random +-1: joints at full speed
  toggling_commands,  // a random movement's trajectory, the gripper toggling every step
  // Random movements seldom grasp (about 1 in 150) and more seldom touch the
  // sphere: these put a stick in the hand near it.
  tool_movement,  // a random movement with which the analytic engine grasps a stick
  tool_jumping,   // its trajectory, the joints jumping at random between -1 and +1 after the grasp
};
constexpr int kKinds = 14;
constexpr std::array<const char*, kKinds> kKindNames = {
    "random",           "all_minus_one",     "all_plus_one",  "all_zero",     "alternating",
    "just_inside",      "one_dof_extreme",   "repeated",      "out_of_range", "refused",
    "extreme_commands", "toggling_commands", "tool_movement", "tool_jumping"};
// Three movements in four are random; the fourth goes through these in turn.
constexpr std::array kDegenerate = {
    Kind::all_minus_one, Kind::all_plus_one,     Kind::all_zero,          Kind::alternating,
    Kind::just_inside,   Kind::one_dof_extreme,  Kind::repeated,          Kind::out_of_range,
    Kind::refused,       Kind::extreme_commands, Kind::toggling_commands, Kind::tool_movement,
    Kind::tool_jumping};

Kind kind_of(long long i) {
  if (i % 4 != 3) return Kind::random;
  return kDegenerate[(i / 4) % kDegenerate.size()];
}

Motor uniform_motor(std::mt19937_64& rng, int dims) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Motor m(dims);
  for (double& x : m) x = u(rng);
  return m;
}

// The values of DOF `dof` (its weights, and its goal when the profile has
// one) at `value`, every other value 0.
Motor one_dof(const DmpDef& dmp, int dof, double value) {
  Motor m(dmp.motor_dims(), 0.0);
  for (int b = 0; b < dmp.basis_per_dof; ++b) m[dof * dmp.basis_per_dof + b] = value;
  if (dmp.goal_in_motor) m[dmp.basis_per_dof * kDofs + dof] = value;
  return m;
}

// Finite values beyond the bounds (and some inside): one ulp out, up to
// 1000 out, the largest double.
Motor out_of_range_motor(std::mt19937_64& rng, int dims) {
  std::uniform_int_distribution<int> pick(0, 3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Motor m(dims);
  for (double& x : m) {
    const double sign = u(rng) < 0 ? -1.0 : 1.0;
    switch (pick(rng)) {
      case 0:
        x = sign * std::nextafter(1.0, 2.0);
        break;
      case 1:
        x = sign * (1.0 + 1000.0 * std::abs(u(rng)));
        break;
      case 2:
        x = sign * std::numeric_limits<double>::max();
        break;
      default:
        x = u(rng);
    }
  }
  m[0] = std::numeric_limits<double>::max();  // at least one out of range
  return m;
}

// A random movement with which `analytic` grasps a stick, and the first step
// with a stick in the hand; `tries` counts the analytic executions.
std::pair<Motor, std::size_t> tool_movement(Environment& analytic, std::mt19937_64& rng,
                                            Outcome& scratch, long long& tries) {
  for (;;) {
    ++tries;
    Motor m = uniform_motor(rng, analytic.motor_dims());
    analytic.execute(m, true, scratch);
    for (std::size_t t = 1; t < scratch.states.size(); ++t) {
      const SceneState& s = scratch.states[t];
      if (s.sticks[0].held || s.sticks[1].held) return {m, t - 1};
    }
  }
}

// ---- invariants --------------------------------------------------------------

// What an outcome must satisfy, derived from the profile and the engine.
struct Limits {
  // A held stick's handle against the hand the engine itself used (the
  // final hand, the unclipped hand samples of the sensory vector).
  double hand_gap_engine = 0;
  // ... against the hand computed from the recorded joint angles, at every step.
  double hand_gap_joints = 0;
  // physical contact: the walls, max(|x|, |y|) of the sphere's centre;
  // otherwise the sphere is at rest or on a stick's far end: |sphere - base|.
  bool walls = false;
  double sphere_limit = 0;
};

// Box2D 2.4's b2_linearSlop: its position solver stops once every joint is
// within this, and lets contacts overlap by about this much.
constexpr double kBox2dLinearSlop = 0.005;

Limits limits_for(const Environment& env) {
  const EnvironmentDef& e = env.profile().environment;
  double longest = 0;
  for (const StickDef& s : e.sticks) longest = std::max(longest, s.length);
  Limits l;
  if (env.engine() == EngineKind::analytic) {
    // The recorded joints are the clipped commands from which the engine
    // computed the hand: the same function, bit for bit.
    l.sphere_limit = e.arm.reach() + longest + 1e-12;  // rounding of the sums
    return l;
  }
  // Box2D's hand is the tip of its last link: each revolute joint may come
  // apart by up to the linear slop, which the hand from the angles ignores.
  l.hand_gap_joints = kJoints * kBox2dLinearSlop;
  if (*env.contact() == ContactMode::kinematic) {
    l.sphere_limit = e.arm.reach() + l.hand_gap_joints + longest;
    return l;  // the engine puts a held stick exactly on Box2D's hand
  }
  // A held stick is a kinematic body driven onto the hand each world step;
  // what is left is float rounding (ulp 1.2e-7 at 1), a few ulps per step.
  l.hand_gap_engine = 1e-5;
  l.walls = true;
  // The disc may sink into a wall by Box2D's contact slop, which a fast
  // sphere's time of impact can overshoot a little (tests/sim: 0.02 allowed).
  l.sphere_limit = e.box2d.wall_half_extent - e.box2d.sphere_radius + 4 * kBox2dLinearSlop;
  return l;
}

struct Stats {
  std::array<long long, kKinds> movements{};
  long long executions = 0;  // out_of_range runs twice (the clipped vector too)
  long long searches = 0;    // analytic executions that looked for tool movements
  long long steps_checked = 0;
  long long held_steps = 0;
  std::map<std::string, long long> violations;
  double max_gap_engine = 0;
  double max_gap_joints = 0;
  double max_abs = 0;  // over every coordinate recorded
  Vec2 sphere_min{1e300, 1e300}, sphere_max{-1e300, -1e300};
  double max_sphere_radius = 0;  // |sphere - base|
  std::array<long long, kSticks> grasped{};
  long long both_grasped = 0;
  long long sphere_moved = 0;
  long long sphere_caught = 0;  // analytic and kinematic: caught on a far end
};

// What the violation messages name: the movement and how to replay it.
struct Current {
  long long index = 0;
  Kind kind = Kind::random;
  const Motor* motor = nullptr;
};

void violation(Stats& st, const Current& c, const std::string& invariant,
               const std::string& detail) {
  if (++st.violations[invariant] > 5) return;  // the first few of each are enough
  std::cerr << "VIOLATION " << invariant << ": movement " << c.index << " ("
            << kKindNames[static_cast<int>(c.kind)] << "): " << detail;
  if (c.motor) {
    std::cerr << "; motor";
    char buf[32];
    for (double v : *c.motor) {
      std::snprintf(buf, sizeof buf, " %.17g", v);
      std::cerr << buf;
    }
  }
  std::cerr << "\n";
}

void note(Stats& st, Vec2 p) { st.max_abs = std::max({st.max_abs, std::abs(p.x), std::abs(p.y)}); }

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

bool finite_state(const SceneState& s) {
  bool ok = std::isfinite(s.gripper) && finite(s.sphere) && std::isfinite(s.sphere_angle);
  for (double q : s.joints) ok = ok && std::isfinite(q);
  for (const StickState& k : s.sticks) ok = ok && finite(k.handle) && std::isfinite(k.angle);
  return ok;
}

void check_gap(Stats& st, const Current& c, double gap, double limit, double& max, int stick,
               std::size_t step, const char* against) {
  max = std::max(max, gap);
  if (!(gap <= limit)) {
    violation(st, c, std::string("held stick off the hand (") + against + ")",
              "stick " + std::to_string(stick + 1) + " step " + std::to_string(step) + " gap " +
                  std::to_string(gap));
  }
}

void check(const Environment& env, const Limits& lim, const Outcome& o, const Current& c,
           Stats& st) {
  const EnvironmentDef& e = env.profile().environment;
  for (double v : o.sensory) {
    if (!std::isfinite(v)) return violation(st, c, "non-finite value", "sensory vector");
  }
  for (double v : final_state_columns(o.final)) {
    if (!std::isfinite(v)) return violation(st, c, "non-finite value", "final state");
  }
  if (o.states.size() != static_cast<std::size_t>(e.dmp.steps + 1)) {
    return violation(st, c, "missing states", std::to_string(o.states.size()) + " states");
  }
  std::array<bool, kSticks> held{};
  bool moved = false;
  for (std::size_t t = 0; t < o.states.size(); ++t) {
    const SceneState& s = o.states[t];
    if (!finite_state(s)) return violation(st, c, "non-finite value", "step " + std::to_string(t));
    ++st.steps_checked;
    const ArmPose pose = arm_pose(e.arm, s.joints);
    note(st, pose.hand());
    note(st, s.sphere);
    st.sphere_min = {std::min(st.sphere_min.x, s.sphere.x), std::min(st.sphere_min.y, s.sphere.y)};
    st.sphere_max = {std::max(st.sphere_max.x, s.sphere.x), std::max(st.sphere_max.y, s.sphere.y)};
    const double radius = distance(s.sphere, e.arm.base);
    st.max_sphere_radius = std::max(st.max_sphere_radius, radius);
    const double extent = lim.walls ? std::max(std::abs(s.sphere.x), std::abs(s.sphere.y)) : radius;
    if (!(extent <= lim.sphere_limit)) {
      violation(st, c, lim.walls ? "sphere outside the walls" : "sphere beyond reach",
                "step " + std::to_string(t) + " sphere (" + std::to_string(s.sphere.x) + ", " +
                    std::to_string(s.sphere.y) + ")");
    }
    moved = moved || !(s.sphere == e.sphere.rest);
    for (int i = 0; i < kSticks; ++i) {
      const StickState& k = s.sticks[i];
      note(st, k.handle);
      note(st, far_end(k.handle, k.angle, e.sticks[i].length));
      if (!k.held) continue;
      held[i] = true;
      ++st.held_steps;
      check_gap(st, c, distance(k.handle, pose.hand()), lim.hand_gap_joints, st.max_gap_joints, i,
                t, "joint angles");
    }
  }
  // The engine's own hand, where the outcome shows it: the final state and
  // the sampled hand (unless clipped). states[t + 1] is after step t.
  const SensoryLayout& layout = env.layout();
  const Interval& bounds = e.sensory.hand;
  for (std::size_t j = 0; j < e.sensory.sample_steps.size(); ++j) {
    const std::size_t t = e.sensory.sample_steps[j] + 1;
    const Vec2 hand{o.sensory[layout.column(Channel::hand_x, j)],
                    o.sensory[layout.column(Channel::hand_y, j)]};
    if (hand.x <= bounds.min || hand.x >= bounds.max || hand.y <= bounds.min ||
        hand.y >= bounds.max)
      continue;
    for (int i = 0; i < kSticks; ++i) {
      const StickState& k = o.states[t].sticks[i];
      if (k.held) {
        check_gap(st, c, distance(k.handle, hand), lim.hand_gap_engine, st.max_gap_engine, i, t,
                  "engine's hand");
      }
    }
  }
  for (int i = 0; i < kSticks; ++i) {
    const StickState& k = o.states.back().sticks[i];
    if (k.held) {
      check_gap(st, c, distance(k.handle, o.final.hand), lim.hand_gap_engine, st.max_gap_engine, i,
                o.states.size() - 1, "engine's hand");
    }
  }
  for (int i = 0; i < kSticks; ++i) st.grasped[i] += held[i];
  st.both_grasped += held[0] && held[1];
  st.sphere_moved += moved;
  st.sphere_caught += o.states.back().sphere_caught_by != 0;
}

bool same_state(const SceneState& a, const SceneState& b) {
  bool same = a.joints == b.joints && a.gripper == b.gripper && a.sphere == b.sphere &&
              a.sphere_angle == b.sphere_angle && a.sphere_caught_by == b.sphere_caught_by;
  for (int i = 0; i < kSticks; ++i) {
    same = same && a.sticks[i].handle == b.sticks[i].handle &&
           a.sticks[i].angle == b.sticks[i].angle && a.sticks[i].held == b.sticks[i].held;
  }
  return same;
}

// Bit for bit (the values are finite: check() ran first).
bool same_outcome(const Outcome& a, const Outcome& b) {
  return a.sensory == b.sensory && final_state_columns(a.final) == final_state_columns(b.final) &&
         std::equal(a.states.begin(), a.states.end(), b.states.begin(), b.states.end(), same_state);
}

// ---- the soak ------------------------------------------------------------------

struct Options {
  long long movements = 1000000;
  std::string engine = "analytic";
  std::string contact;  // empty: none for analytic, kinematic for box2d
  std::uint64_t seed = 1;
  std::string profile = "paper";
};

// One refused input, variant v of 6: NaN, +inf, -inf at a random index, a
// motor vector one value short, a command trajectory with a NaN, one row short.
// Returns whether it was refused with an InputError.
bool refuses(Environment& env, std::mt19937_64& rng, long long v, Outcome& out) {
  const int dims = env.motor_dims();
  const int steps = env.profile().environment.dmp.steps;
  constexpr double kBad[3] = {std::numeric_limits<double>::quiet_NaN(),
                              std::numeric_limits<double>::infinity(),
                              -std::numeric_limits<double>::infinity()};
  std::uniform_int_distribution<int> dim(0, dims - 1), step(0, steps - 1), dof(0, kDofs - 1);
  Motor m = uniform_motor(rng, dims);
  try {
    switch (v % 6) {
      case 0:
      case 1:
      case 2:
        m[dim(rng)] = kBad[v % 6];
        env.execute(m, true, out);
        break;
      case 3:
        m.pop_back();
        env.execute(m, true, out);
        break;
      case 4: {
        CommandTrajectory q = env.commands(m);
        q[step(rng)][dof(rng)] = kBad[0];
        env.execute_commands(q, true);
        break;
      }
      default: {
        CommandTrajectory q = env.commands(m);
        q.pop_back();
        env.execute_commands(q, true);
      }
    }
  } catch (const tooluse::core::InputError&) {
    return true;
  }
  return false;
}

int soak(const Options& opt) {
  std::optional<ContactMode> contact;
  if (!opt.contact.empty()) contact = parse_contact_mode(opt.contact);
  Environment env(load_profile(opt.profile), parse_engine_kind(opt.engine), contact);
  const EnvironmentDef& e = env.profile().environment;
  const Limits lim = limits_for(env);
  const int dims = env.motor_dims();
  std::mt19937_64 rng(opt.seed);
  std::uniform_int_distribution<int> coin(0, 1);

  Stats st;
  Outcome out, clipped_out, scratch;
  Environment analytic(env.shared_profile(), EngineKind::analytic);  // finds tool movements
  Motor last_random = uniform_motor(rng, dims);
  Outcome last_random_out;
  // The first outcome of each fixed movement, which every later run of it must equal.
  std::map<std::pair<Kind, long long>, Outcome> reference;
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();

  for (long long i = 0; i < opt.movements; ++i) {
    if (i > 0 && i % std::max(1LL, opt.movements / 10) == 0) {
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      std::cerr << "  " << i << " movements, " << s << " s\n";
    }
    const Kind kind = kind_of(i);
    const long long n = st.movements[static_cast<int>(kind)]++;  // earlier ones of this kind
    Current c{i, kind, nullptr};
    Motor m;
    std::optional<CommandTrajectory> commands;
    std::optional<long long> fixed;  // the variant of a fixed movement
    switch (kind) {
      case Kind::random:
        m = uniform_motor(rng, dims);
        break;
      case Kind::all_minus_one:
        m.assign(dims, -1.0);
        fixed = 0;
        break;
      case Kind::all_plus_one:
        m.assign(dims, 1.0);
        fixed = 0;
        break;
      case Kind::all_zero:
        m.assign(dims, 0.0);
        fixed = 0;
        break;
      case Kind::alternating:
        fixed = n % 2;
        for (int d = 0; d < dims; ++d) m.push_back((d + *fixed) % 2 ? -1.0 : 1.0);
        break;
      case Kind::just_inside:
        for (int d = 0; d < dims; ++d)
          m.push_back((coin(rng) ? 1.0 : -1.0) * std::nextafter(1.0, 0.0));
        break;
      case Kind::one_dof_extreme:
        fixed = n % (2 * kDofs);
        m = one_dof(e.dmp, static_cast<int>(*fixed / 2), *fixed % 2 ? -1.0 : 1.0);
        break;
      case Kind::repeated:
        m = last_random;
        break;
      case Kind::out_of_range:
        m = out_of_range_motor(rng, dims);
        break;
      case Kind::refused:
        if (!refuses(env, rng, n, out))
          violation(st, c, "bad input executed", "variant " + std::to_string(n % 6));
        continue;
      case Kind::extreme_commands: {
        CommandTrajectory q(e.dmp.steps);
        for (CommandRow& row : q)
          for (double& x : row) x = coin(rng) ? 1.0 : -1.0;
        commands = std::move(q);
        break;
      }
      case Kind::toggling_commands: {
        CommandTrajectory q = env.commands(uniform_motor(rng, dims));
        for (std::size_t t = 0; t < q.size(); ++t) q[t][kJoints] = t % 2 ? -1.0 : 1.0;
        commands = std::move(q);
        break;
      }
      case Kind::tool_movement:
        m = tool_movement(analytic, rng, scratch, st.searches).first;
        break;
      case Kind::tool_jumping: {
        const auto [tool, grasp] = tool_movement(analytic, rng, scratch, st.searches);
        CommandTrajectory q = env.commands(tool);
        for (std::size_t t = grasp + 1; t < q.size(); ++t) {
          for (int j = 0; j < kJoints; ++j) q[t][j] = coin(rng) ? 1.0 : -1.0;
          q[t][kJoints] = -1.0;  // closed: the stick stays in the hand
        }
        commands = std::move(q);
        break;
      }
    }
    c.motor = commands ? nullptr : &m;
    if (commands) {
      out = env.execute_commands(*commands, true);
    } else {
      env.execute(m, true, out);
    }
    ++st.executions;
    check(env, lim, out, c, st);

    if (fixed) {
      auto [it, first] = reference.try_emplace({kind, *fixed}, out);
      if (!first && !same_outcome(out, it->second))
        violation(st, c, "repeated movement differs", "from its first run");
    } else if (kind == Kind::random) {
      last_random = m;
      last_random_out = out;
    } else if (kind == Kind::repeated && !same_outcome(out, last_random_out)) {
      violation(st, c, "repeated movement differs", "from the movement before");
    } else if (kind == Kind::out_of_range) {
      Motor clip = m;
      for (double& x : clip) x = std::clamp(x, -1.0, 1.0);
      env.execute(clip, true, clipped_out);
      ++st.executions;
      if (!same_outcome(out, clipped_out))
        violation(st, c, "out-of-range motor not clipped", "differs from the clipped vector");
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;

  long long violations = 0;
  for (const auto& [name, count] : st.violations) violations += count;
  std::printf("numerical soak: profile %s, engine %s%s%s, seed %llu\n", opt.profile.c_str(),
              opt.engine.c_str(), env.contact() ? " " : "",
              env.contact() ? std::string(to_string(*env.contact())).c_str() : "",
              static_cast<unsigned long long>(opt.seed));
  std::printf(
      "movements %lld (executions %lld, steps checked %lld; analytic executions to find "
      "tool movements %lld)\n",
      opt.movements, st.executions, st.steps_checked, st.searches);
  for (int k = 0; k < kKinds; ++k) std::printf("  %-18s %lld\n", kKindNames[k], st.movements[k]);
  std::printf("invariant violations %lld\n", violations);
  for (const auto& [name, count] : st.violations)
    std::printf("  %-40s %lld\n", name.c_str(), count);
  std::printf(
      "bad inputs refused %lld of %lld\n",
      st.movements[static_cast<int>(Kind::refused)] -
          (st.violations.count("bad input executed") ? st.violations["bad input executed"] : 0),
      st.movements[static_cast<int>(Kind::refused)]);
  std::printf(
      "held-stick steps %lld; max hand-handle distance: %.3g vs the engine's hand (limit "
      "%.3g), %.3g vs the joint angles' hand (limit %.3g); grasp tolerance %.3g\n",
      st.held_steps, st.max_gap_engine, lim.hand_gap_engine, st.max_gap_joints, lim.hand_gap_joints,
      e.grasp_tolerance);
  std::printf("max |coordinate| %.6g\n", st.max_abs);
  std::printf(
      "sphere x in [%.6g, %.6g], y in [%.6g, %.6g], max |sphere - base| %.6g (limit: %s "
      "%.6g)\n",
      st.sphere_min.x, st.sphere_max.x, st.sphere_min.y, st.sphere_max.y, st.max_sphere_radius,
      lim.walls ? "max(|x|,|y|) <=" : "|sphere - base| <=", lim.sphere_limit);
  std::printf(
      "movements grasping stick 1 %lld, stick 2 %lld, both %lld; sphere moved %lld, "
      "caught %lld\n",
      st.grasped[0], st.grasped[1], st.both_grasped, st.sphere_moved, st.sphere_caught);
  std::printf("wall time %.1f s, CPU %.1f s, %.1f us per execution (wall)\n", wall, cpu,
              1e6 * wall / std::max(1LL, st.executions));
  return violations == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Numerical soak: random and degenerate movements, invariants checked at every step"};
  Options opt;
  app.add_option("--movements", opt.movements, "movements to make")
      ->check(CLI::Range(1LL, std::numeric_limits<long long>::max()))
      ->capture_default_str();
  app.add_option("--engine", opt.engine, "analytic or box2d")->capture_default_str();
  app.add_option("--contact", opt.contact, "box2d: kinematic (default) or physical");
  app.add_option("--seed", opt.seed, "seed of the movements' generator")->capture_default_str();
  app.add_option("--profile", opt.profile, "profile name or .toml path")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return soak(opt);
  } catch (const tooluse::core::InputError& e) {
    std::cerr << "numerical_soak: error: " << e.what() << "\n";
    return 2;
  }
}
