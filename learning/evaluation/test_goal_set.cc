#include "learning/evaluation/test_goal_set.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/error.h"
#include "core/fingerprint.h"
#include "core/nearest_name.h"
#include "core/number_text.h"
#include "core/toml_reader.h"
#include "learning/models/random.h"
#include "sim/profile.h"

namespace tooluse::learning {

namespace fs = std::filesystem;

namespace {

constexpr std::int64_t kMaxGoals = 1000000;

bool looks_like_path(const std::string& s) {
  return s.find('/') != std::string::npos || (s.size() > 5 && s.substr(s.size() - 5) == ".toml");
}

std::string shipped_folder() { return sim::assets_dir() + "/test-goals"; }

[[noreturn]] void fail_at(const TestGoalSet& s, int line, const std::string& key,
                          const std::string& message) {
  throw core::InputError(s.file + ":" + std::to_string(line) + ": " + key + ": " + message);
}

// `points = [[x, y], ...]`: each point on its own line in messages.
void read_points(core::TableReader& root, TestGoalSet& s) {
  const toml::array* a = root.raw().get("points")->as_array();
  if (!a || a->empty()) root.fail("points", "expected a non-empty array of points ([[x, y], ...])");
  if (a->size() > static_cast<std::size_t>(kMaxGoals)) {
    root.fail("points", "at most " + std::to_string(kMaxGoals) + " points");
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& n = *a->get(i);
    const int line = static_cast<int>(n.source().begin.line);
    const std::string key = "points[" + std::to_string(i) + "]";
    const toml::array* row = n.as_array();
    if (!row || row->empty()) fail_at(s, line, key, "a point is an array of numbers ([x, y])");
    std::vector<double> p;
    for (const toml::node& e : *row) {
      const auto v = e.value<double>();
      if (!v || !std::isfinite(*v)) fail_at(s, line, key, "holds a value that is not a finite number");
      p.push_back(*v);
    }
    if (!s.points.empty() && p.size() != s.points.front().size()) {
      fail_at(s, line, key,
              "has " + std::to_string(p.size()) + " numbers, the first point " +
                  std::to_string(s.points.front().size()) + ": every point is in one space");
    }
    s.points.push_back(std::move(p));
    s.point_lines.push_back(line);
  }
}

void draw_uniform(core::TableReader& t, TestGoalSet& s) {
  const std::int64_t count = t.integer_in("count", 1, kMaxGoals);
  const std::uint64_t seed = static_cast<std::uint64_t>(t.integer_in("seed", 0, INT64_MAX));
  std::vector<sim::Interval> box;
  for (const auto& row : t.number_rows("bounds", 2)) {
    if (!(row[0] < row[1])) t.fail("bounds", "each [min, max] needs min < max");
    box.push_back({row[0], row[1]});
  }
  t.finish();
  Random random(seed);
  std::vector<double> p;
  for (std::int64_t i = 0; i < count; ++i) {
    random.uniform_in(box, p);
    s.points.push_back(p);
  }
}

// Uniform in the area (volume) between two radii: the radius's n-th power
// is uniform, the direction a normalised Gaussian vector.
void draw_disc(core::TableReader& t, TestGoalSet& s) {
  const std::int64_t count = t.integer_in("count", 1, kMaxGoals);
  const std::uint64_t seed = static_cast<std::uint64_t>(t.integer_in("seed", 0, INT64_MAX));
  const std::vector<double> centre = t.numbers("centre");
  const double radius = t.positive("radius");
  const double inner = t.has("inner_radius") ? t.non_negative("inner_radius") : 0.0;
  if (!(inner < radius)) t.fail("inner_radius", "must be less than radius");
  t.finish();
  const double n = static_cast<double>(centre.size());
  const double lo = std::pow(inner, n), hi = std::pow(radius, n);
  Random random(seed);
  std::vector<double> direction(centre.size());
  for (std::int64_t i = 0; i < count; ++i) {
    double norm = 0;
    while (norm < 1e-12) {
      norm = 0;
      for (double& d : direction) {
        d = random.normal();
        norm += d * d;
      }
      norm = std::sqrt(norm);
    }
    const double r = std::pow(lo + (hi - lo) * random.uniform01(), 1.0 / n);
    std::vector<double> p(centre.size());
    for (std::size_t j = 0; j < p.size(); ++j) p[j] = centre[j] + r * direction[j] / norm;
    s.points.push_back(std::move(p));
  }
}

std::string fingerprint_of(const TestGoalSet& s) {
  std::string text = s.space + "\n";
  for (const std::string& c : s.columns) text += c + ",";
  text += "\n";
  for (const auto& p : s.points) {
    for (double v : p) text += core::format_number(v) + ",";
    text += "\n";
  }
  return core::fingerprint(text);
}

}  // namespace

std::shared_ptr<const TestGoalSet> load_test_goal_set(const std::string& name_or_path) {
  std::string path = name_or_path;
  if (!looks_like_path(name_or_path)) {
    path = shipped_folder() + "/" + name_or_path + ".toml";
    if (!fs::exists(path)) {
      std::vector<std::string> known;
      for (const auto& s : default_test_goal_sets()) known.push_back(s->name);
      throw core::InputError("unknown goal set '" + name_or_path + "'" +
                             core::did_you_mean(name_or_path, known) +
                             " (shipped: " + [&] {
                               std::string list;
                               for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
                               return list;
                             }() + "; or give a file's path)");
    }
  } else if (!fs::is_regular_file(path)) {
    throw core::InputError("goal set file '" + path + "' does not exist");
  }
  auto doc = core::TableReader::parse_file(path);
  core::TableReader root(*doc, path, "");
  root.expect_keys({"description", "space", "columns", "uniform", "disc", "points"});
  auto s = std::make_shared<TestGoalSet>();
  s->file = path;
  s->name = fs::path(path).stem().string();
  s->description = root.has("description") ? root.string("description") : "";
  s->space_line = root.line("space");
  s->space = root.string("space");
  if (s->space.empty() || s->space == "motor") {
    root.fail("space", "test goals are in a sensory space (object, hand, ..., or one the file "
                       "declares with columns), not '" + s->space + "'");
  }
  if (root.has("columns")) {
    s->columns_line = root.line("columns");
    const toml::array* a = root.raw().get("columns")->as_array();
    if (!a || a->empty()) root.fail("columns", "expected a non-empty array of column names");
    for (const toml::node& e : *a) {
      const auto v = e.value<std::string>();
      if (!v) root.fail("columns", "expected column names (\"hand_x_37\", ...)");
      s->columns.push_back(*v);
    }
  }
  const int kinds = int(root.has("uniform")) + int(root.has("disc")) + int(root.has("points"));
  if (kinds != 1) {
    root.fail(root.has("points") ? "points" : "space",
              "give exactly one of [uniform], [disc] and points (found " + std::to_string(kinds) +
                  ")");
  }
  if (root.has("points")) {
    s->how = "points";
    read_points(root, *s);
  } else if (root.has("uniform")) {
    s->how = "uniform";
    core::TableReader t = root.table("uniform");
    draw_uniform(t, *s);
    s->point_lines.assign(s->points.size(), root.line("uniform"));
  } else {
    s->how = "disc";
    core::TableReader t = root.table("disc");
    draw_disc(t, *s);
    s->point_lines.assign(s->points.size(), root.line("disc"));
  }
  // The root's keys were checked by expect_keys(): points and columns are
  // read through raw(), for each element's line.
  s->fingerprint = fingerprint_of(*s);
  return s;
}

std::vector<std::shared_ptr<const TestGoalSet>> default_test_goal_sets() {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(shipped_folder(), ec)) {
    if (e.path().extension() == ".toml") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  std::vector<std::shared_ptr<const TestGoalSet>> sets;
  for (const std::string& f : files) sets.push_back(load_test_goal_set(f));
  return sets;
}

SpaceDef resolve_goal_space(const TestGoalSet& set, const ModuleGraph& graph,
                            const sim::SensoryLayout& layout, int motor_dims) {
  SpaceDef space;
  if (!set.columns.empty()) {
    const std::vector<std::string>& names = layout.column_names();
    std::vector<int> columns;
    for (const std::string& c : set.columns) {
      auto it = std::find(names.begin(), names.end(), c);
      // "hand_x_last": the channel's column at the profile's last sample
      // step, so that one file serves profiles that sample other steps.
      if (it == names.end() && c.size() > 5 && c.ends_with("_last")) {
        const std::string channel = c.substr(0, c.size() - 4);  // "hand_x_"
        for (auto n = names.begin(); n != names.end(); ++n) {
          if (n->starts_with(channel) && n->size() > channel.size() &&
              n->find_first_not_of("0123456789", channel.size()) == std::string::npos) {
            it = n;
          }
        }
      }
      if (it == names.end()) {
        fail_at(set, set.columns_line, "columns",
                "no sensory column is named '" + c + "'" + core::did_you_mean(c, names));
      }
      columns.push_back(static_cast<int>(it - names.begin()));
    }
    std::vector<int> sorted = columns;
    std::sort(sorted.begin(), sorted.end());
    if (sorted != columns || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      fail_at(set, set.columns_line, "columns",
              "the columns must be distinct and in the sensory vector's order");
    }
    for (const sim::Space& s : layout.spaces()) {
      if (s.name == set.space) {
        fail_at(set, set.space_line, "space",
                "'" + set.space + "' is the layout's own space: name the file's space otherwise, "
                "or drop columns");
      }
    }
    space = sensory_columns(layout, set.space, columns);
    for (const DeclaredSpace& d : graph.spaces) {
      if (d.name != set.space) continue;
      std::vector<int> zero_based;
      for (int c : d.columns) zero_based.push_back(c - 1);
      if (zero_based != columns) {
        fail_at(set, set.columns_line, "columns",
                "the architecture '" + graph.name + "' declares '" + set.space +
                    "' with other columns (" + graph.file + ":" + std::to_string(d.line) + ")");
      }
    }
  } else {
    try {
      space = resolve_space(graph, layout, motor_dims, set.space, set.space_line);
    } catch (const core::InputError& e) {
      fail_at(set, set.space_line, "space",
              "no space '" + set.space + "' in this run (" + e.what() +
                  "); or declare it in the goal file with columns = [...]");
    }
    if (space.motor) fail_at(set, set.space_line, "space", "test goals are not in the motor space");
  }
  for (std::size_t i = 0; i < set.points.size(); ++i) {
    if (static_cast<int>(set.points[i].size()) != space.size) {
      fail_at(set, set.point_lines[i], set.how == "points" ? "points[" + std::to_string(i) + "]"
                                                           : set.how,
              "a point of " + std::to_string(set.points[i].size()) + " numbers, but the space '" +
                  set.space + "' has " + std::to_string(space.size) + " dimensions");
    }
  }
  return space;
}

}  // namespace tooluse::learning
