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
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tooluse::learning {

class TightKdTree {
 public:
  static constexpr std::size_t kLeafSize = 16;

  TightKdTree() = default;
  // Builds over rows [0, n) of `coords`, `dims` values per row (copied).
  TightKdTree(const double* coords, std::size_t n, std::size_t dims);

  std::size_t size() const { return rows_.size(); }
  // Writes the rows back in their original order: out[row * dims + d]. The
  // tree is their only copy, so that merging trees needs no other.
  void copy_rows(double* out) const;

  // Calls visitor.offer(row, squared_distance) for every row whose squared
  // distance to `query` is below visitor.limit(), and maybe for others.
  // limit() may shrink as rows are offered; it is re-read. The distances
  // passed are summed in dim order over the tree's dims.
  template <class Visitor>
  void search(const double* query, Visitor& visitor) const {
    if (nodes_.empty()) return;
    if (box_distance(0, query) < visitor.limit()) search(0, query, visitor);
  }

 private:
  struct Node {
    std::uint32_t begin = 0, end = 0;  // slots
    std::uint32_t left = 0;            // children: left and left + 1; 0 for a leaf
  };

  // Fills node `node` with slots [begin, end) of `order` and its subtree.
  void build(std::uint32_t node, std::uint32_t begin, std::uint32_t end,
             std::vector<std::uint32_t>& order, const double* coords);

  double* box_lo(std::uint32_t node) { return boxes_.data() + std::size_t(node) * 2 * dims_; }
  double* box_hi(std::uint32_t node) { return box_lo(node) + dims_; }

  double box_distance(std::uint32_t node, const double* q) const {
    const double* lo = boxes_.data() + std::size_t(node) * 2 * dims_;
    const double* hi = lo + dims_;
    double s = 0;
    for (std::size_t d = 0; d < dims_; ++d) {
      const double out = q[d] < lo[d] ? lo[d] - q[d] : (q[d] > hi[d] ? q[d] - hi[d] : 0.0);
      s += out * out;
    }
    return s;
  }

  template <class Visitor>
  void search(std::uint32_t node, const double* q, Visitor& visitor) const {
    const Node& n = nodes_[node];
    if (n.left == 0) {
      double limit = visitor.limit();
      for (std::uint32_t i = n.begin; i < n.end; ++i) {
        const double* p = points_.data() + std::size_t(i) * dims_;
        double s = 0;
        for (std::size_t d = 0; d < dims_; ++d) {
          const double diff = q[d] - p[d];
          s += diff * diff;
        }
        if (s < limit) {
          visitor.offer(rows_[i], s);
          limit = visitor.limit();
        }
      }
      return;
    }
    // The nearer box first: it lowers the limit that prunes the other.
    const double a = box_distance(n.left, q);
    const double b = box_distance(n.left + 1, q);
    const bool left_first = a <= b;
    const std::uint32_t first = left_first ? n.left : n.left + 1;
    const std::uint32_t second = left_first ? n.left + 1 : n.left;
    if ((left_first ? a : b) < visitor.limit()) search(first, q, visitor);
    if ((left_first ? b : a) < visitor.limit()) search(second, q, visitor);
  }

  std::size_t dims_ = 0;
  std::vector<Node> nodes_;
  std::vector<double> boxes_;        // per node: lo[dims], hi[dims]
  std::vector<double> points_;       // rows in slot order
  std::vector<std::uint32_t> rows_;  // slot -> row given to the constructor
};

}  // namespace tooluse::learning
