#pragma once
// A named space a module reads or writes: the motor space or one of the
// sensory spaces (hand, stick1, stick2, object, boxes, or all of S), as an
// offset and size into its vector, with the bounds that are also its
// goal-sampling box (docs/model.md §2.6, §4.1).
#include <span>
#include <string>
#include <vector>

#include "sim/sensory.h"
#include "sim/vec2.h"

namespace tooluse::learning {

struct SpaceDef {
  std::string name;        // "motor", "hand", ..., "sensory" (all 25 dims)
  bool motor = false;      // true: a slice of the motor vector, else of the sensory vector
  int offset = 0;          // the first column (0-based)
  int size = 0;
  // The columns (0-based) when they are not the run offset..offset+size-1:
  // a space declared as any subset of the sensory vector; else empty.
  std::vector<int> gathered;
  std::vector<sim::Interval> bounds;  // one per dimension

  bool contiguous() const { return gathered.empty(); }
  // The 0-based columns of the space, in order.
  std::vector<int> columns() const;
  // |max - min| of the bounds, the competence normaliser D (docs/model.md §4.3).
  double diagonal() const;
  // This space's values in a motor or sensory vector: a view into it when
  // the space is contiguous, else gathered into `scratch`.
  std::span<const double> values(std::span<const double> motor, std::span<const double> sensory,
                                 std::vector<double>& scratch) const;
};

// The motor space [-1,1]^dims.
SpaceDef motor_space(int dims);
// A named sensory space of the layout, "sensory" for all of S, or adjacent
// spaces joined by '+' in layout order ("hand+stick1": columns 1-15).
// Throws core::InputError on an unknown name or spaces that do not adjoin.
SpaceDef sensory_space(const sim::SensoryLayout& layout, const std::string& name);
// A space of the given 0-based columns of the sensory vector (in order,
// distinct, in range: the caller checks, with the file and line).
SpaceDef sensory_columns(const sim::SensoryLayout& layout, const std::string& name,
                         const std::vector<int>& columns);

// Euclidean distance and its square, summed in dimension order (the same
// order everywhere, so that ties are decided identically).
double squared_distance(std::span<const double> a, std::span<const double> b);
double distance(std::span<const double> a, std::span<const double> b);

}  // namespace tooluse::learning
