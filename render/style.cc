#include "render/style.h"

#include <cctype>
#include <filesystem>
#include <system_error>

#include "core/error.h"
#include "core/toml_reader.h"
#include "sim/profile.h"

namespace tooluse::render {

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  const char l = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (l >= 'a' && l <= 'f') return l - 'a' + 10;
  return -1;
}

Rgba colour(core::TableReader& t, std::string_view key) {
  const std::string text = t.string(key);
  std::optional<Rgba> c = parse_colour(text);
  if (!c) t.fail(key, "expected a colour \"#rrggbb\" or \"#rrggbbaa\", got \"" + text + "\"");
  return *c;
}

double size(core::TableReader& t, std::string_view key) { return t.positive(key); }

float opacity(core::TableReader& t, std::string_view key) {
  const double v = t.number(key);
  if (!(v > 0 && v <= 1)) t.fail(key, "expected an opacity in (0, 1]");
  return static_cast<float>(v);
}

Palette read_palette(core::TableReader t) {
  Palette p;
  p.background = colour(t, "background");
  p.grid = colour(t, "grid");
  p.base = colour(t, "base");
  p.link = colour(t, "link");
  p.joint = colour(t, "joint");
  p.gripper = colour(t, "gripper");
  p.stick1 = colour(t, "stick1");
  p.stick2 = colour(t, "stick2");
  p.handle = colour(t, "handle");
  p.held1 = colour(t, "held1");
  p.held2 = colour(t, "held2");
  p.sphere = colour(t, "sphere");
  p.sphere_outline = colour(t, "sphere_outline");
  p.box_fill = colour(t, "box_fill");
  p.box_outline = colour(t, "box_outline");
  p.box_label = colour(t, "box_label");
  p.box_target = colour(t, "box_target");
  p.hand_path = colour(t, "hand_path");
  p.stick1_path = colour(t, "stick1_path");
  p.stick2_path = colour(t, "stick2_path");
  p.sphere_path = colour(t, "sphere_path");
  p.caption = colour(t, "caption");
  t.finish();
  return p;
}

Sizes read_sizes(core::TableReader t) {
  Sizes s;
  s.grid_spacing = size(t, "grid_spacing");
  s.grid_width = size(t, "grid_width");
  s.base_width = size(t, "base_width");
  s.base_height = size(t, "base_height");
  s.joint_radius = size(t, "joint_radius");
  s.gripper_width = size(t, "gripper_width");
  s.gripper_open = size(t, "gripper_open");
  s.gripper_closed = size(t, "gripper_closed");
  if (s.gripper_closed > s.gripper_open) {
    t.fail("gripper_closed", "must not exceed gripper_open");
  }
  s.finger_length = size(t, "finger_length");
  s.handle_radius = size(t, "handle_radius");
  s.held_halo = size(t, "held_halo");
  s.sphere_outline = size(t, "sphere_outline");
  s.box_outline = size(t, "box_outline");
  s.box_label = size(t, "box_label");
  s.path_width = size(t, "path_width");
  s.path_marker = size(t, "path_marker");
  s.caption = size(t, "caption");
  t.finish();
  return s;
}

Snapshot read_snapshot(core::TableReader t) {
  Snapshot s;
  s.oldest_alpha = opacity(t, "oldest_alpha");
  s.newest_alpha = opacity(t, "newest_alpha");
  if (s.oldest_alpha > s.newest_alpha) {
    t.fail("oldest_alpha", "older ghosts are fainter: must not exceed newest_alpha");
  }
  t.finish();
  return s;
}

}  // namespace

std::optional<Rgba> parse_colour(const std::string& text) {
  if ((text.size() != 7 && text.size() != 9) || text[0] != '#') return std::nullopt;
  float channel[4] = {0, 0, 0, 1};
  for (std::size_t i = 1, k = 0; i < text.size(); i += 2, ++k) {
    const int hi = hex_value(text[i]);
    const int lo = hex_value(text[i + 1]);
    if (hi < 0 || lo < 0) return std::nullopt;
    channel[k] = static_cast<float>(hi * 16 + lo) / 255.0f;
  }
  return Rgba{channel[0], channel[1], channel[2], channel[3]};
}

std::string default_style_path() { return sim::assets_dir() + "/render/style.toml"; }

Style load_style(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw core::InputError("cannot read style file '" + path + "'");
  }
  auto document = core::TableReader::parse_file(path);
  core::TableReader root(*document, path, "");
  Style style;
  style.source = path;
  {
    core::TableReader view = root.table("view");
    const std::vector<double> v = view.numbers("default", 4);
    style.default_view = {v[0], v[1], v[2], v[3]};
    if (!(v[0] < v[1]) || !(v[2] < v[3])) {
      view.fail("default", "expected [xmin, xmax, ymin, ymax] with xmin < xmax and ymin < ymax");
    }
    style.antialias = view.number("antialias");
    if (!(style.antialias >= 0 && style.antialias <= 4)) {
      view.fail("antialias", "expected a width in pixels in 0..4");
    }
    style.font = view.string("font");
    // The non-throwing form: a name the system cannot even look up (too
    // long, a component too long) is a bad value, not an internal error.
    std::error_code ec;
    if (!std::filesystem::is_regular_file(style.font, ec)) {
      view.fail("font", "no such font file '" + style.font + "'" +
                            (ec ? " (" + ec.message() + ")" : "") +
                            " (Debian: apt-get install fonts-dejavu-core)");
    }
    view.finish();
  }
  style.colours = read_palette(root.table("colours"));
  style.sizes = read_sizes(root.table("sizes"));
  style.snapshot = read_snapshot(root.table("snapshot"));
  root.finish();
  return style;
}

}  // namespace tooluse::render
