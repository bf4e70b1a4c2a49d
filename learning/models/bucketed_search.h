#pragma once
// Exact k-nearest search over a growing array of points that uses the
// structure of the sensory spaces (docs/architecture.md §4): some dims take a few exact
// values (the gripper's -1/+1, box ids, rest positions, values clipped to a
// bound). Each point goes to the bucket of its key, which says for each dim
// which of these frequent values it has, or that it varies there. Inside a
// bucket the keyed dims are constant, so they add the same amount to the
// distance of every member. Buckets are visited in order of a lower bound
// (that amount plus the distance to the bucket's bounding box in its varying
// dims) and skipped once the bound exceeds the k-th distance found. Inside a
// bucket, k-d trees with tight node boxes over the varying dims only
// (learning/models/tight_kd_tree.h), a few of them merged as the bucket grows, plus
// a scan of the newest members, propose candidates.
//
// The frequent values are learned from the data and re-examined whenever it
// doubles; data without such values make a single bucket, a plain k-d tree.
// Every candidate's distance is recomputed over all dims in dimension order
// (learning/models/space.h) and compared exactly, so the result is the brute-force
// one, ties included: equal distances are ordered by point index.
//
// The search is the points' only store: a bucket keeps its keyed values
// once and each member's varying values once, in its trees and tail, and
// point() puts a point together again, bit for bit. (Keeping the points in
// a flat array as well, as before 2026-12-15, cost dims x 8 bytes a point:
// 60 MB of H0-GB's 25-D outcomes at 300 000 iterations.)
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/realloc_buffer.h"

namespace tooluse::learning {

struct Neighbour {
  double squared_distance = 0;
  std::uint32_t id = 0;  // insertion number, from 0
};

// The order of knn()'s answer: by squared distance, then id, a NaN
// distance after every number.
bool nearer(const Neighbour& a, const Neighbour& b);

class BucketedSearch {
 public:
  explicit BucketedSearch(int dims);
  ~BucketedSearch();
  BucketedSearch(const BucketedSearch&) = delete;
  BucketedSearch& operator=(const BucketedSearch&) = delete;

  // Stores point number size() (`dims` values).
  void add(const double* point);
  std::size_t size() const { return count_; }
  // Point `index`'s values, exactly as added, into out[0, dims).
  void point(std::uint32_t index, double* out) const;
  // The k nearest points, as (squared distance, point index) ordered by
  // distance then index; fewer if fewer points. A point whose squared
  // distance is NaN (a NaN coordinate, inf - inf) comes after every other.
  // So there are always min(k, size()) of them, also when the squares
  // overflow (a query or points beyond about 1e154).
  void knn(const double* query, std::size_t k, std::vector<Neighbour>& out) const;

  // What the data taught the index, for tests and benchmarks.
  struct Stats {
    std::size_t buckets = 0;
    std::size_t keyed_values = 0;    // frequent values over all dims
    std::size_t largest_bucket = 0;  // members
    int fewest_varying_dims = 0;     // among buckets of more than one member
  };
  Stats stats() const;

  // Sizes at which the frequent values are re-examined: first at
  // kFirstExamination points, then each time the count doubles.
  static constexpr std::size_t kFirstExamination = 128;
  // A value is frequent when it holds at least 1/kFrequentShare of a
  // sample of at most kSample points (a continuous dim never repeats that
  // often); at most kMaxValues per dim.
  static constexpr std::size_t kSample = 4096;
  static constexpr std::size_t kFrequentShare = 64;
  static constexpr std::size_t kMaxValues = 16;
  // Every query bounds every bucket, so their number is capped: when the
  // sample has more keys than this (many dims with frequent values, such as
  // clipped motor dims), the dims that key the fewest points stop being
  // keyed until it fits.
  static constexpr std::size_t kMaxBuckets = 256;

 private:
  struct Bucket;  // bucketed_search.cc

  // Where a point is: its bucket and its position among the bucket's members.
  struct Place {
    std::uint32_t bucket = 0;
    std::uint32_t position = 0;
  };

  // Re-learns the frequent values from a sample; when they changed, places
  // every point anew and returns true.
  bool examine();
  Bucket& place(std::uint32_t index, const double* p);
  // knn()'s answer when the search found fewer than k: by brute force.
  void complete_by_scan(const double* query, std::size_t k, std::vector<Neighbour>& out) const;
  std::string key_of(const double* p) const;

  int dims_;
  std::size_t count_ = 0;
  std::size_t next_examination_ = kFirstExamination;
  // values_[j]: the frequent values of dim j; a point's key holds, per dim,
  // the position of its value in this list, or kVaries.
  std::vector<std::vector<double>> values_;
  std::vector<std::unique_ptr<Bucket>> buckets_;  // Bucket is complete only in the .cc
  core::ReallocBuffer<Place> places_;             // per point
  std::unordered_map<std::string, std::uint32_t> bucket_of_key_;
  // Every bucket's bounding box over all dims (a keyed dim's lo = hi = its
  // value), dim-major: box_lo_[j * box_stride_ + b]. A query bounds every
  // bucket, dim by dim, across all buckets at once (vector instructions,
  // no gather through the buckets' dim lists).
  std::vector<double> box_lo_, box_hi_;
  std::size_t box_stride_ = 0;
  void widen_boxes();                          // room for one more bucket
  void set_box(std::uint32_t b, const double* p, bool first);  // p joins bucket b
  // Per-query room, kept to save allocations (an index serves one query at a time).
  mutable std::vector<double> bound_;
  mutable std::vector<std::pair<double, std::uint32_t>> order_;
  mutable std::vector<double> scratch_;
};

}  // namespace tooluse::learning
