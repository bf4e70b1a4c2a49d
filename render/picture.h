#pragma once
// A picture of the scene or of one movement, as `tooluse render` and the
// Python module's render() draw it: a frame of one state, or a snapshot of
// the whole movement, captioned (render/caption.h). This is the choice
// between SceneBuilder::frame and ::snapshot, the caption that goes with
// it, and the checks of the request, in one place for both callers.
#include <optional>
#include <span>
#include <string>

#include "render/draw_list.h"
#include "render/scene_builder.h"
#include "render/view.h"
#include "sim/outcome.h"
#include "sim/profile.h"

namespace tooluse::render {

struct PictureSpec {
  // A frame of states[*state] (0 the rest state, t + 1 after step t);
  // empty: the last state.
  std::optional<int> state;
  int snapshots = 0;    // > 0: a snapshot with this many ghosted poses, not a frame
  bool caption = true;  // false: no caption lines
};

// The index into Outcome::states of step `t`. Throws core::InputError
// "<what>: expected 'rest' or a step in 0..<steps - 1>" unless 0 <= t < steps.
int step_state_index(int t, int steps, const std::string& what);

// Throws core::InputError "<what>: expected 1..<steps> ghosted poses" unless
// 1 <= ghosts <= steps.
void check_snapshots(int ghosts, int steps, const std::string& what);

// The picture's draw list. `states` is Outcome::states (the rest state,
// then one per step) or, for the scene at rest, the rest state alone; a
// snapshot needs a movement. `head` begins the caption (caption_head).
// Throws core::InputError if spec.state is outside `states`.
DrawList picture(const SceneBuilder& builder, const sim::EnvironmentDef& env,
                 std::span<const sim::SceneState> states, const PictureSpec& spec,
                 const ViewBox& view, const std::string& head);

}  // namespace tooluse::render
