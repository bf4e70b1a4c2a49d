#include "sim/scene.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/toml_reader.h"
#include "sim/profile.h"

namespace tooluse::sim {

using core::TableReader;

bool SceneDef::random() const {
  if (sensory.uniform_noise > 0) return true;
  for (const SceneStick& s : sticks) {
    if (s.angle_noise > 0) return true;
  }
  for (const SceneObject& o : objects) {
    if (o.walks()) return true;
  }
  return false;
}

SceneDef scene_of_classic(const EnvironmentDef& env) {
  SceneDef s;
  s.classic = true;
  s.arm.base = env.arm.base;
  s.arm.base_angle = env.arm.base_angle;
  s.arm.link_lengths.assign(env.arm.link_lengths.begin(), env.arm.link_lengths.end());
  s.arm.grasp_tolerance = env.grasp_tolerance;
  for (int i = 0; i < kSticks; ++i) {
    SceneStick st;
    st.name = "stick" + std::to_string(i + 1);
    st.length = env.sticks[i].length;
    st.handle = env.sticks[i].handle;
    st.angle = env.sticks[i].angle;
    st.grasp_tolerance = env.grasp_tolerance;
    s.sticks.push_back(st);
  }
  SceneObject sphere;
  sphere.name = "sphere";
  sphere.space = "object";
  sphere.rest = env.sphere.rest;
  sphere.moved_by = {"any"};
  sphere.catch_radius = env.sphere.catch_radius;
  sphere.shape = "disc";
  s.objects.push_back(sphere);
  s.boxes.side = env.boxes.side;
  s.boxes.distance_cap = env.boxes.distance_cap;
  s.boxes.centres = env.boxes.centres;
  s.boxes.object = 0;
  const SensoryDef& in = env.sensory;
  SceneSensory& out = s.sensory;
  out.sample_steps = in.sample_steps;
  out.sample_objects = false;
  out.end_objects = true;
  out.end_boxes = true;
  out.hand = in.hand;
  out.gripper = in.gripper;
  out.stick_x = in.stick_x;
  out.stick_y = in.stick_y;
  out.object = in.sphere;
  out.box_id = in.box_id;
  out.box_distance = in.box_distance;
  return s;
}

namespace {

Vec2 read_point(TableReader& t, std::string_view key) {
  auto v = t.numbers(key, 2);
  if (!std::isfinite(v[0]) || !std::isfinite(v[1])) t.fail(key, "must be finite");
  return {v[0], v[1]};
}

double read_finite(TableReader& t, std::string_view key) {
  const double v = t.number(key);
  if (!std::isfinite(v)) t.fail(key, "must be a finite number");
  return v;
}

Interval read_bounds(TableReader& t, std::string_view key) {
  auto v = t.numbers(key, 2);
  if (!(v[0] < v[1]) || !(std::abs(v[0]) <= 1e150 && std::abs(v[1]) <= 1e150)) {
    std::ostringstream m;
    m << "bounds must be [min, max] with min < max within +-1e150, got [" << v[0] << ", " << v[1]
      << "]";
    t.fail(key, m.str());
  }
  return {v[0], v[1]};
}

// A name becomes a space and column names ("magnetic1_x_15"): a word.
void check_name(TableReader& t, std::string_view key, const std::string& name,
                std::set<std::string>& taken) {
  if (name.empty() || !std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
      }) || !(name[0] >= 'a' && name[0] <= 'z')) {
    t.fail(key, "'" + name + "' is not a name (lower-case letters, digits and _, from a letter)");
  }
  static const std::set<std::string> reserved = {"hand", "gripper", "boxes", "box", "held"};
  if (reserved.count(name)) t.fail(key, "'" + name + "' is reserved (the arm's or the boxes')");
  if (!taken.insert(name).second) t.fail(key, "'" + name + "' names two elements");
}

SceneArm read_arm(TableReader t) {
  SceneArm a;
  a.base = read_point(t, "base");
  a.base_angle = read_finite(t, "base_angle");
  a.link_lengths = t.numbers("link_lengths");
  if (a.link_lengths.size() > 32) t.fail("link_lengths", "at most 32 links");
  for (std::size_t i = 0; i < a.link_lengths.size(); ++i) {
    if (!(a.link_lengths[i] > 0) || !std::isfinite(a.link_lengths[i])) {
      t.fail("link_lengths", "link " + std::to_string(i + 1) + " must have a finite length > 0");
    }
  }
  a.grasp_tolerance = t.positive("grasp_tolerance");
  if (t.has("gripper")) a.gripper = t.boolean("gripper");
  if (t.has("fixed_joints")) {
    for (auto j : t.integers("fixed_joints")) {
      if (j < 1 || j > a.links()) {
        t.fail("fixed_joints", "joint " + std::to_string(j) + " is not one of 1.." +
                                   std::to_string(a.links()));
      }
      a.fixed_joints.push_back(static_cast<int>(j - 1));
    }
  }
  if (t.has("joint_offsets")) {
    a.joint_offsets = t.numbers("joint_offsets", a.link_lengths.size());
    for (double v : a.joint_offsets) {
      if (!std::isfinite(v)) t.fail("joint_offsets", "must be finite");
    }
  }
  t.finish();
  return a;
}

SceneStick read_stick(TableReader t, int index, const SceneArm& arm, std::set<std::string>& names) {
  SceneStick s;
  s.name = t.has("name") ? t.string("name") : "stick" + std::to_string(index + 1);
  check_name(t, "name", s.name, names);
  if (t.has("end")) {
    s.end = t.string("end");
    std::set<std::string> unused;
    check_name(t, "end", s.end, unused);
  }
  s.length = t.positive("length");
  s.handle = read_point(t, "handle");
  s.angle = read_finite(t, "angle");
  s.grasp_tolerance = t.has("grasp_tolerance") ? t.positive("grasp_tolerance") : arm.grasp_tolerance;
  if (t.has("angle_noise")) s.angle_noise = t.non_negative("angle_noise");
  if (t.has("bend")) {
    auto b = t.numbers("bend", 2);
    if (!(b[0] > 0 && b[0] < 1) || !std::isfinite(b[1])) {
      t.fail("bend", "[fraction of the length in (0, 1), angle in units of pi]");
    }
    s.bend_at = b[0];
    s.bend_angle = b[1];
  }
  t.finish();
  return s;
}

SceneObject read_object(TableReader t, const std::vector<SceneStick>& sticks,
                        std::set<std::string>& names) {
  SceneObject o;
  o.name = t.string("name");
  check_name(t, "name", o.name, names);
  o.space = o.name;
  if (t.has("space")) {
    // Another name for its sensory space ("object": the classic sphere's).
    o.space = t.string("space");
    check_name(t, "space", o.space, names);
  }
  o.rest = read_point(t, "rest");
  if (t.has("moved_by")) {
    o.moved_by = t.strings("moved_by");
    for (const std::string& kind : o.moved_by) {
      const bool known = kind == "any" || std::any_of(sticks.begin(), sticks.end(),
                                                      [&](const SceneStick& s) { return s.end == kind; });
      if (!known) {
        std::string kinds = "any";
        std::set<std::string> seen;
        for (const SceneStick& s : sticks) {
          if (seen.insert(s.end).second) kinds += ", " + s.end;
        }
        t.fail("moved_by", "no stick has an end of kind '" + kind + "' (kinds: " + kinds + ")");
      }
    }
    o.catch_radius = t.non_negative("catch_radius");
  }
  if (t.has("walk_sigma")) {
    o.walk_sigma = t.non_negative("walk_sigma");
    if (o.walk_sigma > 0 && !o.moved_by.empty()) {
      t.fail("walk_sigma", "an object that walks is moved by no stick (drop moved_by)");
    }
  }
  if (t.has("walk_box")) {
    if (!o.walks()) t.fail("walk_box", "only an object with walk_sigma > 0 walks");
    const auto rows = t.number_rows("walk_box", 2);
    if (rows.size() != 2 || !(rows[0][0] < rows[0][1]) || !(rows[1][0] < rows[1][1])) {
      t.fail("walk_box", "give [[xmin, xmax], [ymin, ymax]] with min < max");
    }
    if (o.rest.x < rows[0][0] || o.rest.x > rows[0][1] || o.rest.y < rows[1][0] ||
        o.rest.y > rows[1][1]) {
      t.fail("walk_box", "the rest must lie inside it");
    }
    o.walk_bounded = true;
    o.walk_x = {rows[0][0], rows[0][1]};
    o.walk_y = {rows[1][0], rows[1][1]};
  }
  if (t.has("shape")) {
    o.shape = t.string("shape");
    if (o.shape != "square" && o.shape != "disc") {
      t.fail("shape", "'" + o.shape + "' is not a shape (square, disc)");
    }
  }
  t.finish();
  return o;
}

// A list of words, each one of `known`.
std::vector<std::string> read_words(TableReader& t, std::string_view key,
                                    const std::vector<std::string>& known) {
  std::string list;
  for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
  const std::vector<std::string> words = t.strings(key, true);
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (std::find(known.begin(), known.end(), words[i]) == known.end()) {
      t.fail(key, "'" + words[i] + "' is not one of: " + list);
    }
    if (std::find(words.begin(), words.begin() + i, words[i]) != words.begin() + i) {
      t.fail(key, "'" + words[i] + "' is given twice");
    }
  }
  return words;
}

}  // namespace

SceneDef read_scene(TableReader& env, DmpDef& dmp) {
  SceneDef s;
  s.arm = read_arm(env.table("arm"));
  dmp.dofs = s.arm.dofs();
  std::set<std::string> names;
  const auto sticks = env.tables("sticks");
  if (sticks.size() > 30) env.fail("sticks", "at most 30 sticks (the held column is a bit mask)");
  for (std::size_t i = 0; i < sticks.size(); ++i) {
    s.sticks.push_back(read_stick(sticks[i], static_cast<int>(i), s.arm, names));
  }
  if (env.has("objects")) {
    for (auto& t : env.tables("objects")) s.objects.push_back(read_object(t, s.sticks, names));
  }

  TableReader sens = env.table("sensory");
  SceneSensory& o = s.sensory;
  for (auto step : sens.integers("sample_steps")) {
    if (step < 0 || step >= dmp.steps) {
      sens.fail("sample_steps",
                "step " + std::to_string(step) + " is outside 0.." + std::to_string(dmp.steps - 1));
    }
    if (!o.sample_steps.empty() && step <= o.sample_steps.back()) {
      sens.fail("sample_steps", "steps must be strictly increasing");
    }
    o.sample_steps.push_back(static_cast<int>(step));
  }
  const std::vector<std::string> sampled =
      sens.has("sampled") ? read_words(sens, "sampled", {"hand", "gripper", "sticks", "objects"})
                          : std::vector<std::string>{"hand", "gripper", "sticks", "objects"};
  const auto has = [](const std::vector<std::string>& w, const char* x) {
    return std::find(w.begin(), w.end(), x) != w.end();
  };
  o.sample_hand = has(sampled, "hand");
  o.sample_gripper = has(sampled, "gripper");
  o.sample_sticks = has(sampled, "sticks");
  o.sample_objects = has(sampled, "objects");
  if (o.sample_gripper && !s.arm.gripper) sens.fail("sampled", "the arm has no gripper");
  const std::vector<std::string> at_end =
      sens.has("at_end") ? read_words(sens, "at_end", {"objects", "boxes"})
                         : std::vector<std::string>{};
  o.end_objects = has(at_end, "objects");
  o.end_boxes = has(at_end, "boxes");
  if (o.end_objects && o.sample_objects) {
    sens.fail("at_end", "the objects are sampled already (drop \"objects\" from sampled or here)");
  }
  if (o.sample_hand) o.hand = read_bounds(sens, "hand");
  if (o.sample_gripper) o.gripper = read_bounds(sens, "gripper");
  if (o.sample_sticks && !s.sticks.empty()) {
    o.stick_x = read_bounds(sens, "stick_x");
    o.stick_y = read_bounds(sens, "stick_y");
  }
  if ((o.sample_objects || o.end_objects) && !s.objects.empty()) {
    o.object = read_bounds(sens, "object");
  }
  if (sens.has("uniform_noise")) o.uniform_noise = sens.non_negative("uniform_noise");

  if (env.has("boxes")) {
    TableReader b = env.table("boxes");
    const std::string of = b.string("object");
    const auto it = std::find_if(s.objects.begin(), s.objects.end(),
                                 [&](const SceneObject& x) { return x.name == of; });
    if (it == s.objects.end()) b.fail("object", "no object is named '" + of + "'");
    s.boxes.object = static_cast<int>(it - s.objects.begin());
    s.boxes.side = b.positive("side");
    s.boxes.distance_cap = b.positive("distance_cap");
    for (const auto& c : b.number_rows("centres", 2)) s.boxes.centres.push_back({c[0], c[1]});
    b.finish();
  }
  if (o.end_boxes) {
    if (s.boxes.object < 0) sens.fail("at_end", "\"boxes\" needs an [environment.boxes] table");
    o.box_id = read_bounds(sens, "box_id");
    o.box_distance = read_bounds(sens, "box_distance");
  }
  sens.finish();
  return s;
}

}  // namespace tooluse::sim
