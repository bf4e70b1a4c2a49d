#pragma once
// The exploration grid of a goal space other than the study's five (a
// condition's own, docs/model.md §6): an axis-aligned grid of cells over
// the space's bounds, counting the cells its values reached, cumulatively
// over the trial as the study's grids do. An architecture file may declare
// the cells per dimension and the bounds ([grids.<space>]); by default a
// d-dimensional space gets about 10 000 cells whatever d, as the study's
// 100 x 100 grids have: each dimension is cut into b or b + 1 equal cells,
// b the largest integer with b^d <= 10 000, the first dimensions taking
// b + 1 while that brings the total nearer 10 000 (by ratio). A 2-D space
// gets 100 x 100, a 6-D one 5^4 x 4^2 = 10 000, a 9-D one 3^7 x 2^2 = 8 748;
// at least two cells a dimension, so beyond 13 dimensions 2^d. So a
// fraction reached means about as much in a 6-D space as in a 2-D one. The
// bounds are fixed, not the reached ones: every trial and condition is
// measured on the same cells.
#include <cstdint>
#include <span>
#include <string>
#include <unordered_set>
#include <vector>

#include "sim/vec2.h"

namespace tooluse::learning {

class SpaceGrid {
 public:
  static constexpr std::uint64_t kDefaultCells = 10000;  // the study's 100 x 100
  // The default cells per dimension of a d-dimensional space (d >= 1).
  static std::vector<int> default_cells(int dims);
  // Grids of more cells than this are refused (a cell index is 64-bit).
  static constexpr std::uint64_t kMaxCells = std::uint64_t(1) << 62;

  // `cells`: per dimension (each >= 1); `bounds`: per dimension, min < max.
  SpaceGrid(std::string space, std::vector<int> cells, std::vector<sim::Interval> bounds);

  // Marks the cell of a point of the space (one value per dimension; a
  // value outside the bounds counts in the edge cell).
  void observe(std::span<const double> point);
  const std::string& space() const { return space_; }
  std::int64_t cells() const { return reached_count_; }
  std::int64_t total() const { return static_cast<std::int64_t>(total_); }
  const std::vector<int>& cells_per_dimension() const { return cells_; }
  const std::vector<sim::Interval>& bounds() const { return bounds_; }
  // The cell of value v along dimension j: trunc((v - min) / width),
  // clipped to the grid (width = (max - min) / cells, as the study's 0.04).
  int cell(int j, double v) const;

 private:
  std::string space_;
  std::vector<int> cells_;
  std::vector<sim::Interval> bounds_;
  std::vector<double> width_;
  std::uint64_t total_ = 1;
  std::int64_t reached_count_ = 0;
  // Up to 2^26 cells one bit a cell (a 25-D space's 2^25: 4 MB); larger
  // ones, the reached cells' indices, at most one per iteration.
  std::vector<std::uint64_t> bits_;
  std::unordered_set<std::uint64_t> reached_;
};

}  // namespace tooluse::learning
