#include "render/background.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace tooluse::render {

void add_grid(DrawList& d, const ViewBox& view, const Style& style) {
  const Palette& c = style.colours;
  const Sizes& z = style.sizes;
  d.background = c.background;
  // A huge --view would ask for millions of lines: double the spacing
  // until a few hundred remain.
  double g = z.grid_spacing;
  while (std::max(view.width(), view.height()) / g > 200) g *= 2;
  int n = 0;
  // Integer multiples, not accumulated sums, so the lines sit exactly on 0.5, 1, ...
  for (long k = std::lround(std::ceil(view.xmin / g)); k * g <= view.xmax; ++k) {
    const double x = k * g;
    d.add("grid." + std::to_string(n++),
          Polyline{{{x, view.ymin}, {x, view.ymax}}, z.grid_width, c.grid, false, false});
  }
  for (long k = std::lround(std::ceil(view.ymin / g)); k * g <= view.ymax; ++k) {
    const double y = k * g;
    d.add("grid." + std::to_string(n++),
          Polyline{{{view.xmin, y}, {view.xmax, y}}, z.grid_width, c.grid, false, false});
  }
}

void add_base(DrawList& d, sim::Vec2 b, const Style& style) {
  const Sizes& z = style.sizes;
  const double w = z.base_width / 2;
  d.add("base", Polygon{{{b.x - w, b.y - z.base_height},
                         {b.x + w, b.y - z.base_height},
                         {b.x + 0.55 * w, b.y},
                         {b.x - 0.55 * w, b.y}},
                        style.colours.base});
}

}  // namespace tooluse::render
