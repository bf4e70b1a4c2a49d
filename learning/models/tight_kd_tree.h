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
// 8 to 32 made little difference.
//
// A search is bound by memory latency (the trees of a 300 000-iteration
// trial are far larger than the caches), so a node is one record: its row
// range, its children and its box, the box in single precision rounded
// outwards (lo down, hi up). A float box contains the exact box, so the
// distance to it is never larger than the distance to the exact box (the
// same differences, each no larger, squared and summed in the same order,
// and rounding is monotone): it prunes a node only when the exact box would
// have, the search offers every row the exact boxes would have offered (and
// maybe a few more), and the caller decides on exact distances. Results are
// unchanged; half the bytes are read per node.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace tooluse::learning {

class TightKdTree {
 public:
  static constexpr std::size_t kLeafSize = 16;

  TightKdTree() = default;
  // Builds over the n = rows.size() / dims rows of `rows`, which it takes
  // and reorders into its own slot order, in place (no second copy of the
  // values at any time). order[s] is the position in `rows` of the row now
  // in slot s.
  TightKdTree(std::vector<double> rows, std::size_t dims, std::vector<std::uint32_t>& order);

  std::size_t size() const { return dims_ ? points_.size() / dims_ : 0; }
  // Slot s's values; the tree is their only copy.
  const double* row(std::size_t slot) const { return points_.data() + slot * dims_; }
  // Every row, in slot order, the tree left empty (merging trees moves their
  // values rather than copying them).
  std::vector<double> take_rows() && {
    records_.clear();
    return std::move(points_);
  }

  // Calls visitor.offer(slot, coords) for every slot whose squared distance
  // to `query` (summed in dim order over the tree's dims) is below
  // visitor.limit(), and maybe for others; `coords` are the slot's values.
  // limit() may shrink as rows are offered; it is re-read.
  template <class Visitor>
  void search(const double* query, Visitor& visitor) const {
    if (records_.empty()) return;
    const double limit = visitor.limit();
    if (box_distance(0, query, limit) < limit) visit(0, query, visitor);
  }

 private:
  // A node's record, kRecordHeader words then lo[dims], hi[dims] as float bits.
  static constexpr std::size_t kRecordHeader = 4;  // begin, end, left (0: a leaf), unused
  const std::uint32_t* record(std::uint32_t node) const {
    return records_.data() + std::size_t(node) * stride_;
  }

  // Fills node `node` with slots [begin, end) of `order` and its subtree;
  // its exact box goes to boxes[node].
  void build(std::uint32_t node, std::uint32_t begin, std::uint32_t end,
             std::vector<std::uint32_t>& order, const double* coords, std::vector<double>& boxes,
             std::vector<std::uint32_t>& links);

  // The squared distance from q to the node's box, or a partial sum of it
  // that already reaches `limit` (the terms are non-negative: the full sum
  // would too, and the node is pruned either way).
  double box_distance(std::uint32_t node, const double* q, double limit) const {
    const std::uint32_t* lo = record(node) + kRecordHeader;
    const std::uint32_t* hi = lo + dims_;
    double s = 0;
    for (std::size_t d = 0; d < dims_; ++d) {
      const double l = std::bit_cast<float>(lo[d]);
      const double h = std::bit_cast<float>(hi[d]);
      const double out = q[d] < l ? l - q[d] : (q[d] > h ? q[d] - h : 0.0);
      s += out * out;
      if (s >= limit) return s;
    }
    return s;
  }

  template <class Visitor>
  void visit(std::uint32_t node, const double* q, Visitor& visitor) const {
    const std::uint32_t* r = record(node);
    const std::uint32_t left = r[2];
    if (left == 0) {
      double limit = visitor.limit();
      for (std::uint32_t i = r[0]; i < r[1]; ++i) {
        const double* p = points_.data() + std::size_t(i) * dims_;
        double s = 0;
        for (std::size_t d = 0; d < dims_; ++d) {
          const double diff = q[d] - p[d];
          s += diff * diff;
        }
        if (s < limit) {
          visitor.offer(i, p);
          limit = visitor.limit();
        }
      }
      return;
    }
    // The nearer box first: it lowers the limit that prunes the other.
    const double limit = visitor.limit();
    const double a = box_distance(left, q, limit);
    const double b = box_distance(left + 1, q, limit);
    const bool left_first = a <= b;
    const std::uint32_t first = left_first ? left : left + 1;
    const std::uint32_t second = left_first ? left + 1 : left;
    if ((left_first ? a : b) < limit) visit(first, q, visitor);
    if ((left_first ? b : a) < visitor.limit()) visit(second, q, visitor);
  }

  std::size_t dims_ = 0;
  std::size_t stride_ = 0;               // words per record
  std::vector<std::uint32_t> records_;   // per node, see record()
  std::vector<double> points_;           // rows in slot order
};

}  // namespace tooluse::learning
