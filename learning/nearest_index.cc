#include "learning/nearest_index.h"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <limits>

// Among equal distances nanoflann keeps the lower index; distinct points are
// numbered in first-seen order, so lower means older.
#define NANOFLANN_FIRST_MATCH
// nanoflann 1.4 copies a tree's root box before it is filled (an empty
// sub-tree of the dynamic adaptor); GCC warns inside the library's header.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <nanoflann.hpp>
#pragma GCC diagnostic pop

#include "learning/space.h"

namespace tooluse::learning {

namespace {

// The k best (squared distance, distinct index) pairs, compared exactly.
// nanoflann only offers a point whose distance is below worstDist() and
// prunes a branch whose lower bound exceeds it. That bound is accumulated in
// another order than the distance itself, so it may round above a point that
// ties the current worst; answering slightly more than the worst (relative
// 1e-10, far above rounding) keeps every tie reachable, and addPoint then
// decides by exact comparison.
class ExactResult {
 public:
  using DistanceType = double;
  using IndexType = std::uint32_t;
  ExactResult(const std::vector<double>& points, int dims, const double* query, std::size_t k)
      : points_(points), dims_(dims), query_(query), k_(k) {
    best_.reserve(k + 1);
  }

  double worstDist() const {
    if (best_.size() < k_) return std::numeric_limits<double>::max();
    return best_.back().squared_distance * (1 + 1e-10) + std::numeric_limits<double>::min();
  }
  bool full() const { return best_.size() >= k_; }

  // nanoflann's distance is recomputed in our own order, so that results do
  // not depend on which path found the point.
  bool addPoint(double /*nanoflann_distance*/, std::uint32_t index) {
    offer(index);
    return true;
  }

  void offer(std::uint32_t index) {
    const double d = squared_distance(
        std::span<const double>(query_, dims_),
        std::span<const double>(points_.data() + std::size_t(index) * dims_, dims_));
    Neighbour n{d, index};
    auto less = [](const Neighbour& a, const Neighbour& b) {
      return a.squared_distance < b.squared_distance ||
             (a.squared_distance == b.squared_distance && a.id < b.id);
    };
    if (best_.size() >= k_ && !less(n, best_.back())) return;
    // A point may be offered twice (tree and tail never overlap, but be safe).
    for (const auto& b : best_) {
      if (b.id == index) return;
    }
    auto at = std::upper_bound(best_.begin(), best_.end(), n, less);
    best_.insert(at, n);
    if (best_.size() > k_) best_.pop_back();
  }

  const std::vector<Neighbour>& best() const { return best_; }

 private:
  const std::vector<double>& points_;
  int dims_;
  const double* query_;
  std::size_t k_;
  std::vector<Neighbour> best_;
};

// nanoflann's view of the distinct points: the first `count` of them.
struct Cloud {
  const std::vector<double>* points = nullptr;
  int dims = 0;
  std::size_t count = 0;
  std::size_t kdtree_get_point_count() const { return count; }
  double kdtree_get_pt(std::size_t i, std::size_t d) const {
    return (*points)[i * std::size_t(dims) + d];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

std::uint64_t hash_point(std::span<const double> p) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the bytes
  for (double v : p) {
    if (v == 0) v = 0;  // -0.0 and 0.0 are the same point
    unsigned char bytes[sizeof(double)];
    std::memcpy(bytes, &v, sizeof v);
    for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
  }
  return h;
}

}  // namespace

class NearestIndex::Backend {
 public:
  virtual ~Backend() = default;
  // The distinct points now number `n` (one more than before).
  virtual void grew(std::size_t n) = 0;
  virtual void search(const double* query, ExactResult& result) const = 0;
};

namespace {

// 2-D: nanoflann's dynamic adaptor (log-structured trees), measured best.
class DynamicBackend final : public NearestIndex::Backend {
 public:
  using Tree = nanoflann::KDTreeSingleIndexDynamicAdaptor<
      nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 2, std::uint32_t>;

  DynamicBackend(const std::vector<double>& points, int dims) {
    cloud_.points = &points;
    cloud_.dims = dims;
    tree_ = std::make_unique<Tree>(dims, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  }
  void grew(std::size_t n) override {
    cloud_.count = n;
    tree_->addPoints(static_cast<std::uint32_t>(n - 1), static_cast<std::uint32_t>(n - 1));
  }
  void search(const double* query, ExactResult& result) const override {
    tree_->findNeighbors(result, query, nanoflann::SearchParams());
  }

 private:
  Cloud cloud_;
  std::unique_ptr<Tree> tree_;
};

// Higher dimensions: a static tree over the first `built_` points, rebuilt
// when the scanned tail grows past a threshold; the tail is scanned.
template <int Dim>
class StaticBackend final : public NearestIndex::Backend {
 public:
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<
      nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, Dim, std::uint32_t>;

  StaticBackend(const std::vector<double>& points, int dims) {
    cloud_.points = &points;
    cloud_.dims = dims;
  }
  void grew(std::size_t n) override {
    n_ = n;
    // Geometric at first, then every 4096 points (DESIGN §4): the tail scan
    // stays short and rebuilding costs O(n log n) per 4096 insertions.
    const std::size_t threshold = std::clamp<std::size_t>(built_ / 2, 64, 4096);
    if (n - built_ < threshold) return;
    cloud_.count = n;
    tree_ = std::make_unique<Tree>(cloud_.dims, cloud_,
                                   nanoflann::KDTreeSingleIndexAdaptorParams(10));
    built_ = n;
  }
  void search(const double* query, ExactResult& result) const override {
    if (tree_) tree_->findNeighbors(result, query, nanoflann::SearchParams());
    for (std::size_t i = built_; i < n_; ++i) result.offer(static_cast<std::uint32_t>(i));
  }

 private:
  Cloud cloud_;
  std::unique_ptr<Tree> tree_;
  std::size_t built_ = 0;
  std::size_t n_ = 0;
};

std::unique_ptr<NearestIndex::Backend> make_backend(const std::vector<double>& points, int dims) {
  // Fixed dimensions let the compiler unroll the distance loops.
  switch (dims) {
    case 2: return std::make_unique<DynamicBackend>(points, dims);
    case 6: return std::make_unique<StaticBackend<6>>(points, dims);
    case 9: return std::make_unique<StaticBackend<9>>(points, dims);
    case 12: return std::make_unique<StaticBackend<12>>(points, dims);
    case 25: return std::make_unique<StaticBackend<25>>(points, dims);
    default: return std::make_unique<StaticBackend<-1>>(points, dims);
  }
}

}  // namespace

NearestIndex::NearestIndex(int dims, bool deduplicate)
    : dims_(dims), deduplicate_(deduplicate), points_(std::make_unique<std::vector<double>>()) {
  assert(dims > 0);
}
NearestIndex::~NearestIndex() = default;
NearestIndex::NearestIndex(NearestIndex&&) noexcept = default;
NearestIndex& NearestIndex::operator=(NearestIndex&&) noexcept = default;

std::uint32_t NearestIndex::add(std::span<const double> point) {
  assert(static_cast<int>(point.size()) == dims_);
  const std::uint32_t id = count_++;
  if (deduplicate_) {
    const std::uint64_t h = hash_point(point);
    auto [lo, hi] = by_hash_.equal_range(h);
    for (auto it = lo; it != hi; ++it) {
      const double* p = points_->data() + std::size_t(it->second) * dims_;
      if (std::equal(point.begin(), point.end(), p)) return id;  // a copy: never reachable
    }
    by_hash_.emplace(h, static_cast<std::uint32_t>(first_id_.size()));
  }
  // The backend holds a reference to *points_, which may reallocate here: it
  // reads through the vector, never through a cached data pointer.
  points_->insert(points_->end(), point.begin(), point.end());
  first_id_.push_back(id);
  if (!backend_) backend_ = make_backend(*points_, dims_);
  backend_->grew(first_id_.size());
  return id;
}

Neighbour NearestIndex::nearest(std::span<const double> query) const {
  assert(count_ > 0);
  ExactResult result(*points_, dims_, query.data(), 1);
  backend_->search(query.data(), result);
  Neighbour n = result.best().front();
  n.id = first_id_[n.id];
  return n;
}

void NearestIndex::knn(std::span<const double> query, int k, std::vector<Neighbour>& out) const {
  out.clear();
  if (count_ == 0 || k <= 0) return;
  ExactResult result(*points_, dims_, query.data(), static_cast<std::size_t>(k));
  backend_->search(query.data(), result);
  for (Neighbour n : result.best()) {
    n.id = first_id_[n.id];
    out.push_back(n);
  }
}

}  // namespace tooluse::learning
