#pragma once
// How the scene looks: colours, stroke sizes, the default view and the
// anti-aliasing, read once from assets/render/style.toml and then const.
// Sizes are in world units, so a bigger picture is the same figure, finer.
#include <optional>
#include <string>

#include "render/draw_list.h"
#include "render/view.h"

namespace tooluse::render {

struct Palette {
  Rgba background;
  Rgba grid;   // faint lines every grid_spacing
  Rgba base;   // the arm's fixed base
  Rgba link;   // arm links
  Rgba joint;  // joint discs
  Rgba gripper;
  Rgba stick1;  // the long stick (blue in the draft's Fig. 5)
  Rgba stick2;  // the short stick (red)
  Rgba handle;  // the handle-end marker of a stick
  Rgba held1;   // halo around stick 1 while held
  Rgba held2;   // around stick 2
  Rgba sphere;
  Rgba sphere_outline;
  Rgba box_fill;
  Rgba box_outline;
  Rgba box_label;
  Rgba box_target;  // fill of the box that holds the sphere
  Rgba hand_path;
  Rgba stick1_path;  // far end of stick 1 over the movement
  Rgba stick2_path;
  Rgba sphere_path;
  Rgba caption;
};

// World units. The link and stick widths and the sphere's radius are the
// profile's ([environment.box2d]): the picture shows the bodies' sizes.
struct Sizes {
  double grid_spacing;
  double grid_width;
  double base_width;  // the base plate, centred under joint 1
  double base_height;
  double joint_radius;
  double gripper_width;   // stroke of the fingers
  double gripper_open;    // half the gap between the fingers, open
  double gripper_closed;  // the same, closed
  double finger_length;
  double handle_radius;
  double held_halo;  // extra width of the halo on each side
  double sphere_outline;
  double box_outline;
  double box_label;  // text height
  double path_width;
  double path_marker;  // radius of the start marker of a path
  double caption;      // text height
};

struct Snapshot {
  float oldest_alpha;  // the oldest ghost's opacity
  float newest_alpha;  // the newest ghost's
};

struct Style {
  std::string source;  // the file it came from
  Palette colours;
  Sizes sizes;
  Snapshot snapshot;
  ViewBox default_view;
  double antialias = 1;  // width of the edges' coverage ramp, pixels (0: aliased edges)
  std::string font;      // a TrueType file (FreeType)
};

// Reads a style file; every key is required, an unknown or invalid key is a
// core::InputError with file:line.
Style load_style(const std::string& path);
// assets/render/style.toml under sim::assets_dir().
std::string default_style_path();

// "#rrggbb" or "#rrggbbaa" (hex digits, either case); nullopt otherwise.
std::optional<Rgba> parse_colour(const std::string& text);

}  // namespace tooluse::render
