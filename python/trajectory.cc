#include "python/trajectory.h"

#include <pybind11/numpy.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "sim/classic_frame.h"
#include "sim/kinematics.h"

namespace tooluse::python {

namespace py = pybind11;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The relative joint angles of an arm drawn by its points: each link's
// direction less the previous one's (the base's for the first), wrapped to
// [-1, 1) as the joints' clipped commands are. Only for the frames of a
// scene, whose engines record points: the classic ones record the angles.
void joints_from_points(const std::vector<sim::Vec2>& points, double base_angle, double* out) {
  double previous = base_angle;
  for (std::size_t j = 0; j + 1 < points.size(); ++j) {
    const sim::Vec2 d = points[j + 1] - points[j];
    const double a = std::atan2(d.y, d.x) / kPi;
    out[j] = sim::wrap_angle(a - previous);
    previous = a;
  }
}

}  // namespace

py::dict trajectory_arrays(const sim::Profile& profile, const sim::Outcome& o) {
  const sim::SceneDef& scene = profile.scene;
  std::vector<sim::SceneFrame> converted;
  if (scene.classic) {
    converted.reserve(o.states.size());
    for (const sim::SceneState& s : o.states) {
      converted.push_back(sim::classic_frame(profile.environment, s));
    }
  }
  const std::vector<sim::SceneFrame>& frames = scene.classic ? converted : o.frames;

  const auto t = static_cast<py::ssize_t>(frames.size());
  const auto links = static_cast<py::ssize_t>(scene.arm.links());
  const auto n = static_cast<py::ssize_t>(scene.sticks.size());
  const auto m = static_cast<py::ssize_t>(scene.objects.size());
  py::array_t<double> arm({t, links + 1, py::ssize_t{2}});
  py::array_t<double> joints({t, links});
  py::array_t<double> gripper(t);
  py::array_t<double> handle({t, n, py::ssize_t{2}});
  py::array_t<double> end({t, n, py::ssize_t{2}});
  py::array_t<double> bend({t, n, py::ssize_t{2}});
  py::array_t<double> angle({t, n});
  py::array_t<bool> held({t, n});
  py::array_t<double> objects({t, m, py::ssize_t{2}});
  double* ap = arm.mutable_data();
  double* jp = joints.mutable_data();
  double* gp = gripper.mutable_data();
  double* hp = handle.mutable_data();
  double* ep = end.mutable_data();
  double* bp = bend.mutable_data();
  double* anp = angle.mutable_data();
  bool* held_p = held.mutable_data();
  double* op = objects.mutable_data();
  for (py::ssize_t k = 0; k < t; ++k) {
    const sim::SceneFrame& f = frames[k];
    for (const sim::Vec2 p : f.arm) {
      *ap++ = p.x;
      *ap++ = p.y;
    }
    if (scene.classic) {
      const sim::SceneState& s = o.states[k];
      for (py::ssize_t j = 0; j < links; ++j) jp[j] = s.joints[j];
    } else {
      joints_from_points(f.arm, scene.arm.base_angle, jp);
    }
    jp += links;
    *gp++ = f.gripper;
    for (const sim::StickFrame& s : f.sticks) {
      *hp++ = s.handle.x;
      *hp++ = s.handle.y;
      *ep++ = s.end.x;
      *ep++ = s.end.y;
      *bp++ = s.bend.x;
      *bp++ = s.bend.y;
      *anp++ = s.angle;
      *held_p++ = s.held;
    }
    for (const sim::Vec2 p : f.objects) {
      *op++ = p.x;
      *op++ = p.y;
    }
  }
  py::list stick_names, object_names;
  for (const sim::SceneStick& s : scene.sticks) stick_names.append(s.name);
  for (const sim::SceneObject& ob : scene.objects) object_names.append(ob.name);
  py::dict d;
  d["arm"] = arm;
  d["joints"] = joints;
  d["gripper"] = gripper;
  d["stick_handle"] = handle;
  d["stick_end"] = end;
  d["stick_bend"] = bend;
  d["stick_angle"] = angle;
  d["stick_held"] = held;
  d["objects"] = objects;
  d["stick_names"] = stick_names;
  d["object_names"] = object_names;
  return d;
}

}  // namespace tooluse::python
