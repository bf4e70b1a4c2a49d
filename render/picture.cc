#include "render/picture.h"

#include "core/error.h"
#include "render/caption.h"

namespace tooluse::render {

int step_state_index(int t, int steps, const std::string& what) {
  if (t < 0 || t >= steps) {
    throw core::InputError(what + ": expected 'rest' or a step in 0.." + std::to_string(steps - 1));
  }
  return t + 1;
}

void check_snapshots(int ghosts, int steps, const std::string& what) {
  if (ghosts < 1 || ghosts > steps) {
    throw core::InputError(what + ": expected 1.." + std::to_string(steps) + " ghosted poses");
  }
}

DrawList picture(const SceneBuilder& builder, const sim::EnvironmentDef& env,
                 std::span<const sim::SceneState> states, const PictureSpec& spec,
                 const ViewBox& view, const std::string& head) {
  const int count = static_cast<int>(states.size());
  if (count == 0) throw core::InputError("a picture needs at least the rest state");
  auto caption = [&](const std::string& what, const sim::SceneState& s) {
    return spec.caption ? caption_lines(head, what, env, s) : std::vector<std::string>{};
  };
  if (spec.snapshots > 0) {
    if (count < 2) throw core::InputError("a snapshot needs a movement, not the rest state alone");
    check_snapshots(spec.snapshots, count - 1, "snapshots " + std::to_string(spec.snapshots));
    return builder.snapshot(states, spec.snapshots, view,
                            caption(snapshot_words(count - 1, spec.snapshots), states.back()));
  }
  const int index = spec.state.value_or(count - 1);
  if (index < 0 || index >= count) {
    throw core::InputError("state " + std::to_string(index) + " of a picture: expected 0.." +
                           std::to_string(count - 1));
  }
  const sim::SceneState& s = states[index];
  return builder.frame(s, view, caption(step_words(index), s));
}

}  // namespace tooluse::render
