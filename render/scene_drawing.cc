#include "render/scene_drawing.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "render/caption.h"
#include "render/background.h"
#include "render/scene_builder.h"
#include "sim/sensory.h"

namespace tooluse::render {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStickWidth = 0.02;
constexpr double kLinkWidth = 0.04;
constexpr double kObjectHalf = 0.05;  // the authors drew 0.1 x 0.1 squares

bool same_place(const sim::StickFrame& a, const sim::StickFrame& b) {
  return a.handle == b.handle && a.angle == b.angle;
}

}  // namespace

SceneDrawing::SceneDrawing(const sim::SceneDef& scene, const Style& style)
    : scene_(scene), style_(style) {
  for (const sim::SceneStick& s : scene.sticks) {
    if (std::find(kinds_.begin(), kinds_.end(), s.end) == kinds_.end()) kinds_.push_back(s.end);
  }
}

Rgba SceneDrawing::kind_colour(const std::string& kind) const {
  const Palette& c = style_.colours;
  const Rgba palette[] = {c.stick1_path, c.stick2_path, c.sphere, c.box_target, c.hand_path};
  const auto it = std::find(kinds_.begin(), kinds_.end(), kind);
  if (kind == "any" || it == kinds_.end()) return c.sphere;
  return palette[(it - kinds_.begin()) % 5];
}

void SceneDrawing::add_background(DrawList& d, const ViewBox& view, const sim::SceneFrame& f) const {
  const Palette& c = style_.colours;
  const Sizes& z = style_.sizes;
  add_grid(d, view, style_);
  const sim::SceneBoxes& b = scene_.boxes;
  const int target = b.object >= 0 ? sim::box_containing(b.side, b.centres, f.objects[b.object]) : 0;
  const double h = b.side / 2;
  for (std::size_t i = 0; b.object >= 0 && i < b.centres.size(); ++i) {
    const sim::Vec2 o = b.centres[i];
    const int id = static_cast<int>(i) + 1;
    const std::string tag = "box." + std::to_string(id);
    std::vector<sim::Vec2> corners{
        {o.x - h, o.y - h}, {o.x + h, o.y - h}, {o.x + h, o.y + h}, {o.x - h, o.y + h}};
    d.add(tag, Polygon{corners, id == target ? c.box_target : c.box_fill});
    d.add(tag + ".outline", Polyline{corners, z.box_outline, c.box_outline, true, false});
  }
  add_base(d, scene_.arm.base, style_);
}

void SceneDrawing::add_stick(DrawList& d, const std::string& tag, int i, const sim::StickFrame& s,
                             float alpha, bool halo) const {
  const Palette& c = style_.colours;
  const std::vector<sim::Vec2> line =
      s.bend == s.end ? std::vector<sim::Vec2>{s.handle, s.end}
                      : std::vector<sim::Vec2>{s.handle, s.bend, s.end};
  const Rgba body = i % 2 == 0 ? c.stick1 : c.stick2;
  if (halo) {
    d.add(tag + ".halo", Polyline{line, kStickWidth + 2 * style_.sizes.held_halo,
                                  (i % 2 == 0 ? c.held1 : c.held2).faded(alpha), false, true});
  }
  d.add(tag, Polyline{line, kStickWidth, body.faded(alpha), false, true});
  d.add(tag + ".handle", Circle{s.handle, style_.sizes.handle_radius, c.handle.faded(alpha)});
  d.add(tag + ".end", Circle{s.end, 1.6 * style_.sizes.handle_radius,
                             kind_colour(scene_.sticks[i].end).faded(alpha)});
}

void SceneDrawing::add_arm(DrawList& d, const std::string& tag, const sim::SceneFrame& f,
                           float alpha, bool joints) const {
  d.add(tag + ".links",
        Polyline{f.arm, kLinkWidth, style_.colours.link.faded(alpha), false, true});
  if (joints) {
    for (std::size_t j = 0; j + 1 < f.arm.size(); ++j) {
      d.add(tag + ".joint." + std::to_string(j),
            Circle{f.arm[j], style_.sizes.joint_radius, style_.colours.joint.faded(alpha)});
    }
  }
  if (!scene_.arm.gripper || f.arm.size() < 2) return;
  const sim::Vec2 hand = f.arm.back();
  const sim::Vec2 last = f.arm[f.arm.size() - 2];
  const double len = std::hypot(hand.x - last.x, hand.y - last.y);
  const sim::Vec2 u = len > 0 ? sim::Vec2{(hand.x - last.x) / len, (hand.y - last.y) / len}
                              : sim::Vec2{0, 1};
  const sim::Vec2 n{-u.y, u.x};
  const double gap = f.gripper >= 0 ? style_.sizes.gripper_open : style_.sizes.gripper_closed;
  const double fl = style_.sizes.finger_length;
  d.add(tag + ".gripper",
        Polyline{{hand + gap * n + fl * u, hand + gap * n, hand - gap * n, hand - gap * n + fl * u},
                 style_.sizes.gripper_width, style_.colours.gripper.faded(alpha), false, true});
}

void SceneDrawing::add_object(DrawList& d, const std::string& tag, int i, sim::Vec2 at,
                              float alpha) const {
  const sim::SceneObject& o = scene_.objects[i];
  const Palette& c = style_.colours;
  const Rgba fill = o.walks()               ? c.handle
                    : !o.moved_by.empty()   ? kind_colour(o.moved_by.front())
                                            : c.box_outline;
  const bool hollow = !o.walks() && !o.movable();
  const double h = kObjectHalf;
  if (o.shape == "disc" || o.walks()) {
    d.add(tag + ".outline", Circle{at, h + style_.sizes.sphere_outline,
                                   c.sphere_outline.faded(alpha)});
    d.add(tag, Circle{at, h, (hollow ? c.background : fill).faded(alpha)});
  } else {
    std::vector<sim::Vec2> corners{
        {at.x - h, at.y - h}, {at.x + h, at.y - h}, {at.x + h, at.y + h}, {at.x - h, at.y + h}};
    if (!hollow) d.add(tag, Polygon{corners, fill.faded(alpha)});
    d.add(tag + ".outline", Polyline{corners, hollow ? 2 * style_.sizes.box_outline
                                                     : style_.sizes.box_outline,
                                     (hollow ? fill : c.sphere_outline).faded(alpha), true, false});
  }
}

void SceneDrawing::add_state(DrawList& d, const sim::SceneFrame& f) const {
  for (std::size_t i = 0; i < f.objects.size(); ++i) {
    add_object(d, "object." + scene_.objects[i].name, static_cast<int>(i), f.objects[i], 1);
  }
  for (std::size_t i = 0; i < f.sticks.size(); ++i) {
    if (!f.sticks[i].held)
      add_stick(d, "stick." + std::to_string(i + 1), static_cast<int>(i), f.sticks[i], 1, false);
  }
  add_arm(d, "arm", f, 1, true);
  for (std::size_t i = 0; i < f.sticks.size(); ++i) {
    if (f.sticks[i].held)
      add_stick(d, "stick." + std::to_string(i + 1), static_cast<int>(i), f.sticks[i], 1, true);
  }
}

void SceneDrawing::add_caption(DrawList& d, const ViewBox& view,
                               const std::vector<std::string>& lines) const {
  const double size = style_.sizes.caption;
  sim::Vec2 at{view.xmin + 0.5 * size, view.ymax - 0.5 * size};
  for (std::size_t i = 0; i < lines.size(); ++i) {
    d.add("caption." + std::to_string(i),
          Text{at, lines[i], size, style_.colours.caption, HAlign::left, VAlign::top});
    at.y -= 1.35 * size;
  }
}

std::string SceneDrawing::state_words(const sim::SceneFrame& f) const {
  std::vector<std::string> parts;
  for (std::size_t i = 0; i < f.sticks.size(); ++i) {
    if (f.sticks[i].held) parts.push_back("holding " + scene_.sticks[i].name);
  }
  for (std::size_t i = 0; i < f.objects.size(); ++i) {
    const sim::SceneObject& o = scene_.objects[i];
    if (o.movable() && !(f.objects[i] == o.rest)) parts.push_back(o.name + " moved");
  }
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : " \u00b7 ") + p;
  return out;
}

DrawList SceneDrawing::frame(const sim::SceneFrame& f, const ViewBox& view,
                             const std::vector<std::string>& caption) const {
  DrawList d;
  add_background(d, view, f);
  add_state(d, f);
  add_caption(d, view, caption);
  return d;
}

DrawList SceneDrawing::snapshot(const std::vector<sim::SceneFrame>& frames, int ghosts,
                                const ViewBox& view, const std::vector<std::string>& caption) const {
  if (frames.empty()) throw core::InputError("a snapshot needs at least one state");
  const sim::SceneFrame& first = frames.front();
  const sim::SceneFrame& last = frames.back();
  DrawList d;
  add_background(d, view, last);
  const std::vector<int> shown = ghost_indices(static_cast<int>(frames.size()), ghosts);
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const sim::SceneFrame& f = frames[shown[k]];
    const float a = ghost_alpha(style_, static_cast<int>(k), static_cast<int>(shown.size()));
    const std::string tag = "ghost." + std::to_string(shown[k]);
    for (std::size_t i = 0; i < f.sticks.size(); ++i) {
      if (!same_place(f.sticks[i], last.sticks[i]) &&
          !(k > 0 && same_place(f.sticks[i], frames[shown[k - 1]].sticks[i]))) {
        add_stick(d, tag + ".stick." + std::to_string(i + 1), static_cast<int>(i), f.sticks[i], a,
                  false);
      }
    }
    add_arm(d, tag + ".arm", f, a, false);
  }
  const Sizes& z = style_.sizes;
  std::vector<std::pair<std::string, Rgba>> legend;  // words, colour
  auto add_path = [&](const std::string& tag, const Rgba& colour, auto point_of) {
    legend.emplace_back(tag == "path.hand" ? "path of the hand" : "path of " + tag.substr(5), colour);
    Polyline line{{}, z.path_width, colour, false, true};
    for (const sim::SceneFrame& f : frames) line.points.push_back(point_of(f));
    d.add(tag + ".start", Circle{line.points.front(), z.path_marker, colour});
    d.add(tag, std::move(line));
  };
  add_path("path.hand", style_.colours.hand_path, [](const sim::SceneFrame& f) { return f.arm.back(); });
  for (std::size_t i = 0; i < first.sticks.size(); ++i) {
    const bool moved = std::any_of(frames.begin(), frames.end(), [&](const sim::SceneFrame& f) {
      return !same_place(f.sticks[i], first.sticks[i]);
    });
    if (moved) {
      add_path("path." + scene_.sticks[i].name + "'s end", kind_colour(scene_.sticks[i].end),
               [&](const sim::SceneFrame& f) { return f.sticks[i].end; });
    }
  }
  for (std::size_t i = 0; i < first.objects.size(); ++i) {
    const bool moved = std::any_of(frames.begin(), frames.end(), [&](const sim::SceneFrame& f) {
      return !(f.objects[i] == first.objects[i]);
    });
    if (moved && scene_.objects[i].movable()) {
      add_path("path." + scene_.objects[i].name, style_.colours.sphere_path,
               [&](const sim::SceneFrame& f) { return f.objects[i]; });
    }
  }
  add_state(d, last);
  add_caption(d, view, caption);
  // The legend, bottom-left, one line per path, the first at the top.
  const double size = 0.85 * z.caption;
  const double sample = 2.2 * size;
  sim::Vec2 at{view.xmin + 0.6 * z.caption, view.ymin + 0.6 * z.caption + 0.5 * size};
  for (auto it = legend.rbegin(); it != legend.rend(); ++it) {
    const std::string tag = "legend." + std::to_string(legend.rend() - it - 1);
    d.add(tag, Polyline{{at, {at.x + sample, at.y}}, 2 * z.path_width, it->second, false, true});
    d.add(tag + ".text", Text{{at.x + sample + 0.5 * size, at.y}, it->first, size,
                              style_.colours.caption, HAlign::left, VAlign::middle});
    at.y += 1.35 * size;
  }
  return d;
}

DrawList scene_picture(const SceneDrawing& drawing, std::span<const sim::SceneFrame> frames,
                       const PictureSpec& spec, const ViewBox& view, const std::string& head) {
  const int count = static_cast<int>(frames.size());
  if (count == 0) throw core::InputError("a picture needs at least the rest state");
  auto caption = [&](const std::string& what, const sim::SceneFrame& f) {
    std::vector<std::string> lines;
    if (!spec.caption) return lines;
    lines.push_back(head + " \u00b7 " + what);
    if (std::string facts = drawing.state_words(f); !facts.empty()) lines.push_back(facts);
    return lines;
  };
  if (spec.snapshots > 0) {
    if (count < 2) throw core::InputError("a snapshot needs a movement, not the rest state alone");
    check_snapshots(spec.snapshots, count - 1, "snapshots " + std::to_string(spec.snapshots));
    const std::vector<sim::SceneFrame> all(frames.begin(), frames.end());
    return drawing.snapshot(all, spec.snapshots, view,
                            caption(snapshot_words(count - 1, spec.snapshots), frames.back()));
  }
  const int index = spec.state.value_or(count - 1);
  if (index < 0 || index >= count) {
    throw core::InputError("state " + std::to_string(index) + " of a picture: expected 0.." +
                           std::to_string(count - 1));
  }
  return drawing.frame(frames[index], view, caption(step_words(index), frames[index]));
}

}  // namespace tooluse::render
