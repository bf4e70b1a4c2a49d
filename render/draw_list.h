#pragma once
// The renderer's plain data (MuJoCo's mjvScene, in small): shapes in world
// coordinates with RGBA colours, in the order they are painted (later on
// top). It knows nothing of GL, so the scene's geometry is testable alone.
// Every shape carries a tag ("stick.1", "box.3.outline") so tests and tools
// find the shape of a scene element without knowing the drawing order.
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "sim/vec2.h"

namespace tooluse::render {

using sim::Vec2;

// Straight (not premultiplied) colour, each channel in [0, 1].
struct Rgba {
  float r = 0;
  float g = 0;
  float b = 0;
  float a = 1;
  // The same colour with its alpha scaled by `factor` (ghosts).
  Rgba faded(float factor) const { return {r, g, b, a * factor}; }
};
bool operator==(const Rgba& a, const Rgba& b);

// A filled simple polygon (convex or not), drawn once per pixel even where
// its triangulation overlaps, so translucent fills stay even.
struct Polygon {
  std::vector<Vec2> points;  // at least 3, either winding
  Rgba fill;
};

// A filled disc.
struct Circle {
  Vec2 centre;
  double radius = 0;  // world units
  Rgba fill;
};

// A stroked line through the points with round joins; each pixel is
// painted once, so translucent strokes have no darker joints.
struct Polyline {
  std::vector<Vec2> points;  // at least 2
  double width = 0;          // world units
  Rgba colour;
  bool closed = false;     // joins the last point back to the first
  bool round_caps = true;  // false: butt ends (box outlines use closed lines)
};

enum class HAlign { left, centre, right };
enum class VAlign { baseline, middle, top };

// A line of text (the font is the painter's). Its size is the em height in
// world units, so text scales with the picture like every other shape.
struct Text {
  Vec2 anchor;
  std::string text;
  double size = 0;  // world units
  Rgba colour;
  HAlign halign = HAlign::left;
  VAlign valign = VAlign::baseline;  // middle: the ink of the text is centred
};

using Geometry = std::variant<Polygon, Circle, Polyline, Text>;

struct Shape {
  std::string tag;
  Geometry geometry;
};

struct DrawList {
  Rgba background{1, 1, 1, 1};
  std::vector<Shape> shapes;

  void add(std::string tag, Geometry geometry) {
    shapes.push_back({std::move(tag), std::move(geometry)});
  }
  // The first shape with this tag, or nullptr.
  const Shape* find(std::string_view tag) const;
  // Every shape whose tag starts with `prefix`.
  std::vector<const Shape*> find_all(std::string_view prefix) const;
};

}  // namespace tooluse::render
