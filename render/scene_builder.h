#pragma once
// The first stage of the renderer (MuJoCo's mjv_updateScene): the static
// scene description (a profile's environment) and the state of one instant,
// or of a whole movement, become a draw list of plain shapes in world
// coordinates. Pure: no GL, no files; the same input gives the same list.
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "render/draw_list.h"
#include "render/style.h"
#include "render/view.h"
#include "sim/outcome.h"
#include "sim/profile.h"

namespace tooluse::render {

class SceneBuilder {
 public:
  // Both are kept by reference and must outlive the builder.
  SceneBuilder(const sim::EnvironmentDef& env, const Style& style);

  // The scene at one instant, like Fig. 1 of the draft: grid, boxes (the
  // one holding the sphere tinted), base, sticks (the held ones with a
  // halo), arm and gripper (open or closed), sphere, then the caption lines
  // in the top-left corner of `view` (the effective box of the View).
  DrawList frame(const sim::SceneState& state, const ViewBox& view,
                 const std::vector<std::string>& caption = {}) const;

  // A whole movement in one picture: `states` is the rest state then one
  // state per step (Outcome::states). `ghosts` earlier poses fade in with
  // age (see ghost_indices), then the paths of the hand, of the far ends of
  // the sticks that moved and of the sphere if it moved, then the final
  // state drawn as frame() draws it, and a legend of the paths in the
  // bottom-left corner.
  DrawList snapshot(std::span<const sim::SceneState> states, int ghosts, const ViewBox& view,
                    const std::vector<std::string>& caption = {}) const;

 private:
  void add_background(DrawList& d, const ViewBox& view, int target_box) const;
  void add_stick(DrawList& d, const std::string& tag, int i, const sim::StickState& s, float alpha,
                 bool halo) const;
  void add_arm(DrawList& d, const std::string& tag, const sim::SceneState& s, float alpha,
               bool joints) const;
  void add_gripper(DrawList& d, const std::string& tag, const sim::SceneState& s,
                   float alpha) const;
  void add_sphere(DrawList& d, const std::string& tag, sim::Vec2 at, float alpha) const;
  void add_state(DrawList& d, const sim::SceneState& s) const;
  void add_caption(DrawList& d, const ViewBox& view, const std::vector<std::string>& lines) const;
  void add_legend(DrawList& d, const ViewBox& view,
                  const std::vector<std::pair<std::string, Rgba>>& paths) const;

  const sim::EnvironmentDef& env_;
  const Style& style_;
};

// Which of `states` states (index 0 = rest, the last = final) are drawn as
// ghosts: `ghosts` indices spread evenly over [0, states - 1), oldest first,
// distinct, so the rest pose is always the first. Fewer when there are
// fewer earlier states. Throws core::InputError if ghosts < 1.
std::vector<int> ghost_indices(int states, int ghosts);

// The opacity of ghost `k` of `count` (0 = oldest): linear from the style's
// oldest to newest alpha.
float ghost_alpha(const Style& style, int k, int count);

}  // namespace tooluse::render
