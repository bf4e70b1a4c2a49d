#pragma once
// The Box2D engine of any scene (docs/scenes.md): the arm of any number of
// links driven by its motors as in the classic Box2D engine
// (sim/box2d_engine.h), the scene's rules for everything else
// (sim/scene_rules.h).
// - kinematic contact runs every element kind: a grasped stick is welded to
//   the last link and a caught object to its stick's far end, distractors
//   walk, immovable objects stay.
// - physical contact runs the scenes where a held stick pushes discs: an
//   object moved by any stick, drawn as a disc, is a Box2D disc that held
//   sticks push (no catch); distractors walk and immovable objects stay,
//   as nothing touches them. A scene with an object moved only by some
//   kinds of ends (a magnetic catch has no push) or a square one to push,
//   or a stick with angle noise (its body is the hand's), is refused.
// On the classic scene written as elements both modes give the classic
// Box2D engine's outcomes bit for bit (tested).
#include <cstdint>
#include <memory>
#include <string>

#include "sim/box2d_settings.h"
#include "sim/engine_kind.h"
#include "sim/scene.h"
#include "sim/scene_runner.h"

namespace tooluse::sim {

// Why a scene cannot run under a contact mode: the element (`elements`:
// "objects", "sticks" or "box2d"; `index` into them, -1 for box2d), the key
// at fault and why. Empty `why`: it can.
struct Box2dSceneRefusal {
  std::string elements;
  int index = -1;
  std::string key;
  std::string why;
};
Box2dSceneRefusal box2d_scene_refusal(const SceneDef& scene, const Box2dSettings& settings,
                                      ContactMode contact);

// `scene` and `settings` must outlive the engine; `dt`: seconds a movement
// step; `steps`: steps a movement. Throws InputError when
// box2d_scene_refusal() refuses (the caller names the file and line first).
std::unique_ptr<SceneRunner> make_box2d_scene_engine(const SceneDef& scene,
                                                     const Box2dSettings& settings, double dt,
                                                     int steps, ContactMode contact,
                                                     std::uint64_t seed = 0);

}  // namespace tooluse::sim
