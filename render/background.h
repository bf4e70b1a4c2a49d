#pragma once
// The pieces every picture's background shares, whatever the scene: the
// faint grid across the view and the arm's base plate.
#include "render/draw_list.h"
#include "render/style.h"
#include "render/view.h"
#include "sim/vec2.h"

namespace tooluse::render {

// Sets the background colour and adds the grid lines ("grid.N") at
// multiples of the style's spacing, doubled until a few hundred remain.
void add_grid(DrawList& d, const ViewBox& view, const Style& style);

// The base ("base"): a plate under joint 1, narrower at the top.
void add_base(DrawList& d, sim::Vec2 base, const Style& style);

}  // namespace tooluse::render
