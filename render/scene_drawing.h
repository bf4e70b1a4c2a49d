#pragma once
// The draw list of any scene (docs/scenes.md), as SceneBuilder draws the
// classic one: a frame of one instant, or a snapshot of a whole movement
// (ghosted poses, the paths of what moved, the final frame). The kinds are
// told apart by colour: each stick end kind has one (its sticks' far ends,
// and the objects it moves, filled with it); an object no rule can move is
// drawn hollow; a distractor is a grey disc with a dark rim.
#include <string>
#include <vector>

#include "render/draw_list.h"
#include "render/picture.h"
#include "render/style.h"
#include "render/view.h"
#include "sim/outcome.h"
#include "sim/scene.h"

namespace tooluse::render {

class SceneDrawing {
 public:
  // Both are kept by reference and must outlive the drawing.
  SceneDrawing(const sim::SceneDef& scene, const Style& style);

  DrawList frame(const sim::SceneFrame& frame, const ViewBox& view,
                 const std::vector<std::string>& caption = {}) const;
  // `frames`: the rest, then one per step (Outcome::frames).
  DrawList snapshot(const std::vector<sim::SceneFrame>& frames, int ghosts, const ViewBox& view,
                    const std::vector<std::string>& caption = {}) const;

  // The colour of a stick end kind (and of the objects it moves).
  Rgba kind_colour(const std::string& kind) const;
  // What is happening at `frame`: the sticks held and the objects moved
  // from their rest ("holding stick1 · magnetic1 moved").
  std::string state_words(const sim::SceneFrame& frame) const;

 private:
  void add_background(DrawList& d, const ViewBox& view, const sim::SceneFrame& f) const;
  void add_stick(DrawList& d, const std::string& tag, int i, const sim::StickFrame& s, float alpha,
                 bool halo) const;
  void add_arm(DrawList& d, const std::string& tag, const sim::SceneFrame& f, float alpha,
               bool joints) const;
  void add_object(DrawList& d, const std::string& tag, int i, sim::Vec2 at, float alpha) const;
  void add_state(DrawList& d, const sim::SceneFrame& f) const;
  void add_caption(DrawList& d, const ViewBox& view, const std::vector<std::string>& lines) const;

  const sim::SceneDef& scene_;
  const Style& style_;
  std::vector<std::string> kinds_;  // in order of first appearance
};

// The picture of a scene other than the classic one, as picture() is for
// the classic: a frame of frames[*spec.state] (the last if empty) or a
// snapshot. Throws core::InputError on a state outside `frames`.
DrawList scene_picture(const SceneDrawing& drawing, std::span<const sim::SceneFrame> frames,
                       const PictureSpec& spec, const ViewBox& view, const std::string& head);

}  // namespace tooluse::render
