#pragma once
// A named space a module reads or writes: the motor space or one of the
// sensory spaces (hand, stick1, stick2, object, boxes, or all of S), as an
// offset and size into its vector, with the bounds that are also its
// goal-sampling box (SPEC §2.6, §4.1).
#include <span>
#include <string>
#include <vector>

#include "sim/sensory.h"
#include "sim/vec2.h"

namespace tooluse::learning {

struct SpaceDef {
  std::string name;        // "motor", "hand", ..., "sensory" (all 25 dims)
  bool motor = false;      // true: a slice of the motor vector, else of the sensory vector
  int offset = 0;
  int size = 0;
  std::vector<sim::Interval> bounds;  // one per dimension

  // |max - min| of the bounds, the competence normaliser D (SPEC §4.3).
  double diagonal() const;
  // This space's slice of a motor or sensory vector.
  std::span<const double> slice(std::span<const double> motor,
                                std::span<const double> sensory) const;
};

// The motor space [-1,1]^dims.
SpaceDef motor_space(int dims);
// A named sensory space of the layout, "sensory" for all of S, or adjacent
// spaces joined by '+' in layout order ("hand+stick1": columns 1-15).
// Throws core::InputError on an unknown name or spaces that do not adjoin.
SpaceDef sensory_space(const sim::SensoryLayout& layout, const std::string& name);

// Euclidean distance and its square, summed in dimension order (the same
// order everywhere, so that ties are decided identically).
double squared_distance(std::span<const double> a, std::span<const double> b);
double distance(std::span<const double> a, std::span<const double> b);

}  // namespace tooluse::learning
