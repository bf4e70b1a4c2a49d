#pragma once
// Exact nearest-neighbour search over a growing set of points (docs/model.md §4.2).
// Results equal a brute-force scan of the points in insertion order, ties
// included: of equally near points the oldest wins. The search itself is a
// BucketedSearch (learning/models/bucketed_search.h), which splits the points along
// the dims that take a few exact values (docs/architecture.md §4) and falls back to a
// plain k-d tree when the data have no such dims.
//
// With `deduplicate`, each distinct point is indexed once under the id of
// its first insertion: later copies can never win a tie, and thousands of
// identical points (the sphere at rest) make k-d trees slower than a scan.
// Without it (goal stores), every insertion counts, so k-NN sees copies.
// With `keep_copies` as well, the index remembers the id of every copy of
// each distinct point, for a tie rule that spreads over them (docs/model.md §4.2).
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/realloc_buffer.h"
#include "learning/models/bucketed_search.h"

namespace tooluse::learning {

class NearestIndex {
 public:
  NearestIndex(int dims, bool deduplicate, bool keep_copies = false);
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
  // The nearest distinct point: its index among the distinct points (in
  // first-seen order) and its squared distance. Requires size() > 0.
  // `may_be_stored`: whether the query may be one of the points, so that
  // the hash is worth a look first; false for a goal drawn at random (a
  // wasted cache miss a query otherwise). The answer is the same either way.
  Neighbour nearest_distinct(std::span<const double> query, bool may_be_stored = true) const;
  // deduplicate: the distinct point that insertion `id` is a copy of (its
  // own index if it was the first).
  std::uint32_t distinct_of(std::uint32_t id) const { return distinct_of_[id]; }
  // Whether nearest_distinct() answers a query equal to a stored point from
  // the hash: then that point is its answer, at distance 0 (below).
  bool hash_answers() const { return deduplicate_ && hash_answers_; }
  // The ids of every copy of distinct point `d`, ascending. Without
  // keep_copies, only the first.
  std::span<const std::uint32_t> copies(std::uint32_t d) const;
  // The point added as `id` (for a copy, the value of its first insertion,
  // which equals it), put together from the search's store.
  std::vector<double> point(std::uint32_t id) const;
  // Distinct point d's values, bit for bit as first added, into out[0, dims).
  void distinct_point(std::uint32_t d, double* out) const;
  // The k nearest, ordered by (distance, id); fewer if fewer are indexed.
  // With deduplication a distinct point appears once, under its first id.
  void knn(std::span<const double> query, int k, std::vector<Neighbour>& out) const;

  // How the search split the points (tests, benchmarks).
  BucketedSearch::Stats stats() const { return search_->stats(); }

 private:
  int dims_;
  bool deduplicate_;
  bool keep_copies_;
  std::uint32_t count_ = 0;
  // The distinct points, in first-seen order, are stored by the search only.
  // Per point, so grown without copies (core/realloc_buffer.h).
  core::ReallocBuffer<std::uint32_t> first_id_;     // insertion id of each distinct point
  core::ReallocBuffer<std::uint32_t> distinct_of_;  // deduplicate: insertion id -> distinct index
  // deduplicate: the distinct points by hash, open addressing, linear
  // probing; a slot holds (32 bits of the hash) << 32 | (distinct index + 1),
  // 0 when empty; at most half full.
  std::vector<std::uint64_t> slots_;
  void grow_slots();
  // deduplicate: the distinct point equal to `point` (hash h), if any; else
  // `at` is the empty slot where it would go.
  std::optional<std::uint32_t> probe(std::span<const double> point, std::uint32_t h,
                                     std::size_t& at) const;
  // keep_copies: distinct index -> ids of all its copies, for the points
  // seen more than once (most are seen once: no entry, no allocation).
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> copies_;
  // Whether a query equal to a stored point may be answered from the hash:
  // while every stored value is finite and 0 or of magnitude >= 2^-480, no
  // other point is at a computed distance 0 from it (nearest_distinct()).
  bool hash_answers_ = true;
  std::unique_ptr<BucketedSearch> search_;
  mutable std::vector<Neighbour> best_;  // nearest_distinct()'s room
  mutable std::vector<double> stored_;   // probe()'s room for a stored point
};

}  // namespace tooluse::learning
