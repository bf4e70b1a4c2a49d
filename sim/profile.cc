#include "sim/profile.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <sstream>

#include "core/error.h"
#include "core/toml_reader.h"
#include "sim/kinematics.h"

namespace tooluse::sim {

using core::InputError;
using core::TableReader;

namespace {

Vec2 read_vec2(TableReader& t, std::string_view key) {
  auto v = t.numbers(key, 2);
  return {v[0], v[1]};
}

// Sensory values are clipped to their bounds and goals drawn inside them,
// so bounds this small keep every squared distance of the learners finite
// (a few dozen dims of (2e150)^2 each); wider ones made them overflow into
// infinite and NaN competences.
constexpr double kMaxBound = 1e150;

Interval read_interval(TableReader& t, std::string_view key) {
  auto v = t.numbers(key, 2);
  if (!(v[0] < v[1])) {
    std::ostringstream m;
    m << "bounds must be [min, max] with min < max, got [" << v[0] << ", " << v[1] << "]";
    t.fail(key, m.str());
  }
  if (!(std::abs(v[0]) <= kMaxBound && std::abs(v[1]) <= kMaxBound)) {
    std::ostringstream m;
    m << "bounds must lie within +-" << kMaxBound << " (distances across the space must not "
      << "overflow), got [" << v[0] << ", " << v[1] << "]";
    t.fail(key, m.str());
  }
  return {v[0], v[1]};
}

DmpDef read_dmp(TableReader t) {
  DmpDef d;
  d.basis_per_dof = static_cast<int>(t.integer_in("basis_per_dof", 1, 64));
  d.weight_scale = t.positive("weight_scale");
  d.goal_in_motor = t.boolean("goal_in_motor");
  d.alpha_y = t.positive("alpha_y");
  d.beta_y = t.positive("beta_y");
  d.alpha_x = t.positive("alpha_x");
  d.tau = t.positive("tau");
  d.dt = t.positive("dt");
  d.steps = static_cast<int>(t.integer_in("steps", 1, 100000));
  t.finish();
  return d;
}

ArmDef read_arm(TableReader& t, double& grasp_tolerance) {
  ArmDef a;
  a.base = read_vec2(t, "base");
  a.base_angle = t.number("base_angle");
  auto lengths = t.numbers("link_lengths", kJoints);
  for (int i = 0; i < kJoints; ++i) {
    if (!(lengths[i] > 0)) {
      t.fail("link_lengths", "link " + std::to_string(i + 1) + " must have a length > 0");
    }
    a.link_lengths[i] = lengths[i];
  }
  grasp_tolerance = t.positive("grasp_tolerance");
  t.finish();
  return a;
}

StickDef read_stick(TableReader t) {
  StickDef s;
  s.length = t.positive("length");
  s.handle = read_vec2(t, "handle");
  s.angle = t.number("angle");
  t.finish();
  return s;
}

BoxesDef read_boxes(TableReader t) {
  BoxesDef b;
  b.side = t.positive("side");
  b.distance_cap = t.positive("distance_cap");
  for (const auto& c : t.number_rows("centres", 2)) b.centres.push_back({c[0], c[1]});
  t.finish();
  return b;
}

SensoryDef read_sensory(TableReader t, int steps) {
  SensoryDef s;
  for (auto step : t.integers("sample_steps")) {
    if (step < 0 || step >= steps) {
      t.fail("sample_steps",
             "step " + std::to_string(step) + " is outside 0.." + std::to_string(steps - 1));
    }
    if (!s.sample_steps.empty() && step <= s.sample_steps.back()) {
      t.fail("sample_steps", "steps must be strictly increasing");
    }
    s.sample_steps.push_back(static_cast<int>(step));
  }
  s.hand = read_interval(t, "hand");
  s.gripper = read_interval(t, "gripper");
  s.stick_x = read_interval(t, "stick_x");
  s.stick_y = read_interval(t, "stick_y");
  s.sphere = read_interval(t, "sphere");
  s.box_id = read_interval(t, "box_id");
  s.box_distance = read_interval(t, "box_distance");
  t.finish();
  return s;
}

bool looks_like_path(const std::string& s) {
  return s.find('/') != std::string::npos ||
         (s.size() > 5 && s.compare(s.size() - 5, 5, ".toml") == 0);
}

}  // namespace

Vec2 StickDef::far_end() const { return sim::far_end(handle, angle, length); }

const toml::table& Profile::learning() const { return *document->get("learning")->as_table(); }

namespace {

// The default assets folder, behind a lock: set once by an embedding program,
// read by every profile and style lookup, maybe from several threads.
struct DefaultAssets {
  std::mutex mutex;
  std::string dir = TOOLUSE_ASSETS_DIR;
};

DefaultAssets& default_assets() {
  static DefaultAssets d;
  return d;
}

}  // namespace

std::string assets_dir() {
  if (const char* env = std::getenv("TOOLUSE_ASSETS"); env && *env) return env;
  DefaultAssets& d = default_assets();
  std::lock_guard lock(d.mutex);
  return d.dir;
}

void set_default_assets_dir(std::string dir) {
  DefaultAssets& d = default_assets();
  std::lock_guard lock(d.mutex);
  d.dir = std::move(dir);
}

std::vector<std::string> known_profiles() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(assets_dir() + "/profiles", ec)) {
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::shared_ptr<const Profile> parse_profile(std::shared_ptr<const toml::table> document,
                                             std::string source, std::string name) {
  auto p = std::make_shared<Profile>();
  p->name = std::move(name);
  p->source = source;
  p->document = document;

  TableReader root(*document, source, "");
  TableReader env = root.table("environment");
  // [learning] must exist and be a table; its keys are the learning layer's.
  root.table("learning");
  root.finish();

  EnvironmentDef& e = p->environment;
  e.dmp = read_dmp(env.table("dmp"));
  if (!env.has("sphere")) {
    // A scene of its own (docs/scenes.md): run by the scene engine. The
    // classic shorthand below ([environment.sphere], exactly two sticks and
    // a 3-link arm) is the 2016 study's scene, run by the classic engines.
    p->scene = read_scene(env, e.dmp);
    if (env.has("box2d")) e.box2d = read_box2d_settings(env.table("box2d"));
    env.finish();
    return p;
  }
  {
    TableReader arm = env.table("arm");
    e.arm = read_arm(arm, e.grasp_tolerance);
  }
  auto sticks = env.tables("sticks");
  if (sticks.size() != kSticks) {
    env.fail("sticks", "expected exactly 2 [[environment.sticks]] tables (long, short), found " +
                           std::to_string(sticks.size()));
  }
  for (int i = 0; i < kSticks; ++i) e.sticks[i] = read_stick(sticks[i]);
  {
    TableReader sphere = env.table("sphere");
    e.sphere.rest = read_vec2(sphere, "rest");
    e.sphere.catch_radius = sphere.positive("catch_radius");
    sphere.finish();
  }
  {
    TableReader boxes = env.table("boxes");
    e.boxes = read_boxes(boxes);
  }
  e.sensory = read_sensory(env.table("sensory"), e.dmp.steps);
  e.box2d = read_box2d_settings(env.table("box2d"));
  p->scene = scene_of_classic(e);
  env.finish();
  return p;
}

std::shared_ptr<const Profile> load_profile(const std::string& name_or_path) {
  std::string path = name_or_path;
  std::string name = name_or_path;
  if (looks_like_path(name_or_path)) {
    name = std::filesystem::path(name_or_path).stem().string();
  } else {
    path = assets_dir() + "/profiles/" + name_or_path + ".toml";
    if (!std::filesystem::exists(path)) {
      std::string known;
      for (const auto& k : known_profiles()) known += (known.empty() ? "" : ", ") + k;
      throw InputError("unknown profile '" + name_or_path + "' (known: " + known +
                       "; or give a path to a .toml file)");
    }
  }
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError("profile file '" + path + "' does not exist or is not a file");
  }
  return parse_profile(TableReader::parse_file(path), path, name);
}

}  // namespace tooluse::sim
