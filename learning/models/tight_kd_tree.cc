#include "learning/models/tight_kd_tree.h"

#include <algorithm>
#include <cassert>
#include <bit>
#include <cmath>
#include <limits>
#include <numeric>

namespace tooluse::learning {

namespace {

// The float nearest to v on the side away from the box's inside.
float round_down(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) > v) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}
float round_up(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) < v) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

}  // namespace

TightKdTree::TightKdTree(core::ReallocBuffer<double> rows, std::size_t dims,
                         std::vector<std::uint32_t>& order)
    : TightKdTree(Storage{std::move(rows), {}, {}}, dims, order) {}

TightKdTree::TightKdTree(Storage storage, std::size_t dims, std::vector<std::uint32_t>& order)
    : dims_(dims),
      stride_(kRecordHeader + 4 * dims),
      inner_(std::move(storage.inner)),
      leaf_begin_(std::move(storage.leaves)) {
  core::ReallocBuffer<double>& rows = storage.rows;
  inner_.clear();
  leaf_begin_.clear();
  assert(dims > 0 && rows.size() % dims == 0);
  const std::size_t n = rows.size() / dims;
  assert(n < kLeaf);
  order.resize(n);
  std::iota(order.begin(), order.end(), 0u);
  if (n == 0) return;
  // Room for a tree whose leaves hold more than kLeafSize / 2 rows, as
  // median splits give; midpoint splits may make more nodes, and the arrays
  // grow (the build addresses them by index). Splits are at midpoints for
  // at most `midpoint_levels` levels and at medians below, which halve, so
  // the depth is below midpoint_levels + log2(n) + 2.
  const std::size_t most = n / (kLeafSize / 2) + 2;
  inner_.reserve(most * stride_);
  leaf_begin_.reserve(most + 1);
  const std::size_t midpoint_levels = 2 * std::bit_width(n);
  const std::size_t depth = midpoint_levels + std::bit_width(n) + 2;
  std::vector<double> scratch((depth + 1) * 4 * dims);
  std::vector<double> box(2 * dims);
  std::vector<std::uint32_t> spare(n);
  root_ = build(0, static_cast<std::uint32_t>(n), order, rows.data(), box.data(),
                box.data() + dims, scratch.data(), spare.data(), midpoint_levels);
  leaf_begin_.push_back(static_cast<std::uint32_t>(n));
  root_box_.resize(2 * dims);
  for (std::size_t d = 0; d < dims; ++d) {
    root_box_[d] = round_down(box[d]);
    root_box_[dims + d] = round_up(box[dims + d]);
  }
  // Rows into slot order, in place: slot s takes row order[s], following
  // each cycle of the permutation once.
  std::vector<bool> placed(n, false);
  std::vector<double> held(dims);
  for (std::size_t s = 0; s < n; ++s) {
    if (placed[s] || order[s] == s) continue;
    std::copy_n(rows.data() + s * dims, dims, held.data());
    std::size_t at = s;
    for (;;) {
      placed[at] = true;
      const std::size_t from = order[at];
      if (from == s) {
        std::copy_n(held.data(), dims, rows.data() + at * dims);
        break;
      }
      std::copy_n(rows.data() + from * dims, dims, rows.data() + at * dims);
      at = from;
    }
  }
  rows.resize(blocked_size(n, dims), 0.0);
  to_blocks(rows.data(), n, dims);
  points_ = std::move(rows);
}

TightKdTree::Storage TightKdTree::take() && {
  const std::size_t n = size();
  from_blocks(points_.data(), n, dims_);
  points_.resize(n * dims_, 0.0);
  root_box_.clear();
  return {std::move(points_), std::move(inner_), std::move(leaf_begin_)};
}

std::uint32_t TightKdTree::build(std::uint32_t begin, std::uint32_t end,
                                 std::vector<std::uint32_t>& order, const double* coords,
                                 double* lo, double* hi, double* scratch, std::uint32_t* spare,
                                 std::size_t midpoint_levels) {
  auto row = [&](std::uint32_t i) { return coords + std::size_t(order[i]) * dims_; };
  // The tight box of rows [begin, end) of `order` into lo, hi.
  auto bound_rows = [&] {
    std::copy_n(row(begin), dims_, lo);
    std::copy_n(row(begin), dims_, hi);
    for (std::uint32_t i = begin + 1; i < end; ++i) {
      const double* p = row(i);
      for (std::size_t d = 0; d < dims_; ++d) {
        lo[d] = std::min(lo[d], p[d]);
        hi[d] = std::max(hi[d], p[d]);
      }
    }
  };
  auto leaf = [&] {
    leaf_begin_.push_back(begin);
    return kLeaf | static_cast<std::uint32_t>(leaf_begin_.size() - 1);
  };
  if (end - begin <= kLeafSize) {
    bound_rows();
    return leaf();
  }
  // Split the widest dim at the middle of its range (the rows below it to
  // the left). The widths are estimated from an evenly spread subset of the
  // rows, which is enough to choose a dim and keeps building cheap; the
  // boxes themselves are exact. A midpoint split is one pass over the rows,
  // where selecting the median took several, and it follows the data's
  // clusters: against median splits, `BM_NearestIndexAdd` -26 % to -40 %,
  // `BM_NearestIndexQuery` -2 % (H1's stick space) to -22 % (its hand
  // space), H0-TR at 300 000 -13 %, H1 -4 % (docs/benchmarks.md,
  // 2026-12-18). Once no midpoint levels are left (`midpoint_levels` counts
  // down), or when the cut leaves a side empty (a cut rounded onto the end
  // of a range a few ulps wide, a range wider than the largest double), the
  // median row, which halves: the depth stays bounded.
  const std::uint32_t n = end - begin;
  const std::uint32_t step = std::max<std::uint32_t>(1, n / kLeafSize);
  std::copy_n(row(begin), dims_, lo);
  std::copy_n(row(begin), dims_, hi);
  for (std::uint32_t i = begin + step; i < end; i += step) {
    const double* p = row(i);
    for (std::size_t d = 0; d < dims_; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  }
  std::size_t split = 0;
  for (std::size_t d = 1; d < dims_; ++d) {
    if (hi[d] - lo[d] > hi[split] - lo[split]) split = d;
  }
  if (hi[split] == lo[split]) {
    // The subset is one point: check all rows before giving up splitting.
    bound_rows();
    for (std::size_t d = 1; d < dims_; ++d) {
      if (hi[d] - lo[d] > hi[split] - lo[split]) split = d;
    }
    if (hi[split] == lo[split]) return leaf();  // identical rows: a leaf, however many
  }
  auto value = [&](std::uint32_t a) { return coords[std::size_t(a) * dims_ + split]; };
  std::uint32_t mid = begin;
  if (midpoint_levels > 0) {
    // The rows below the cut to the front, in their order, the others into
    // `spare`, then after them. No branch on the comparison, whose outcome
    // is a coin toss: std::partition, which branched on it, was half of
    // the build's time, mispredicted and waiting on each row's value in
    // turn, where without the branch the loads of many rows overlap. The
    // build went from 7.6 to 6.0 % of an H1 trial (perf, 2026-12-22). The
    // order inside each side differs from std::partition's, so trees differ;
    // what a search finds does not (the brute-force answer, whatever the tree).
    const double cut = lo[split] + (hi[split] - lo[split]) / 2;
    std::uint32_t* rows = order.data();
    std::uint32_t front = begin;
    std::size_t others = 0;
    for (std::uint32_t i = begin; i < end; ++i) {
      const std::uint32_t a = rows[i];
      const bool under = value(a) < cut;
      rows[front] = a;  // front <= i: row i has been read
      spare[others] = a;
      front += under;
      others += !under;
    }
    std::copy_n(spare, others, rows + front);
    mid = front;
  }
  if (mid == begin || mid == end) {
    mid = begin + n / 2;
    std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) { return value(a) < value(b); });
  }
  // This node's record comes before its subtrees' (depth first), so that a
  // search going down the left side reads forward.
  const auto inner = static_cast<std::uint32_t>(inner_.size() / stride_);
  inner_.resize(inner_.size() + stride_, 0u);
  double* lo0 = scratch;
  double* hi0 = lo0 + dims_;
  double* lo1 = hi0 + dims_;
  double* hi1 = lo1 + dims_;
  double* below = hi1 + dims_;
  const std::size_t below_levels = midpoint_levels > 0 ? midpoint_levels - 1 : 0;
  const std::uint32_t left =
      build(begin, mid, order, coords, lo0, hi0, below, spare, below_levels);
  const std::uint32_t right = build(mid, end, order, coords, lo1, hi1, below, spare, below_levels);
  std::uint32_t* r = inner_.data() + std::size_t(inner) * stride_;
  r[0] = left;
  r[1] = right;
  std::uint32_t* box = r + kRecordHeader;
  for (std::size_t d = 0; d < dims_; ++d, box += 4) {
    box[0] = std::bit_cast<std::uint32_t>(round_down(lo0[d]));
    box[1] = std::bit_cast<std::uint32_t>(round_down(lo1[d]));
    box[2] = std::bit_cast<std::uint32_t>(round_up(hi0[d]));
    box[3] = std::bit_cast<std::uint32_t>(round_up(hi1[d]));
    // This node's box: the union of its children's. A NaN bound (a child
    // whose first row has a NaN there: its other rows' values are unknown
    // to the box) stays NaN, which bounds that dim by 0 (box_term()); a
    // plain std::min would drop the right child's NaN and with it rows.
    lo[d] = std::isnan(lo1[d]) ? lo1[d] : std::min(lo0[d], lo1[d]);
    hi[d] = std::isnan(hi1[d]) ? hi1[d] : std::max(hi0[d], hi1[d]);
  }
  return inner;
}

}  // namespace tooluse::learning
