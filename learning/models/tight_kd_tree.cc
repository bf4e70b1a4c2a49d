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

TightKdTree::TightKdTree(std::vector<double> rows, std::size_t dims,
                         std::vector<std::uint32_t>& order)
    : dims_(dims), stride_(kRecordHeader + 2 * dims) {
  assert(dims > 0 && rows.size() % dims == 0);
  const std::size_t n = rows.size() / dims;
  order.resize(n);
  std::iota(order.begin(), order.end(), 0u);
  if (n == 0) return;
  // A binary tree with leaves of at most kLeafSize rows has fewer than
  // 2n / (kLeafSize / 2) nodes; reserve so that building never reallocates.
  const std::size_t most = 2 * (n / (kLeafSize / 2) + 1);
  std::vector<double> boxes;  // exact, per node: lo[dims], hi[dims]
  std::vector<std::uint32_t> links;  // per node: begin, end, left
  boxes.reserve(most * 2 * dims);
  links.reserve(most * 3);
  boxes.resize(2 * dims);
  links.resize(3);
  build(0, 0, static_cast<std::uint32_t>(n), order, rows.data(), boxes, links);
  const std::size_t nodes = links.size() / 3;
  records_.assign(nodes * stride_, 0);
  for (std::size_t i = 0; i < nodes; ++i) {
    std::uint32_t* r = records_.data() + i * stride_;
    std::copy_n(links.data() + 3 * i, 3, r);
    const double* lo = boxes.data() + i * 2 * dims;
    const double* hi = lo + dims;
    for (std::size_t d = 0; d < dims; ++d) {
      r[kRecordHeader + d] = std::bit_cast<std::uint32_t>(round_down(lo[d]));
      r[kRecordHeader + dims + d] = std::bit_cast<std::uint32_t>(round_up(hi[d]));
    }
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
  points_ = std::move(rows);
}

void TightKdTree::build(std::uint32_t node, std::uint32_t begin, std::uint32_t end,
                        std::vector<std::uint32_t>& order, const double* coords,
                        std::vector<double>& boxes, std::vector<std::uint32_t>& links) {
  links[3 * node] = begin;
  links[3 * node + 1] = end;
  auto box_lo = [&](std::uint32_t i) { return boxes.data() + std::size_t(i) * 2 * dims_; };
  auto box_hi = [&](std::uint32_t i) { return box_lo(i) + dims_; };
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
  const auto left = static_cast<std::uint32_t>(links.size() / 3);
  links[3 * node + 2] = left;
  links.resize(links.size() + 6);
  boxes.resize(links.size() / 3 * 2 * dims_);
  build(left, begin, mid, order, coords, boxes, links);
  build(left + 1, mid, end, order, coords, boxes, links);
  // The union of the children's boxes.
  for (std::size_t d = 0; d < dims_; ++d) {
    box_lo(node)[d] = std::min(box_lo(left)[d], box_lo(left + 1)[d]);
    box_hi(node)[d] = std::max(box_hi(left)[d], box_hi(left + 1)[d]);
  }
}

}  // namespace tooluse::learning
