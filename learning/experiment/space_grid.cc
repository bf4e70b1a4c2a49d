#include "learning/experiment/space_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace tooluse::learning {

namespace {
// Up to 2^26 cells (8 MB of bits) a bitmap, beyond a hash set.
constexpr std::uint64_t kBitmapCells = std::uint64_t(1) << 26;
}  // namespace

std::vector<int> SpaceGrid::default_cells(int dims) {
  assert(dims >= 1);
  // b^d in doubles: exact for the small integers compared here.
  auto power = [](double b, int d) {
    double p = 1;
    for (int k = 0; k < d; ++k) p *= b;
    return p;
  };
  const double target = double(kDefaultCells);
  int b = 1;
  while (power(b + 1, dims) <= target) ++b;
  if (b < 2) return std::vector<int>(dims, 2);
  // k of the dimensions at b + 1, the k whose total is nearest the target
  // by ratio (the smaller k on a tie).
  int best = 0;
  double best_gap = std::abs(std::log(power(b, dims) / target));
  for (int k = 1; k <= dims; ++k) {
    const double gap = std::abs(std::log(power(b + 1, k) * power(b, dims - k) / target));
    if (gap < best_gap) {
      best = k;
      best_gap = gap;
    }
  }
  std::vector<int> cells(dims, b);
  for (int k = 0; k < best; ++k) cells[k] = b + 1;
  return cells;
}

SpaceGrid::SpaceGrid(std::string space, std::vector<int> cells, std::vector<sim::Interval> bounds)
    : space_(std::move(space)), cells_(std::move(cells)), bounds_(std::move(bounds)) {
  assert(cells_.size() == bounds_.size() && !cells_.empty());
  for (std::size_t j = 0; j < cells_.size(); ++j) {
    assert(cells_[j] >= 1 && bounds_[j].min < bounds_[j].max);
    assert(total_ <= kMaxCells / static_cast<std::uint64_t>(cells_[j]));  // checked by the caller
    total_ *= static_cast<std::uint64_t>(cells_[j]);
    width_.push_back((bounds_[j].max - bounds_[j].min) / cells_[j]);
  }
  if (total_ <= kBitmapCells) bits_.assign((total_ + 63) / 64, 0);
}

int SpaceGrid::cell(int j, double v) const {
  const double c = std::trunc((v - bounds_[j].min) / width_[j]);
  if (!(c >= 0)) return 0;  // NaN too: a cast of NaN to int is undefined
  return static_cast<int>(std::min(c, double(cells_[j] - 1)));
}

void SpaceGrid::observe(std::span<const double> point) {
  assert(point.size() == cells_.size());
  std::uint64_t index = 0;
  for (std::size_t j = 0; j < cells_.size(); ++j) {
    index = index * static_cast<std::uint64_t>(cells_[j]) +
            static_cast<std::uint64_t>(cell(static_cast<int>(j), point[j]));
  }
  if (!bits_.empty()) {
    std::uint64_t& word = bits_[index / 64];
    const std::uint64_t bit = std::uint64_t(1) << (index % 64);
    if (!(word & bit)) {
      word |= bit;
      ++reached_count_;
    }
  } else if (reached_.insert(index).second) {
    ++reached_count_;
  }
}

}  // namespace tooluse::learning
