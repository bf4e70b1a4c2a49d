#pragma once
// Exact nearest-neighbour search over a growing set of points (SPEC §4.2),
// through nanoflann 1.4 (DESIGN §4): the dynamic adaptor in 2-D; in higher
// dimensions a static k-d tree rebuilt in batches plus a scan of the points
// added since. Results equal a brute-force scan of the points in insertion
// order, ties included: of equally near points the oldest wins.
//
// With `deduplicate`, each distinct point is indexed once under the id of
// its first insertion: later copies can never win a tie, and thousands of
// identical points (the sphere at rest) make k-d trees slower than a scan.
// Without it (goal stores), every insertion counts, so k-NN sees copies.
#include <cstdint>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

namespace tooluse::learning {

struct Neighbour {
  double squared_distance = 0;
  std::uint32_t id = 0;  // insertion number, from 0
};

class NearestIndex {
 public:
  NearestIndex(int dims, bool deduplicate);
  ~NearestIndex();
  NearestIndex(NearestIndex&&) noexcept;
  NearestIndex& operator=(NearestIndex&&) noexcept;

  // Adds a point; returns its id (the number of points added before it).
  std::uint32_t add(std::span<const double> point);
  std::size_t size() const { return count_; }
  std::size_t distinct() const { return first_id_.size(); }
  int dims() const { return dims_; }

  // The nearest point (oldest among ties). Requires size() > 0.
  Neighbour nearest(std::span<const double> query) const;
  // The k nearest, ordered by (distance, id); fewer if fewer are indexed.
  // With deduplication a distinct point appears once, under its first id.
  void knn(std::span<const double> query, int k, std::vector<Neighbour>& out) const;

  class Backend;  // the nanoflann side (nearest_index.cc)

 private:
  int dims_;
  bool deduplicate_;
  std::uint32_t count_ = 0;
  // The distinct points, flat, in first-seen order. Behind a pointer so that
  // the backend's reference survives moving the index.
  std::unique_ptr<std::vector<double>> points_;
  std::vector<std::uint32_t> first_id_;  // insertion id of each distinct point
  std::unordered_multimap<std::uint64_t, std::uint32_t> by_hash_;  // hash -> distinct index
  std::unique_ptr<Backend> backend_;
};

}  // namespace tooluse::learning
