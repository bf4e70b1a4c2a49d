#include "render/scene_builder.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "render/background.h"
#include "sim/kinematics.h"
#include "sim/sensory.h"

namespace tooluse::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

bool same_stick(const sim::StickState& a, const sim::StickState& b) {
  return a.handle == b.handle && a.angle == b.angle && a.held == b.held;
}

bool same_place(const sim::StickState& a, const sim::StickState& b) {
  return a.handle == b.handle && a.angle == b.angle;
}

}  // namespace

std::vector<int> ghost_indices(int states, int ghosts) {
  if (ghosts < 1) throw core::InputError("the number of ghosted poses must be at least 1");
  std::vector<int> out;
  const int earlier = states - 1;  // the final state is drawn solid, not as a ghost
  if (earlier <= 0) return out;
  const int k = std::min(ghosts, earlier);
  for (int j = 0; j < k; ++j) {
    // floor(j * earlier / k): strictly increasing since earlier >= k, starts at 0.
    out.push_back(static_cast<int>(static_cast<long long>(j) * earlier / k));
  }
  return out;
}

float ghost_alpha(const Style& style, int k, int count) {
  const float lo = style.snapshot.oldest_alpha;
  const float hi = style.snapshot.newest_alpha;
  if (count <= 1) return hi;
  return lo + (hi - lo) * static_cast<float>(k) / static_cast<float>(count - 1);
}

SceneBuilder::SceneBuilder(const sim::EnvironmentDef& env, const Style& style)
    : env_(env), style_(style) {}

void SceneBuilder::add_background(DrawList& d, const ViewBox& view, int target_box) const {
  const Palette& c = style_.colours;
  const Sizes& z = style_.sizes;
  add_grid(d, view, style_);

  const double h = env_.boxes.side / 2;
  for (std::size_t i = 0; i < env_.boxes.centres.size(); ++i) {
    const sim::Vec2 o = env_.boxes.centres[i];
    const int id = static_cast<int>(i) + 1;
    const std::string tag = "box." + std::to_string(id);
    std::vector<sim::Vec2> corners{
        {o.x - h, o.y - h}, {o.x + h, o.y - h}, {o.x + h, o.y + h}, {o.x - h, o.y + h}};
    d.add(tag, Polygon{corners, id == target_box ? c.box_target : c.box_fill});
    d.add(tag + ".outline", Polyline{corners, z.box_outline, c.box_outline, true, false});
    // The number sits in the top-left corner, where neither the sphere (a
    // box's centre decides) nor the arm at rest (box 8) hides it.
    const double inset = 0.25 * z.box_label;
    d.add(tag + ".label", Text{{o.x - h + inset, o.y + h - inset},
                               std::to_string(id),
                               z.box_label,
                               c.box_label,
                               HAlign::left,
                               VAlign::top});
  }

  add_base(d, env_.arm.base, style_);
}

void SceneBuilder::add_stick(DrawList& d, const std::string& tag, int i, const sim::StickState& s,
                             float alpha, bool halo) const {
  const Palette& c = style_.colours;
  const double width = env_.box2d.stick_width;
  const sim::Vec2 end = sim::far_end(s.handle, s.angle, env_.sticks[i].length);
  if (halo) {
    d.add(tag + ".halo", Polyline{{s.handle, end},
                                  width + 2 * style_.sizes.held_halo,
                                  (i == 0 ? c.held1 : c.held2).faded(alpha),
                                  false,
                                  true});
  }
  d.add(tag,
        Polyline{{s.handle, end}, width, (i == 0 ? c.stick1 : c.stick2).faded(alpha), false, true});
  d.add(tag + ".handle", Circle{s.handle, style_.sizes.handle_radius, c.handle.faded(alpha)});
}

void SceneBuilder::add_arm(DrawList& d, const std::string& tag, const sim::SceneState& s,
                           float alpha, bool joints) const {
  const sim::ArmPose pose = sim::arm_pose(env_.arm, s.joints);
  d.add(tag + ".links", Polyline{{pose.points.begin(), pose.points.end()},
                                 env_.box2d.link_width,
                                 style_.colours.link.faded(alpha),
                                 false,
                                 true});
  if (!joints) return;
  for (int j = 0; j < sim::kJoints; ++j) {
    d.add(tag + ".joint." + std::to_string(j),
          Circle{pose.points[j], style_.sizes.joint_radius, style_.colours.joint.faded(alpha)});
  }
}

void SceneBuilder::add_gripper(DrawList& d, const std::string& tag, const sim::SceneState& s,
                               float alpha) const {
  const sim::ArmPose pose = sim::arm_pose(env_.arm, s.joints);
  const sim::Vec2 hand = pose.hand();
  const sim::Vec2 u{std::cos(kPi * pose.hand_angle), std::sin(kPi * pose.hand_angle)};
  const sim::Vec2 n{-u.y, u.x};
  // Open before step 0 too (gripper 0): the draft's initial gripper is open.
  const bool open = s.gripper >= 0;
  const double gap = open ? style_.sizes.gripper_open : style_.sizes.gripper_closed;
  const double len = style_.sizes.finger_length;
  d.add(tag, Polyline{{hand + gap * n + len * u, hand + gap * n, hand - gap * n,
                       hand - gap * n + len * u},
                      style_.sizes.gripper_width,
                      style_.colours.gripper.faded(alpha),
                      false,
                      true});
}

void SceneBuilder::add_sphere(DrawList& d, const std::string& tag, sim::Vec2 at,
                              float alpha) const {
  const double r = env_.box2d.sphere_radius;
  d.add(tag + ".outline",
        Circle{at, r + style_.sizes.sphere_outline, style_.colours.sphere_outline.faded(alpha)});
  d.add(tag, Circle{at, r, style_.colours.sphere.faded(alpha)});
}

void SceneBuilder::add_state(DrawList& d, const sim::SceneState& s) const {
  // Free sticks lie under the arm; a held stick is drawn over the links and
  // under the fingers, so the gripper is seen to clamp it.
  for (int i = 0; i < sim::kSticks; ++i) {
    if (!s.sticks[i].held) add_stick(d, "stick." + std::to_string(i + 1), i, s.sticks[i], 1, false);
  }
  add_arm(d, "arm", s, 1, true);
  for (int i = 0; i < sim::kSticks; ++i) {
    if (s.sticks[i].held) add_stick(d, "stick." + std::to_string(i + 1), i, s.sticks[i], 1, true);
  }
  add_gripper(d, "gripper", s, 1);
  add_sphere(d, "sphere", s.sphere, 1);
}

void SceneBuilder::add_caption(DrawList& d, const ViewBox& view,
                               const std::vector<std::string>& lines) const {
  const double size = style_.sizes.caption;
  const double margin = 0.5 * size;
  sim::Vec2 at{view.xmin + margin, view.ymax - margin};
  for (std::size_t i = 0; i < lines.size(); ++i) {
    d.add("caption." + std::to_string(i),
          Text{at, lines[i], size, style_.colours.caption, HAlign::left, VAlign::top});
    at.y -= 1.35 * size;
  }
}

DrawList SceneBuilder::frame(const sim::SceneState& state, const ViewBox& view,
                             const std::vector<std::string>& caption) const {
  DrawList d;
  add_background(d, view, sim::box_containing(env_.boxes, state.sphere));
  add_state(d, state);
  add_caption(d, view, caption);
  return d;
}

DrawList SceneBuilder::snapshot(std::span<const sim::SceneState> states, int ghosts,
                                const ViewBox& view,
                                const std::vector<std::string>& caption) const {
  if (states.empty()) throw core::InputError("a snapshot needs at least one state");
  const sim::SceneState& first = states.front();
  const sim::SceneState& last = states.back();
  DrawList d;
  add_background(d, view, sim::box_containing(env_.boxes, last.sphere));

  // Ghosts: the arm and whatever was elsewhere than at the end (a stick
  // carried along, the sphere on its way), fainter the older.
  // Something that stayed put over several ghosts (a stick before it is
  // grasped) is drawn once, at its oldest opacity, not stacked darker.
  const std::vector<int> shown = ghost_indices(static_cast<int>(states.size()), ghosts);
  const sim::SceneState* previous = nullptr;
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const sim::SceneState& s = states[shown[k]];
    const float a = ghost_alpha(style_, static_cast<int>(k), static_cast<int>(shown.size()));
    const std::string tag = "ghost." + std::to_string(shown[k]);
    for (int i = 0; i < sim::kSticks; ++i) {
      const bool repeated = previous && same_place(s.sticks[i], previous->sticks[i]);
      if (!same_place(s.sticks[i], last.sticks[i]) && !repeated) {
        add_stick(d, tag + ".stick." + std::to_string(i + 1), i, s.sticks[i], a, false);
      }
    }
    const bool sphere_repeated = previous && s.sphere == previous->sphere;
    if (!(s.sphere == last.sphere) && !sphere_repeated) {
      add_sphere(d, tag + ".sphere", s.sphere, a);
    }
    previous = &s;
    add_arm(d, tag + ".arm", s, a, false);
    add_gripper(d, tag + ".gripper", s, a);
  }

  // Paths, over the ghosts and under the final pose.
  const Palette& c = style_.colours;
  const Sizes& z = style_.sizes;
  std::vector<std::pair<std::string, Rgba>> legend;
  auto add_path = [&](const std::string& tag, const Rgba& colour, auto point_of) {
    legend.emplace_back(tag, colour);
    Polyline line{{}, z.path_width, colour, false, true};
    for (const sim::SceneState& s : states) line.points.push_back(point_of(s));
    d.add(tag + ".start", Circle{line.points.front(), z.path_marker, colour});
    d.add(tag, std::move(line));
  };
  add_path("path.hand", c.hand_path,
           [&](const sim::SceneState& s) { return sim::arm_pose(env_.arm, s.joints).hand(); });
  for (int i = 0; i < sim::kSticks; ++i) {
    const bool moved = std::any_of(states.begin(), states.end(), [&](const sim::SceneState& s) {
      return !same_stick(s.sticks[i], first.sticks[i]);
    });
    if (!moved) continue;
    const double length = env_.sticks[i].length;
    add_path("path.stick." + std::to_string(i + 1), i == 0 ? c.stick1_path : c.stick2_path,
             [&](const sim::SceneState& s) {
               return sim::far_end(s.sticks[i].handle, s.sticks[i].angle, length);
             });
  }
  const bool sphere_moved =
      std::any_of(states.begin(), states.end(),
                  [&](const sim::SceneState& s) { return !(s.sphere == first.sphere); });
  if (sphere_moved) {
    add_path("path.sphere", c.sphere_path, [](const sim::SceneState& s) { return s.sphere; });
  }

  add_state(d, last);
  add_caption(d, view, caption);
  add_legend(d, view, legend);
  return d;
}

void SceneBuilder::add_legend(DrawList& d, const ViewBox& view,
                              const std::vector<std::pair<std::string, Rgba>>& paths) const {
  // Bottom-left corner, one line per path drawn, the first at the top.
  const double size = 0.85 * style_.sizes.caption;
  const double margin = 0.6 * style_.sizes.caption;
  const double sample = 2.2 * size;
  sim::Vec2 at{view.xmin + margin, view.ymin + margin + 0.5 * size};
  for (auto it = paths.rbegin(); it != paths.rend(); ++it) {
    const std::string& tag = it->first;
    const std::string words = tag == "path.hand"      ? "path of the hand"
                              : tag == "path.stick.1" ? "path of the long stick's far end"
                              : tag == "path.stick.2" ? "path of the short stick's far end"
                                                      : "path of the sphere";
    d.add("legend." + tag,
          Polyline{
              {at, {at.x + sample, at.y}}, 2 * style_.sizes.path_width, it->second, false, true});
    d.add("legend." + tag + ".text", Text{{at.x + sample + 0.5 * size, at.y},
                                          words,
                                          size,
                                          style_.colours.caption,
                                          HAlign::left,
                                          VAlign::middle});
    at.y += 1.35 * size;
  }
}

}  // namespace tooluse::render
