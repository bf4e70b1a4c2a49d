#include "sim/classic_frame.h"

#include "sim/kinematics.h"

namespace tooluse::sim {

SceneFrame classic_frame(const EnvironmentDef& env, const SceneState& state) {
  SceneFrame f;
  const ArmPose pose = arm_pose(env.arm, state.joints);
  f.arm.assign(pose.points.begin(), pose.points.end());
  f.gripper = state.gripper;
  f.sticks.resize(kSticks);
  for (int i = 0; i < kSticks; ++i) {
    const StickState& s = state.sticks[i];
    StickFrame& out = f.sticks[i];
    out.handle = s.handle;
    out.angle = s.angle;
    out.end = far_end(s.handle, s.angle, env.sticks[i].length);
    out.bend = out.end;
    out.held = s.held;
  }
  f.objects = {state.sphere};
  return f;
}

}  // namespace tooluse::sim
