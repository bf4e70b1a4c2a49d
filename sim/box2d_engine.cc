// The box2d engine (docs/model.md §3): the arm is three Box2D bodies driven by
// revolute-joint motors; the two contact modes differ in how the sticks and
// the sphere take part.
//
// - kinematic: one world. A held stick is a dynamic body welded to the last
//   link, a caught sphere a dynamic body welded to its stick's far end; free
//   sticks and the free sphere are static bodies. Nothing has a shape, so the
//   broad phase and the contact solver have no work at all.
// - physical: two worlds stepped in lockstep, the arm's and the table's (the
//   sticks, the sphere, the walls); run_physical says why.
//
// The boxes are floor regions, decided by the sphere's centre
// (box_containing): nothing touches them, so they are not bodies.
//
// Each movement rebuilds its worlds from the static description, so that no
// solver state (warm-start impulses, contact caches, broad-phase trees)
// carries over: the outcome depends only on the commands (docs/architecture.md §4).
#include "sim/box2d_engine.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "core/error.h"
#include "sim/box2d_arm.h"
#include "sim/box2d_bodies.h"

namespace tooluse::sim {

namespace {

using namespace box2d;  // NOLINT: the engine is made of these bodies

constexpr double kPi = 3.14159265358979323846;

// One movement's commands, clipped as the arm clips them (docs/model.md §2.2).
struct StepCommand {
  JointAngles joints;
  double gripper;  // G': +1 open, -1 closed
  double change;   // (G - G')/2: +1 closes now, -1 opens now
};

StepCommand step_command(const CommandRow& row, double previous_gripper) {
  StepCommand c;
  for (int j = 0; j < kJoints; ++j) c.joints[j] = std::clamp(row[j], -1.0, 1.0);
  c.gripper = std::clamp(row[kJoints], -1.0, 1.0) >= 0 ? 1.0 : -1.0;
  c.change = (previous_gripper - c.gripper) / 2;
  return c;
}

// The joint targets of sub-step k (1..n) of a movement step: the commanded
// positions interpolated from the previous step's, so that the motors follow
// the trajectory rather than jump to each row.
JointAngles interpolate(const JointAngles& from, const JointAngles& to, int k, int n) {
  JointAngles q;
  const double f = static_cast<double>(k) / n;
  for (int j = 0; j < kJoints; ++j) q[j] = from[j] + (to[j] - from[j]) * f;
  return q;
}

class Box2dEngine final : public Engine {
 public:
  Box2dEngine(const EnvironmentDef& env, ContactMode contact)
      : env_(env),
        s_(env.box2d),
        contact_(contact),
        layout_(env),
        arm_({env.arm.link_lengths.begin(), env.arm.link_lengths.end()}, env.arm.base,
             env.arm.base_angle, env.box2d),
        h_(env.dmp.dt / env.box2d.substeps) {}

  void run(const CommandTrajectory& commands, bool record_states, Outcome& out) override {
    observations_.resize(commands.size());
    out.states.clear();
    if (contact_ == ContactMode::kinematic) {
      run_kinematic(commands, record_states, out);
    } else {
      run_physical(commands, record_states, out);
    }
    // The worlds are dropped now rather than at the next movement: nothing
    // of this one may leak into the next.
    arm_world_.reset();
    table_world_.reset();
  }

 private:
  // What the engine keeps of each stick between world steps.
  struct Stick {
    b2Body* body = nullptr;
    b2Joint* weld = nullptr;  // kinematic contact only
    Pose pose;                // handle and direction
    bool held = false;
  };

  void reset_sticks() {
    for (int i = 0; i < kSticks; ++i) {
      sticks_[i] = Stick{};
      sticks_[i].pose = {env_.sticks[i].handle, kPi * env_.sticks[i].angle};
    }
  }

  Vec2 far_end_of(int i) const {
    return far_end(sticks_[i].pose.position, sticks_[i].pose.angle / kPi, env_.sticks[i].length);
  }

  void world_step(b2World& world) {
    world.Step(static_cast<float>(h_), s_.velocity_iterations, s_.position_iterations);
  }

  void record(const StepCommand& c, int t, bool record_states, std::vector<SceneState>& states) {
    StepObservation& o = observations_[t];
    o.hand = arm_.hand();
    o.gripper = c.gripper;
    for (int i = 0; i < kSticks; ++i) o.stick_ends[i] = far_end_of(i);
    if (!record_states) return;
    SceneState s;
    for (int j = 0; j < kJoints; ++j) s.joints[j] = arm_.joint_angle(j);
    s.gripper = c.gripper;
    for (int i = 0; i < kSticks; ++i) {
      s.sticks[i].handle = sticks_[i].pose.position;
      s.sticks[i].angle = wrap_angle(sticks_[i].pose.angle / kPi);
      s.sticks[i].held = sticks_[i].held;
    }
    s.sphere = sphere_.position;
    s.sphere_angle = sphere_.angle;
    s.sphere_caught_by = caught_by_;
    states.push_back(s);
  }

  void finish(Outcome& out) {
    assemble_sensory(env_, layout_, observations_, sphere_.position, out.sensory);
    out.final.hand = arm_.hand();
    for (int i = 0; i < kSticks; ++i) out.final.stick_ends[i] = far_end_of(i);
    out.final.sphere = sphere_.position;
    out.final.held = (sticks_[0].held ? 1 : 0) + (sticks_[1].held ? 2 : 0);
    out.final.box = box_containing(env_.boxes, sphere_.position);
  }

  // ---- kinematic contact -------------------------------------------------

  void run_kinematic(const CommandTrajectory& commands, bool record_states, Outcome& out) {
    b2World& world = arm_world_.emplace(b2Vec2(0, 0));
    world.SetAllowSleeping(false);      // the motors drive every step; nothing should freeze
    world.SetContinuousPhysics(false);  // nothing has a shape: no time of impact to find
    world.SetWarmStarting(false);       // see sim/box2d_arm.h
    b2Body* ground = make_static_body(world, {}, 0);
    reset_sticks();
    for (Stick& st : sticks_) st.body = make_static_body(world, st.pose.position, st.pose.angle);
    sphere_ = {env_.sphere.rest, 0};
    caught_by_ = 0;
    b2Body* sphere = make_static_body(world, sphere_.position, 0);
    // The arm last: Box2D lists bodies newest first, and the island search
    // must start at link 1 even when a welded stick or sphere is dynamic.
    arm_.build(world, ground);
    const float l3 = static_cast<float>(env_.arm.link_lengths[kJoints - 1]);
    const double tol2 = env_.grasp_tolerance * env_.grasp_tolerance;
    const double catch2 = env_.sphere.catch_radius * env_.sphere.catch_radius;
    if (record_states) out.states.push_back(rest_state(env_));

    JointAngles previous{};  // the arm starts at rest
    double previous_gripper = 0;
    for (std::size_t t = 0; t < commands.size(); ++t) {
      const StepCommand c = step_command(commands[t], previous_gripper);
      // A release (the gripper opens) needs no pose, so it happens before the
      // sub-steps: the stick stays exactly where it was at the previous
      // movement step (docs/model.md §2.3) instead of being carried and put back.
      if (c.change != 0) {
        for (Stick& st : sticks_) {
          if (!st.held) continue;
          world.DestroyJoint(st.weld);
          st.weld = nullptr;
          st.body->SetType(b2_staticBody);  // also zeroes its velocity
          st.held = false;
        }
      }
      for (int k = 1; k <= s_.substeps; ++k) {
        arm_.steer(interpolate(previous, c.joints, k, s_.substeps), h_);
        world_step(world);
      }
      // Grasp and follow (docs/model.md §2.3) with the hand Box2D reached; a held
      // stick is put exactly on the hand, as the rule says, which also
      // removes whatever the weld gave during the sub-steps.
      const b2Vec2 hand = to_b2(arm_.hand());
      const float hand_angle = static_cast<float>(arm_.hand_angle());
      for (Stick& st : sticks_) {
        if (!st.held && c.change == 1 && squared_norm(to_vec(hand) - st.pose.position) < tol2) {
          st.body->SetTransform(hand, hand_angle);
          st.weld = weld(world, arm_.last_link(), b2Vec2(l3, 0), st.body, s_);
          st.held = true;
        } else if (st.held) {
          st.body->SetTransform(hand, hand_angle);
        }
        if (st.held) st.pose = {to_vec(hand), hand_angle};
      }
      // Catch and carry (docs/model.md §2.4) with the far ends of the Box2D sticks.
      for (int i = 0; i < kSticks; ++i) {
        const int id = i + 1;
        const int other = kSticks - i;
        const Vec2 end = far_end_of(i);
        const bool catches = caught_by_ != other && caught_by_ != id &&
                             squared_norm(end - sphere_.position) < catch2;
        if (caught_by_ != id && !catches) continue;
        sphere->SetTransform(to_b2(end), sphere->GetAngle());
        if (catches) {
          const float length = static_cast<float>(env_.sticks[i].length);
          weld(world, sticks_[i].body, b2Vec2(length, 0), sphere, s_);
          caught_by_ = id;
        }
        sphere_ = {end, sphere->GetAngle()};
      }
      record(c, static_cast<int>(t), record_states, out.states);
      previous = c.joints;
      previous_gripper = c.gripper;
    }
    finish(out);
  }

  // ---- physical contact --------------------------------------------------

  // Two worlds in lockstep. Each sub-step first steps the arm, then moves
  // every held stick, a kinematic body of the table world, with the velocity
  // that brings it onto the hand's new pose by the end of the table's step.
  // Why: a welded dynamic stick tunnels through the sphere at fast rotations
  // and, as a bullet, is knocked out of the hand (docs/architecture.md §4); a kinematic
  // stick has infinite mass and Box2D runs a time of impact between it and
  // the dynamic sphere, so it pushes without tunnelling. In one world the
  // stick would have to aim at where the hand will be after the same step
  // (unknown: the motors are solved in it); with the arm stepped first it
  // aims at where the hand is, and stays on it to float precision. The
  // price is a second Step per sub-step.
  //
  // Only held sticks touch the sphere. A free stick lies still and cannot be
  // pushed (the grasp rule), so as an obstacle it would let a held stick
  // squeeze the sphere between two infinite masses, where no solver can keep
  // them apart; lying flat on the table, it lets the sphere roll over it.
  // There is no catch: the sphere goes where the contacts push it
  // (sphere_caught_by stays 0), and the sphere's friction joint to the ground
  // and its damping stop it once nothing pushes.
  b2Body* build_table(b2World& world) {
    world.SetAllowSleeping(true);  // the sphere sleeps until a stick touches it
    world.SetContinuousPhysics(true);
    b2Body* ground = make_static_body(world, {}, 0);
    add_walls(world, s_);  // the sphere can never leave
    for (int i = 0; i < kSticks; ++i) {
      Stick& st = sticks_[i];
      st.body = make_static_body(world, st.pose.position, st.pose.angle);
      const float length = static_cast<float>(env_.sticks[i].length);
      add_stick_box(st.body, b2Vec2(length / 2, 0), length / 2, 0, s_);
    }
    return add_disc(world, ground, env_.sphere.rest, kStickBit | kWallBit, s_);
  }

  void run_physical(const CommandTrajectory& commands, bool record_states, Outcome& out) {
    b2World& arm_world = arm_world_.emplace(b2Vec2(0, 0));
    arm_world.SetAllowSleeping(false);
    arm_world.SetContinuousPhysics(false);
    arm_world.SetWarmStarting(false);
    arm_.build(arm_world, make_static_body(arm_world, {}, 0));
    b2World& table = table_world_.emplace(b2Vec2(0, 0));
    reset_sticks();
    b2Body* sphere = build_table(table);
    sphere_ = {env_.sphere.rest, 0};
    caught_by_ = 0;
    const double tol2 = env_.grasp_tolerance * env_.grasp_tolerance;
    if (record_states) out.states.push_back(rest_state(env_));

    JointAngles previous{};
    double previous_gripper = 0;
    for (std::size_t t = 0; t < commands.size(); ++t) {
      const StepCommand c = step_command(commands[t], previous_gripper);
      if (c.change != 0) {  // release before the sub-steps, as in kinematic contact
        for (Stick& st : sticks_) {
          if (!st.held) continue;
          st.body->SetType(b2_staticBody);
          set_stick_contact(st.body, false);
          st.held = false;
        }
      }
      for (int k = 1; k <= s_.substeps; ++k) {
        arm_.steer(interpolate(previous, c.joints, k, s_.substeps), h_);
        world_step(arm_world);
        bool moving = sphere->IsAwake();
        for (Stick& st : sticks_) {
          if (!st.held) continue;
          aim(st.body, to_b2(arm_.hand()), static_cast<float>(arm_.hand_angle()), h_);
          moving = true;
        }
        // With no stick held and the sphere asleep every table body is static
        // or asleep, and a Step would change nothing at all (its only state,
        // the previous step length, is the same for every step): skipping it
        // saves most of the table's cost in the movements that use no tool.
        if (moving) world_step(table);
      }
      // A grasped stick is brought into the hand ("at once", docs/model.md §2.3) by a
      // sweep of extra table steps while the arm waits, not by a teleport,
      // which could drop it onto the sphere.
      const b2Vec2 hand = to_b2(arm_.hand());
      const float hand_angle = static_cast<float>(arm_.hand_angle());
      bool grasped = false;
      for (Stick& st : sticks_) {
        if (!st.held && c.change == 1 && squared_norm(to_vec(hand) - st.pose.position) < tol2) {
          st.body->SetType(b2_kinematicBody);
          set_stick_contact(st.body, true);
          st.held = true;
          grasped = true;
        }
      }
      if (grasped) {
        for (int k = s_.substeps; k >= 1; --k) {
          for (Stick& st : sticks_) {
            if (st.held) aim(st.body, hand, hand_angle, k * h_);
          }
          world_step(table);
        }
      }
      for (Stick& st : sticks_) st.pose.read(*st.body);
      sphere_.read(*sphere);
      record(c, static_cast<int>(t), record_states, out.states);
      previous = c.joints;
      previous_gripper = c.gripper;
    }
    finish(out);
  }

  const EnvironmentDef& env_;
  const Box2dSettings& s_;
  ContactMode contact_;
  SensoryLayout layout_;
  Box2dArm arm_;
  double h_;  // seconds per world step
  std::optional<b2World> arm_world_;
  std::optional<b2World> table_world_;  // physical contact only
  std::array<Stick, kSticks> sticks_;
  Pose sphere_;
  int caught_by_ = 0;
  std::vector<StepObservation> observations_;
};

}  // namespace

std::string walls_within_reach(const EnvironmentDef& env) {
  double longest = 0;
  for (const StickDef& s : env.sticks) longest = std::max(longest, s.length);
  const double reach = std::abs(env.arm.base.x) + std::abs(env.arm.base.y) + env.arm.reach() +
                       longest + 2 * env.box2d.sphere_radius;
  if (env.box2d.wall_half_extent > reach) return {};
  // Shortest form (std::to_string printed 300 digits for an arm of 1e300).
  std::ostringstream m;
  m << env.box2d.wall_half_extent << " puts the walls within reach of a held stick (" << reach
    << ")";
  return m.str();
}

std::unique_ptr<Engine> make_box2d_engine(const EnvironmentDef& env, ContactMode contact) {
  if (contact == ContactMode::physical) {
    if (const std::string why = walls_within_reach(env); !why.empty()) {
      throw core::InputError("box2d.wall_half_extent = " + why);
    }
  }
  return std::make_unique<Box2dEngine>(env, contact);
}

}  // namespace tooluse::sim
