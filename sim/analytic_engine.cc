#include "sim/analytic_engine.h"

#include <algorithm>
#include <cassert>

namespace tooluse::sim {

AnalyticEngine::AnalyticEngine(const EnvironmentDef& env)
    : env_(env), layout_(env), catch_bound_(env) {}

void AnalyticEngine::move_stick(int i, const ArmPose& pose, SceneState& s,
                                std::array<Vec2, kSticks>& ends) const {
  StickState& st = s.sticks[i];
  st.handle = pose.hand();
  st.angle = pose.hand_angle;
  ends[i] = far_end(st.handle, st.angle, env_.sticks[i].length);
}

void AnalyticEngine::sphere_step(const std::array<bool, kSticks>& out_of_reach, double catch2,
                                 SceneState& s, const std::array<Vec2, kSticks>& ends) {
  // Caught by a far end within the catch radius, then carried.
  const auto near = [&](int i) {
    return !out_of_reach[i] && squared_norm(ends[i] - s.sphere) < catch2;
  };
  if (s.sphere_caught_by == 1 || (s.sphere_caught_by != 2 && near(0))) {
    s.sphere = ends[0];
    s.sphere_caught_by = 1;
  }
  if (s.sphere_caught_by == 2 || (s.sphere_caught_by != 1 && near(1))) {
    s.sphere = ends[1];
    s.sphere_caught_by = 2;
  }
}

void AnalyticEngine::run(const CommandTrajectory& commands, bool record_states, Outcome& out) {
  const int steps = static_cast<int>(commands.size());
  observations_.resize(steps);
  const double tol2 = env_.grasp_tolerance * env_.grasp_tolerance;
  const double catch2 = env_.sphere.catch_radius * env_.sphere.catch_radius;

  SceneState s = rest_state(env_);
  std::array<Vec2, kSticks> ends;
  for (int i = 0; i < kSticks; ++i) ends[i] = env_.sticks[i].far_end();
  out.states.clear();
  if (record_states) out.states.push_back(s);

  // Which steps are observed: the hand is needed there, at a gripper closing
  // (a grasp test) and while a stick is held; elsewhere the trigonometry is
  // skipped, which is most of the cost of a movement.
  std::vector<char>& sampled = sampled_;
  sampled.assign(steps, 0);
  for (int t : env_.sensory.sample_steps) {
    if (t < steps) sampled[t] = 1;
  }
  if (steps > 0) sampled[steps - 1] = 1;

  // A step at which a stick is only carried skips the trigonometry when
  // catch_bound_ shows that no held far end can catch the sphere (or the
  // sphere is already caught): the held sticks' state then lags behind the
  // arm. The next computed step with a stick held overwrites it; a release
  // is the one step that reads it (the stick stays where the step before
  // left it), so the lagging step's pose is computed there, the same call
  // on the same angles. Observed steps and the last one are never skipped,
  // and recording every state turns skipping off.
  const bool may_skip = !record_states && catch_bound_.usable();
  bool lagging = false;
  JointAngles lag_joints{};

  double previous_gripper = 0;  // the state before step 0: no grasp or release at step 0
  ArmPose pose{};
  for (int t = 0; t < steps; ++t) {
    for (int j = 0; j < kJoints; ++j) s.joints[j] = std::clamp(commands[t][j], -1.0, 1.0);
    const double gripper = std::clamp(commands[t][kJoints], -1.0, 1.0) >= 0 ? 1.0 : -1.0;
    const double change = (previous_gripper - gripper) / 2;  // +1 closes now, -1 opens now
    const bool any_held = s.sticks[0].held || s.sticks[1].held;
    const bool carried = any_held && change == 0;

    if (lagging && change == -1) {
      pose = arm_pose(env_.arm, lag_joints);
      for (int i = 0; i < kSticks; ++i) {
        if (s.sticks[i].held) move_stick(i, pose, s, ends);
      }
      lagging = false;  // (a carried sphere follows below, as at every step)
    }
    if (may_skip && carried && !sampled[t]) {
      const std::array<bool, kSticks> held{s.sticks[0].held, s.sticks[1].held};
      if (s.sphere_caught_by != 0 || catch_bound_.outside(s.joints, held, s.sphere)) {
        lagging = true;
        lag_joints = s.joints;
        // The held sticks are out of reach; a stick not held may still
        // meet a free sphere. (A sphere carried by a held stick takes its
        // lagging end, as it did at the step before.)
        sphere_step(held, catch2, s, ends);
        s.gripper = gripper;
        previous_gripper = gripper;
        continue;
      }
    }

    const bool need_hand = sampled[t] || change == 1 || carried;
    if (need_hand) pose = arm_pose(env_.arm, s.joints);
    const Vec2 hand = pose.hand();

    for (int i = 0; i < kSticks; ++i) {
      StickState& st = s.sticks[i];
      if (!st.held) {
        if (change == 1 && squared_norm(hand - st.handle) < tol2) {
          st.held = true;
          move_stick(i, pose, s, ends);
        }
      } else if (change == 0) {
        move_stick(i, pose, s, ends);
      } else {
        st.held = false;  // released: it stays where it was at the previous step
      }
    }
    if (carried) lagging = false;

    sphere_step({false, false}, catch2, s, ends);

    s.gripper = gripper;
    previous_gripper = gripper;
    if (sampled[t]) observations_[t] = {hand, gripper, ends};
    if (record_states) out.states.push_back(s);
  }
  assert(!lagging);  // the last step is observed, hence computed

  assemble_sensory(env_, layout_, observations_, s.sphere, out.sensory);
  // The last step is always observed, so `pose` is already the final
  // joints' (the same call on the same angles); without steps, the rest's.
  out.final.hand = steps > 0 ? pose.hand() : arm_pose(env_.arm, s.joints).hand();
  out.final.stick_ends = ends;
  out.final.sphere = s.sphere;
  out.final.held = (s.sticks[0].held ? 1 : 0) + (s.sticks[1].held ? 2 : 0);
  out.final.box = box_containing(env_.boxes, s.sphere);
}

}  // namespace tooluse::sim
