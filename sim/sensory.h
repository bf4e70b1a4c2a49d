#pragma once
// The sensory vector (docs/model.md §2.6): its layout in named spaces with their
// bounds, and its assembly from what the engines observe at every step.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/outcome.h"

namespace tooluse::sim {

// A named group of sensory dimensions: hand, stick1, stick2, object, boxes.
struct Space {
  std::string name;
  int offset = 0;
  int size = 0;
};

// The channels sampled at each sample step, in the order of the vector.
enum class Channel { hand_x, hand_y, gripper, stick1_x, stick1_y, stick2_x, stick2_y };

struct SceneDef;

class SensoryLayout {
 public:
  // The classic scene's (the layout of scene_of_classic(env)).
  explicit SensoryLayout(const EnvironmentDef& env);
  // Any scene's: the sampled channels (the hand's x and y, the gripper, each
  // stick's far end, each object), each at every sample step, then the
  // values at the end (objects, box id and distance). A space per element.
  explicit SensoryLayout(const SceneDef& scene);
  // The column of `channel` at the `sample`-th sample step (0-based); the
  // classic scene's channels only.
  int column(Channel channel, int sample) const {
    return static_cast<int>(channel) * samples_ + sample;
  }
  int dims() const { return static_cast<int>(bounds_.size()); }
  const std::vector<Interval>& bounds() const { return bounds_; }
  const std::vector<Space>& spaces() const { return spaces_; }
  // Throws core::InputError listing the known names.
  const Space& space(std::string_view name) const;
  // The names of each dimension ("hand_x_12", ..., "box_distance").
  const std::vector<std::string>& column_names() const { return names_; }

 private:
  int samples_ = 0;
  std::vector<Interval> bounds_;
  std::vector<Space> spaces_;
  std::vector<std::string> names_;
};

// The 7 channels recorded after each step.
struct StepObservation {
  Vec2 hand;
  double gripper = 0;  // G', +1 open, -1 closed
  std::array<Vec2, kSticks> stick_ends;
};

// id of the first box containing p (closed squares), 0 if none.
int box_containing(const BoxesDef& boxes, Vec2 p);
int box_containing(double side, const std::vector<Vec2>& centres, Vec2 p);
// min(cap, distance from p to the nearest box centre).
double box_distance(const BoxesDef& boxes, Vec2 p);
double box_distance(double cap, const std::vector<Vec2>& centres, Vec2 p);

// Samples the channels at the profile's steps, channel by channel, appends
// the final sphere position, box id and distance, clips to the bounds.
void assemble_sensory(const EnvironmentDef& env, const SensoryLayout& layout,
                      std::span<const StepObservation> steps, Vec2 sphere,
                      std::vector<double>& out);

}  // namespace tooluse::sim
