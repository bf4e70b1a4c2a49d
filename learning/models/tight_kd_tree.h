#pragma once
// A static k-d tree over rows of a flat array in which every node keeps the
// tight bounding box of its own rows, in all dims. A search prunes a node by
// the full distance from the query to that box.
//
// Why not nanoflann here: nanoflann bounds a node by the distance to its cell
// (the root box cut by the split planes on the way down), which shrinks in
// one dim per level. The goals of the flat conditions are usually far from
// every stored point, in 10-16 varying dims, and then nearly every cell is
// within reach. The data lie on a low-dimensional set (stick and sphere
// positions follow from the hand's path), so tight boxes shrink in every dim
// as the tree descends and cut most of it away. Measured by replaying the
// 300 000 inverse queries of an H0-GB run on the same buckets: 50.9 s with
// nanoflann 1.4 (static trees plus tail), 15.8 s with this tree; leaf sizes
// 8 to 32 made little difference then (median splits; see kLeafSize).
//
// A search is bound by memory latency (the trees of a 300 000-iteration
// trial are far larger than the caches). The boxes are in single precision
// rounded outwards (lo down, hi up). A float box contains the exact box, so
// the distance to it is never larger than the distance to the exact box
// (the same differences, each no larger, squared and summed in the same
// order, and rounding is monotone): it prunes a node only when the exact
// box would have, the search offers every row the exact boxes would have
// offered (and maybe a few more), and the caller decides on exact
// distances. A node's box is kept in its parent's record, beside its
// sibling's, so that a visit reads one record to bound both children, in
// two vector lanes (learning/models/box_distance.h); a leaf is only
// its row range. Against one record per node with its own box, which the
// search read for each child: nearest-neighbour queries -20 % (H1's hand
// and stick spaces) and -17 % (H0-GB), `BM_NearestIndexQuery`, with the
// two lanes as scalar code; -45 % with them in vector registers
// (docs/benchmarks.md, 2026-12-18).
#include <bit>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/realloc_buffer.h"
#include "learning/models/box_distance.h"
#include "learning/models/row_distances.h"

namespace tooluse::learning {

class TightKdTree {
 public:
  // Leaves of up to 64 rows: a leaf's rows are one run of memory, read in
  // a stream, where each level of inner nodes costs a dependent load. With
  // midpoint splits, against 16 rows, trials at 300 000 iterations: H1
  // -6 %, H0-GB -6 %, H0-TR -5 %; 8 rows gave H1 +10 %, 32 rows H1 -6 %,
  // 128 rows H1 -4 % and H0-GB +5 % (docs/benchmarks.md, 2026-12-18,
  // evening).
  static constexpr std::size_t kLeafSize = 64;

  TightKdTree() = default;
  // Builds over the n = rows.size() / dims rows of `rows`, which it takes
  // and reorders into its own slot order, in place (no second copy of the
  // values at any time). order[s] is the position in `rows` of the row now
  // in slot s.
  TightKdTree(core::ReallocBuffer<double> rows, std::size_t dims,
              std::vector<std::uint32_t>& order);
  // What a tree is made of. Merging trees hands the merged ones' storage
  // on: their rows are moved into the new tree, and the node arrays of one
  // of them are reused, so that a merge writes into pages already mapped.
  struct Storage {
    core::ReallocBuffer<double> rows;
    core::ReallocBuffer<std::uint32_t> inner, leaves;
  };
  // The same, over storage.rows; the other two arrays are room to reuse.
  TightKdTree(Storage storage, std::size_t dims, std::vector<std::uint32_t>& order);

  // (The last entry of leaf_begin_ is the slot count: a tree moved from,
  // whose arrays are empty, has no rows.)
  std::size_t size() const { return leaf_begin_.empty() ? 0 : leaf_begin_.back(); }
  // Where slot s's values start, dim d at row(s)[d * kBlockRows]: the rows
  // are kept in blocks of four (learning/models/row_distances.h), the
  // leaves' scans' layout. The tree is their only copy.
  const double* row(std::size_t slot) const {
    return points_.data() + block_offset(slot, dims_);
  }
  // Every row, in slot order, one after the other, the tree left empty
  // (merging trees moves their values rather than copying them).
  core::ReallocBuffer<double> take_rows() && { return std::move(*this).take().rows; }
  // Everything, the tree left empty; the rows as take_rows() gives them.
  Storage take() &&;

  // Calls visitor.offer(slot, coords) for every slot whose squared distance
  // to `query` (summed in dim order over the tree's dims) is below
  // visitor.limit(), and maybe for others; `coords` is row(slot).
  // limit() may shrink as rows are offered; it is re-read.
  template <class Visitor>
  void search(const double* query, Visitor& visitor) const {
    if (root_box_.empty()) return;
    const double limit = visitor.limit();
    if (root_distance(query, limit) < limit) visit(root_, query, visitor);
  }

 private:
  // A node is an inner node's index or kLeaf | a leaf's index. Leaf i holds
  // slots [leaf_begin_[i], leaf_begin_[i + 1]).
  static constexpr std::uint32_t kLeaf = 1u << 31;
  // An inner node's record: its two children, two unused words, then per
  // dim the children's boxes as float bits, lo0, lo1, hi0, hi1. A node's
  // box is kept by its parent (the root's in root_box_), so one record read
  // bounds both children, each in its own lane of the same arithmetic.
  static constexpr std::size_t kRecordHeader = 4;
  const std::uint32_t* record(std::uint32_t inner) const {
    return inner_.data() + std::size_t(inner) * stride_;
  }

  // Builds the subtree over slots [begin, end) of `order`; returns its node
  // and puts its exact box in lo, hi. `scratch` holds 4 dims per level
  // below, `spare` room for end - begin slots. Its top `midpoint_levels`
  // levels are split at midpoints, those below at medians.
  std::uint32_t build(std::uint32_t begin, std::uint32_t end, std::vector<std::uint32_t>& order,
                      const double* coords, double* lo, double* hi, double* scratch,
                      std::uint32_t* spare, std::size_t midpoint_levels);

  // The squared distance from q to the root's box, or a partial sum of it
  // that already reaches `limit` (the terms are non-negative: the full sum
  // would too, and the node is pruned either way).
  double root_distance(const double* q, double limit) const {
    double s = 0;
    for (std::size_t d = 0; d < dims_; ++d) {
      s += box_term(q[d], root_box_[d], root_box_[dims_ + d]);
      if (s >= limit) return s;
    }
    return s;
  }

  template <class Visitor>
  void visit(std::uint32_t node, const double* q, Visitor& visitor) const {
    if (node & kLeaf) {
      const std::uint32_t leaf = node & ~kLeaf;
      offer_rows_within(
          q, points_.data(), leaf_begin_[leaf], leaf_begin_[leaf + 1], dims_,
          [&] { return visitor.limit(); },
          [&](std::size_t slot, const double* p) {
            visitor.offer(static_cast<std::uint32_t>(slot), p);
          });
      return;
    }
    // The nearer box first: it lowers the limit that prunes the other.
    const std::uint32_t* r = record(node);
    const double limit = visitor.limit();
    double a, b;
    box_pair_distances(r + kRecordHeader, q, dims_, limit, a, b);
    const bool left_first = a <= b;
    const std::uint32_t first = left_first ? r[0] : r[1];
    const std::uint32_t second = left_first ? r[1] : r[0];
    if ((left_first ? a : b) < limit) visit(first, q, visitor);
    if ((left_first ? b : a) < visitor.limit()) visit(second, q, visitor);
  }

  std::size_t dims_ = 0;
  std::size_t stride_ = 0;                 // words per inner record
  core::ReallocBuffer<std::uint32_t> inner_;       // per inner node, see record()
  core::ReallocBuffer<std::uint32_t> leaf_begin_;  // per leaf, then the slot count
  std::vector<float> root_box_;            // lo[dims], hi[dims]; empty: no rows
  std::uint32_t root_ = 0;
  core::ReallocBuffer<double> points_;     // rows in slot order, in blocks
};

}  // namespace tooluse::learning
