#include "learning/models/tight_kd_tree.h"

#include <algorithm>
#include <cassert>
#include <numeric>

namespace tooluse::learning {

TightKdTree::TightKdTree(const double* coords, std::size_t n, std::size_t dims) : dims_(dims) {
  assert(dims > 0);
  if (n == 0) return;
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  // A binary tree with leaves of at most kLeafSize rows has fewer than
  // 2n / (kLeafSize / 2) nodes; reserve so that building never reallocates.
  nodes_.reserve(2 * (n / (kLeafSize / 2) + 1));
  nodes_.emplace_back();
  boxes_.resize(2 * dims);
  build(0, 0, static_cast<std::uint32_t>(n), order, coords);
  points_.resize(n * dims);
  rows_ = std::move(order);
  for (std::size_t i = 0; i < n; ++i) {
    std::copy_n(coords + std::size_t(rows_[i]) * dims, dims, points_.data() + i * dims);
  }
}

void TightKdTree::build(std::uint32_t node, std::uint32_t begin, std::uint32_t end,
                        std::vector<std::uint32_t>& order, const double* coords) {
  nodes_[node].begin = begin;
  nodes_[node].end = end;
  auto row = [&](std::uint32_t i) { return coords + std::size_t(order[i]) * dims_; };
  // The tight box of rows [begin, end) of `order` into lo, hi.
  auto bound_rows = [&](double* lo, double* hi) {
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
  if (end - begin <= kLeafSize) {
    bound_rows(box_lo(node), box_hi(node));
    return;
  }
  // Split the widest dim at the median row. The widths are estimated from
  // an evenly spread subset of the rows, which is enough to choose a dim
  // and keeps building O(n log n); the boxes themselves are exact.
  std::vector<double> lo(dims_), hi(dims_);
  const std::uint32_t n = end - begin;
  const std::uint32_t step = std::max<std::uint32_t>(1, n / kLeafSize);
  std::copy_n(row(begin), dims_, lo.data());
  std::copy_n(row(begin), dims_, hi.data());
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
    bound_rows(lo.data(), hi.data());
    for (std::size_t d = 1; d < dims_; ++d) {
      if (hi[d] - lo[d] > hi[split] - lo[split]) split = d;
    }
    if (hi[split] == lo[split]) {  // identical rows: a leaf, however many
      std::copy_n(lo.data(), dims_, box_lo(node));
      std::copy_n(hi.data(), dims_, box_hi(node));
      return;
    }
  }
  const std::uint32_t mid = begin + n / 2;
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) {
                     return coords[std::size_t(a) * dims_ + split] <
                            coords[std::size_t(b) * dims_ + split];
                   });
  const auto left = static_cast<std::uint32_t>(nodes_.size());
  nodes_[node].left = left;
  nodes_.emplace_back();
  nodes_.emplace_back();
  boxes_.resize(nodes_.size() * 2 * dims_);
  build(left, begin, mid, order, coords);
  build(left + 1, mid, end, order, coords);
  // The union of the children's boxes.
  for (std::size_t d = 0; d < dims_; ++d) {
    box_lo(node)[d] = std::min(box_lo(left)[d], box_lo(left + 1)[d]);
    box_hi(node)[d] = std::max(box_hi(left)[d], box_hi(left + 1)[d]);
  }
}

void TightKdTree::copy_rows(double* out) const {
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    std::copy_n(points_.data() + i * dims_, dims_, out + std::size_t(rows_[i]) * dims_);
  }
}

}  // namespace tooluse::learning
