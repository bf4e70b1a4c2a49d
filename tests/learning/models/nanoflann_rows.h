#pragma once
// nanoflann 1.4's exact k-d tree over points stored as flat rows, the
// yardstick that NearestIndex is checked against
// (tests/learning/models/nearest_index_nanoflann_test.cc) and timed against
// (bench/nanoflann_bench.cc). Test and benchmark support only: the library
// does not use nanoflann (README, "Layout").
//
// The metric is L2_Simple_Adaptor: it sums (query - point)^2 in dimension
// order from 0, as learning/models/space.h does, so the distances it reports
// are bit for bit ours. L2_Adaptor, the metric nanoflann's examples use,
// adds four dims' squares together before adding them to the sum: other
// roundings, so distances that differ in the last bit or two (measured:
// up to 4e-16 relative in 12 and 25 dims), which an exact comparison must
// not be given.
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <nanoflann.hpp>

namespace tooluse::learning {

class NanoflannRows {
 public:
  // `rows`: count x dims values, row-major. Builds the tree at once (a
  // static index: the comparison is of searches, not of growth).
  NanoflannRows(std::vector<double> rows, int dims, std::size_t leaf_size = 10)
      : source_{std::move(rows), static_cast<std::size_t>(dims)},
        tree_(static_cast<std::size_t>(dims), source_,
              nanoflann::KDTreeSingleIndexAdaptorParams(leaf_size)) {}

  std::size_t size() const { return source_.kdtree_get_point_count(); }

  // The k nearest rows' indices and squared distances, by distance (ties in
  // nanoflann's own order); fewer if fewer rows. Returns how many.
  std::size_t knn(std::span<const double> query, std::size_t k, std::vector<std::uint32_t>& ids,
                  std::vector<double>& squared_distances) const {
    ids.resize(k);
    squared_distances.resize(k);
    const std::size_t found =
        tree_.knnSearch(query.data(), k, ids.data(), squared_distances.data());
    ids.resize(found);
    squared_distances.resize(found);
    return found;
  }

 private:
  // nanoflann's dataset interface over the rows.
  struct Source {
    std::vector<double> rows;
    std::size_t dims;
    std::size_t kdtree_get_point_count() const { return rows.size() / dims; }
    double kdtree_get_pt(std::uint32_t row, std::size_t d) const { return rows[row * dims + d]; }
    // No precomputed box: nanoflann computes it from the rows.
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Source>,
                                                   Source, -1, std::uint32_t>;

  Source source_;  // before tree_, which reads it while it is built
  Tree tree_;
};

}  // namespace tooluse::learning
