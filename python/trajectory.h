#pragma once
// A movement's positions at every step, as NumPy arrays: the one shape of
// data for every scene (tooluse.Trajectory, docs/python.md "Trajectories").
// The classic engines record SceneState (joint angles, sticks by handle and
// angle); any other scene's record SceneFrame (points): both become the same
// arrays here.
#include <pybind11/pybind11.h>

#include "sim/outcome.h"
#include "sim/profile.h"

namespace tooluse::python {

// The recorded steps of `o` (an execution with record_states, or the rest):
// o.states in the classic scene, o.frames in any other. A dict of
//   arm (T, P, 2): base, each joint, the hand;  joints (T, L): relative
//   joint angles, units of pi;  gripper (T,);  stick_handle, stick_end,
//   stick_bend (T, n, 2);  stick_angle (T, n);  stick_held (T, n) bool;
//   objects (T, m, 2);  stick_names, object_names (lists).
pybind11::dict trajectory_arrays(const sim::Profile& profile, const sim::Outcome& o);

}  // namespace tooluse::python
