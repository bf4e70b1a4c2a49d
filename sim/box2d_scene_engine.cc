// The Box2D engine of any scene. Its two contact modes are the classic
// Box2D engine's (sim/box2d_engine.cc says why each is built as it is),
// with vectors of elements where that engine has two sticks and a sphere,
// and the scene's rules (grasp tolerance per stick, catches by kind, walks,
// bent sticks, perturbed joints, sensory noise) where it has the classic
// ones. The order of every body, joint and floating-point operation is the
// classic engine's, so that the classic scene gives its outcomes bit for
// bit: that equality is this engine's test.
#include "sim/box2d_scene_engine.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <tuple>

#include "core/error.h"
#include "sim/box2d_arm.h"
#include "sim/box2d_bodies.h"
#include "sim/kinematics.h"
#include "sim/scene_engine.h"
#include "sim/scene_random.h"
#include "sim/scene_readout.h"
#include "sim/scene_rules.h"

namespace tooluse::sim {

namespace {

using namespace box2d;  // NOLINT: the engine is made of these bodies

constexpr double kPi = 3.14159265358979323846;

// A pushable disc of physical contact: moved by any stick, drawn as a disc.
bool pushed(const SceneObject& o) {
  return o.movable() && std::find(o.moved_by.begin(), o.moved_by.end(), "any") != o.moved_by.end();
}

// The stick's far end in its own frame (the handle at the origin, along x).
b2Vec2 local_end(const SceneStick& def) {
  if (def.bend_at >= 1) return b2Vec2(static_cast<float>(def.length), 0);
  const double rest = def.length * (1.0 - def.bend_at);
  return b2Vec2(static_cast<float>(def.length * def.bend_at + rest * std::cos(kPi * def.bend_angle)),
                static_cast<float>(rest * std::sin(kPi * def.bend_angle)));
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

class Box2dSceneEngine final : public SceneRunner {
 public:
  Box2dSceneEngine(const SceneDef& scene, const Box2dSettings& settings, double dt, int steps,
                   ContactMode contact, std::uint64_t seed)
      : scene_(scene),
        s_(settings),
        contact_(contact),
        readout_(scene, steps),
        random_(seed),
        arm_(scene.arm.link_lengths, scene.arm.base, scene.arm.base_angle, settings),
        rest_arm_(scene_rest_frame(scene).arm),
        h_(dt / settings.substeps) {}

  void run(std::span<const double> commands, bool record_states, Outcome& out) override {
    const int steps = static_cast<int>(commands.size()) / scene_.arm.dofs();
    reset();
    out.frames.clear();
    if (record_states) record(out);
    readout_.start();
    if (contact_ == ContactMode::kinematic) {
      run_kinematic(commands, steps, record_states, out);
    } else {
      run_physical(commands, steps, record_states, out);
    }
    readout_.finish(hand_, frames_, objects_, out);
    // The worlds are dropped now rather than at the next movement: nothing
    // of this one may leak into the next.
    arm_world_.reset();
    table_world_.reset();
  }

  void seed(std::uint64_t seed) override { random_.seed(seed); }
  std::string random_state() const override { return random_.state(); }
  void set_random_state(const std::string& state) override { random_.set_state(state); }

 private:
  struct Stick {
    b2Body* body = nullptr;
    b2Joint* weld = nullptr;  // kinematic contact only
    Pose pose;                // handle and direction
    bool held = false;
  };

  void reset() {
    const std::size_t n = scene_.sticks.size();
    sticks_.assign(n, Stick{});
    frames_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      sticks_[i].pose = {scene_.sticks[i].handle, kPi * scene_.sticks[i].angle};
      update_frame(i);
    }
    objects_.resize(scene_.objects.size());
    for (std::size_t i = 0; i < objects_.size(); ++i) objects_[i] = scene_.objects[i].rest;
    object_bodies_.assign(objects_.size(), nullptr);
    object_welds_.assign(objects_.size(), nullptr);
    caught_by_.assign(objects_.size(), -1);
    targets_.assign(scene_.arm.links(), 0.0);
    previous_.assign(scene_.arm.links(), 0.0);  // the arm starts at rest
    substep_.assign(scene_.arm.links(), 0.0);
    gripper_ = 0;
    hand_ = rest_arm_.back();
  }

  // The frame of stick i from its pose: the far end from the angle in
  // units of pi, as the classic engine computes it.
  void update_frame(std::size_t i) {
    StickFrame& f = frames_[i];
    f.handle = sticks_[i].pose.position;
    f.angle = sticks_[i].pose.angle / kPi;
    f.held = sticks_[i].held;
    place_stick(scene_.sticks[i], f);
  }

  void record(Outcome& out) {
    SceneFrame frame;
    if (arm_world_) {
      for (int j = 0; j < arm_.links(); ++j) frame.arm.push_back(arm_.joint(j));
      frame.arm.push_back(arm_.hand());
    } else {  // the rest, before the worlds are built
      frame.arm = rest_arm_;
    }
    frame.gripper = gripper_;
    frame.sticks = frames_;
    for (StickFrame& s : frame.sticks) s.angle = wrap_angle(s.angle);
    frame.objects = objects_;
    out.frames.push_back(std::move(frame));
  }

  void world_step(b2World& world) {
    world.Step(static_cast<float>(h_), s_.velocity_iterations, s_.position_iterations);
  }

  // The command of step t: the joint targets, the gripper and its change
  // (+1 closes now, -1 opens now; never without a gripper).
  double command(std::span<const double> commands, int t) {
    const double* row = &commands[static_cast<std::size_t>(t) * scene_.arm.dofs()];
    joint_targets(scene_.arm, row, targets_);
    const double gripper = gripper_state(scene_.arm, row);
    const double change = scene_.arm.gripper ? (gripper_ - gripper) / 2 : 0.0;
    gripper_ = gripper;
    return change;
  }

  void steer(int k) {
    const double f = static_cast<double>(k) / s_.substeps;
    for (std::size_t j = 0; j < targets_.size(); ++j) {
      substep_[j] = previous_[j] + (targets_[j] - previous_[j]) * f;
    }
    arm_.steer(substep_, h_);
  }

  bool grasps(std::size_t i, double change) const {
    const double tol = scene_.sticks[i].grasp_tolerance;
    return !sticks_[i].held && change == 1 &&
           squared_norm(hand_ - sticks_[i].pose.position) < tol * tol;
  }

  // A held stick's angle: the hand's, plus its noise if it has some.
  double held_angle(std::size_t i, float hand_angle) {
    const double noise = scene_.sticks[i].angle_noise;
    return noise > 0 ? hand_angle + kPi * noise * random_.gaussian() : hand_angle;
  }

  void end_of_step(int t, bool record_states, Outcome& out) {
    for (std::size_t i = 0; i < sticks_.size(); ++i) update_frame(i);
    if (readout_.samples_at(t)) readout_.sample(hand_, gripper_, frames_, objects_, random_);
    if (record_states) record(out);
    previous_ = targets_;
  }

  // ---- kinematic contact -------------------------------------------------

  void run_kinematic(std::span<const double> commands, int steps, bool record_states,
                     Outcome& out) {
    b2World& world = arm_world_.emplace(b2Vec2(0, 0));
    world.SetAllowSleeping(false);
    world.SetContinuousPhysics(false);
    world.SetWarmStarting(false);  // see sim/box2d_arm.h
    b2Body* ground = make_static_body(world, {}, 0);
    for (Stick& st : sticks_) st.body = make_static_body(world, st.pose.position, st.pose.angle);
    for (std::size_t i = 0; i < objects_.size(); ++i) {
      if (scene_.objects[i].movable()) object_bodies_[i] = make_static_body(world, objects_[i], 0);
    }
    // The arm last: Box2D lists bodies newest first, and the island search
    // must start at link 1 even when a welded stick or object is dynamic.
    arm_.build(world, ground);
    const b2Vec2 hand_anchor(static_cast<float>(arm_.last_length()), 0);

    for (int t = 0; t < steps; ++t) {
      const double change = command(commands, t);
      if (change != 0) {  // a release needs no pose: before the sub-steps
        for (Stick& st : sticks_) {
          if (!st.held) continue;
          world.DestroyJoint(st.weld);
          st.weld = nullptr;
          st.body->SetType(b2_staticBody);
          st.held = false;
        }
      }
      for (int k = 1; k <= s_.substeps; ++k) {
        steer(k);
        world_step(world);
      }
      hand_ = arm_.hand();
      const b2Vec2 hand = to_b2(hand_);
      const float hand_angle = static_cast<float>(arm_.hand_angle());
      for (std::size_t i = 0; i < sticks_.size(); ++i) {
        Stick& st = sticks_[i];
        const bool grasped = grasps(i, change);
        if (!grasped && !st.held) continue;
        const double angle = held_angle(i, hand_angle);
        // A weld keeps the relative angle it was made with: a noisy stick,
        // turned to a new angle each step, is welded anew at it, or the
        // weld would pull it back and twist the last link.
        const bool noisy = st.held && scene_.sticks[i].angle_noise > 0;
        if (noisy) world.DestroyJoint(st.weld);
        st.body->SetTransform(hand, static_cast<float>(angle));
        if (grasped || noisy) {
          st.weld = weld(world, arm_.last_link(), hand_anchor, st.body, s_);
          st.held = true;
        }
        st.pose = {hand_, angle};
        update_frame(i);
      }
      for (std::size_t i = 0; i < objects_.size(); ++i) {
        const SceneObject& def = scene_.objects[i];
        if (def.walks()) {
          walk(def, objects_[i], random_);
          continue;
        }
        if (!def.movable()) continue;
        int& by = caught_by_[i];
        const bool catches =
            by < 0 && (by = catching_stick(scene_, static_cast<int>(i), objects_[i], frames_)) >= 0;
        if (by < 0) continue;
        b2Body* body = object_bodies_[i];
        const Vec2 end = frames_[by].end;
        const bool noisy = !catches && sticks_[by].held && scene_.sticks[by].angle_noise > 0;
        if (noisy) world.DestroyJoint(object_welds_[i]);  // its stick turned: welded anew
        body->SetTransform(to_b2(end), body->GetAngle());
        if (catches || noisy) {
          object_welds_[i] = weld(world, sticks_[by].body, local_end(scene_.sticks[by]), body, s_);
        }
        objects_[i] = end;
      }
      end_of_step(t, record_states, out);
    }
  }

  // ---- physical contact --------------------------------------------------

  void build_table(b2World& world) {
    world.SetAllowSleeping(true);
    world.SetContinuousPhysics(true);
    b2Body* ground = make_static_body(world, {}, 0);
    add_walls(world, s_);
    for (std::size_t i = 0; i < sticks_.size(); ++i) {
      Stick& st = sticks_[i];
      const SceneStick& def = scene_.sticks[i];
      st.body = make_static_body(world, st.pose.position, st.pose.angle);
      if (def.bend_at >= 1) {
        const float length = static_cast<float>(def.length);
        add_stick_box(st.body, b2Vec2(length / 2, 0), length / 2, 0, s_);
      } else {  // two boxes, the far one turned at the bend
        const float first = static_cast<float>(def.length * def.bend_at);
        const float rest = static_cast<float>(def.length * (1.0 - def.bend_at));
        const float turn = static_cast<float>(kPi * def.bend_angle);
        add_stick_box(st.body, b2Vec2(first / 2, 0), first / 2, 0, s_);
        add_stick_box(st.body, b2Vec2(first + rest / 2 * std::cos(turn), rest / 2 * std::sin(turn)),
                      rest / 2, turn, s_);
      }
    }
    for (std::size_t i = 0; i < objects_.size(); ++i) {
      if (!pushed(scene_.objects[i])) continue;
      // Discs push each other too.
      object_bodies_[i] = add_disc(world, ground, objects_[i], kStickBit | kWallBit | kDiscBit, s_);
    }
  }

  void run_physical(std::span<const double> commands, int steps, bool record_states,
                    Outcome& out) {
    b2World& arm_world = arm_world_.emplace(b2Vec2(0, 0));
    arm_world.SetAllowSleeping(false);
    arm_world.SetContinuousPhysics(false);
    arm_world.SetWarmStarting(false);
    arm_.build(arm_world, make_static_body(arm_world, {}, 0));
    b2World& table = table_world_.emplace(b2Vec2(0, 0));
    build_table(table);

    for (int t = 0; t < steps; ++t) {
      const double change = command(commands, t);
      if (change != 0) {
        for (Stick& st : sticks_) {
          if (!st.held) continue;
          st.body->SetType(b2_staticBody);
          set_stick_contact(st.body, false);
          st.held = false;
        }
      }
      for (int k = 1; k <= s_.substeps; ++k) {
        steer(k);
        world_step(arm_world);
        bool moving = false;
        for (const b2Body* b : object_bodies_) moving = moving || (b && b->IsAwake());
        for (Stick& st : sticks_) {
          if (!st.held) continue;
          aim(st.body, to_b2(arm_.hand()), static_cast<float>(arm_.hand_angle()), h_);
          moving = true;
        }
        // Nothing held and every disc asleep: a Step would change nothing.
        if (moving) world_step(table);
      }
      hand_ = arm_.hand();
      const b2Vec2 hand = to_b2(hand_);
      const float hand_angle = static_cast<float>(arm_.hand_angle());
      bool grasped = false;
      for (std::size_t i = 0; i < sticks_.size(); ++i) {
        if (!grasps(i, change)) continue;
        Stick& st = sticks_[i];
        st.body->SetType(b2_kinematicBody);
        set_stick_contact(st.body, true);
        st.held = true;
        grasped = true;
      }
      if (grasped) {  // brought into the hand by a sweep of table steps
        for (int k = s_.substeps; k >= 1; --k) {
          for (Stick& st : sticks_) {
            if (st.held) aim(st.body, hand, hand_angle, k * h_);
          }
          world_step(table);
        }
      }
      for (Stick& st : sticks_) st.pose.read(*st.body);
      for (std::size_t i = 0; i < objects_.size(); ++i) {
        const SceneObject& def = scene_.objects[i];
        if (def.walks()) {
          walk(def, objects_[i], random_);
        } else if (b2Body* b = object_bodies_[i]) {
          Pose p{objects_[i], 0};
          p.read(*b);
          objects_[i] = p.position;
        }
      }
      end_of_step(t, record_states, out);
    }
  }

  const SceneDef& scene_;
  const Box2dSettings& s_;
  ContactMode contact_;
  SceneReadout readout_;
  SceneRandom random_;
  Box2dArm arm_;
  std::vector<Vec2> rest_arm_;  // base, joints and hand at rest (the analytic rest frame)
  double h_;  // seconds per world step
  std::optional<b2World> arm_world_;
  std::optional<b2World> table_world_;  // physical contact only
  std::vector<Stick> sticks_;
  std::vector<StickFrame> frames_;
  std::vector<Vec2> objects_;
  std::vector<b2Body*> object_bodies_;  // movable (kinematic) or pushed (physical) objects
  std::vector<b2Joint*> object_welds_;  // kinematic: a caught object's weld to its stick
  std::vector<int> caught_by_;          // kinematic: the stick carrying each object, -1 none
  std::vector<double> targets_, previous_, substep_;
  double gripper_ = 0;
  Vec2 hand_;
};

}  // namespace

Box2dSceneRefusal box2d_scene_refusal(const SceneDef& scene, const Box2dSettings& settings,
                                      ContactMode contact) {
  if (contact == ContactMode::kinematic) {
    // A weld holds rigidly only when the welded body is light beside its
    // parent: the links taper from the base out, and on a long arm the last
    // one can be lighter than a carried stick, which then drags the hand
    // (measured on the 7-link example: 4 mm off the analytic hand with a
    // carried mass of 1.4 times the last link's, 0.1 mm with a hundredth).
    // The most the hand can carry: a stick and every object its end can catch.
    if (!scene.arm.gripper || scene.sticks.empty()) return {};  // nothing is ever welded
    int bodies = 0;
    for (const SceneStick& st : scene.sticks) {
      int caught = 0;
      for (const SceneObject& o : scene.objects) caught += o.movable() && moves(o, st);
      bodies = std::max(bodies, 1 + caught);
    }
    const double taper = std::pow(settings.link_taper, scene.arm.links() - 1);
    const double last_mass = settings.link_mass * taper, last_inertia = settings.link_inertia * taper;
    for (const auto& [key, carried, link] :
         {std::tuple{"carried_mass", settings.carried_mass, last_mass},
          std::tuple{"carried_inertia", settings.carried_inertia, last_inertia}}) {
      if (bodies * carried > link / 10) {
        std::ostringstream m;
        m << carried << " is not light beside the last of the arm's " << scene.arm.links()
          << " links (" << link << ", link_" << (std::string(key) == "carried_mass" ? "mass" : "inertia")
          << " x link_taper^" << scene.arm.links() - 1 << "): the hand may carry " << bodies
          << " welded bodies (a stick and what its end catches), which would drag it; give "
             "[environment.box2d] a value of at most a tenth of the link's over "
          << bodies;
        return {"box2d", -1, key, m.str()};
      }
    }
    return {};
  }
  for (std::size_t i = 0; i < scene.sticks.size(); ++i) {
    const SceneStick& s = scene.sticks[i];
    if (s.angle_noise > 0) {
      return {"sticks", static_cast<int>(i), "angle_noise",
              "stick '" + s.name +
                  "' has angle noise; under physical contact a held stick is a body the hand "
                  "carries, at the hand's angle: run this scene with --contact kinematic"};
    }
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    if (!o.movable() || o.walks()) continue;  // nothing touches it: the same in every mode
    if (!pushed(o)) {
      return {"objects", static_cast<int>(i), "moved_by",
              "object '" + o.name + "' is moved only by " + join(o.moved_by) +
                  " ends, a catch that physical contact has no counterpart of (there held "
                  "sticks push discs with their bodies, whatever their ends): run this scene "
                  "with --contact kinematic"};
    }
    if (o.shape != "disc") {
      return {"objects", static_cast<int>(i), "shape",
              "object '" + o.name + "' is a " + o.shape +
                  "; physical contact pushes discs only (shape = \"disc\", of radius "
                  "box2d.sphere_radius)"};
    }
  }
  double longest = 0;
  for (const SceneStick& s : scene.sticks) longest = std::max(longest, s.length);
  double reach = 0;
  for (double l : scene.arm.link_lengths) reach += l;
  const double extent = std::abs(scene.arm.base.x) + std::abs(scene.arm.base.y) + reach + longest +
                        2 * settings.sphere_radius;
  if (!(settings.wall_half_extent > extent)) {
    std::ostringstream m;
    m << settings.wall_half_extent << " puts the walls within reach of a held stick (" << extent
      << ") under physical contact";
    return {"box2d", -1, "wall_half_extent", m.str()};
  }
  return {};
}

std::unique_ptr<SceneRunner> make_box2d_scene_engine(const SceneDef& scene,
                                                     const Box2dSettings& settings, double dt,
                                                     int steps, ContactMode contact,
                                                     std::uint64_t seed) {
  if (const Box2dSceneRefusal r = box2d_scene_refusal(scene, settings, contact); !r.why.empty()) {
    throw core::InputError(r.key + ": " + r.why);
  }
  return std::make_unique<Box2dSceneEngine>(scene, settings, dt, steps, contact, seed);
}

}  // namespace tooluse::sim
