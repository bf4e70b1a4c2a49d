#include "learning/models/nearest_index.h"

#include <algorithm>
#include <cassert>
#include <cstring>

namespace tooluse::learning {

namespace {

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

NearestIndex::NearestIndex(int dims, bool deduplicate, bool keep_copies)
    : dims_(dims),
      deduplicate_(deduplicate),
      keep_copies_(deduplicate && keep_copies),
      points_(std::make_unique<std::vector<double>>()),
      search_(std::make_unique<BucketedSearch>(*points_, dims)) {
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
      if (std::equal(point.begin(), point.end(), p)) {  // a copy: reachable by a tie rule only
        if (keep_copies_) {
          std::vector<std::uint32_t>& ids = copies_[it->second];
          if (ids.empty()) ids.push_back(first_id_[it->second]);
          ids.push_back(id);
        }
        return id;
      }
    }
    by_hash_.emplace(h, static_cast<std::uint32_t>(first_id_.size()));
  }
  points_->insert(points_->end(), point.begin(), point.end());
  first_id_.push_back(id);
  search_->grew();
  return id;
}

Neighbour NearestIndex::nearest(std::span<const double> query) const {
  Neighbour n = nearest_distinct(query);
  n.id = first_id_[n.id];
  return n;
}

Neighbour NearestIndex::nearest_distinct(std::span<const double> query) const {
  assert(count_ > 0);
  std::vector<Neighbour> best;
  search_->knn(query.data(), 1, best);
  return best.front();
}

std::span<const std::uint32_t> NearestIndex::copies(std::uint32_t d) const {
  assert(d < first_id_.size());
  if (auto it = copies_.find(d); it != copies_.end()) return it->second;
  return {&first_id_[d], 1};
}

void NearestIndex::knn(std::span<const double> query, int k, std::vector<Neighbour>& out) const {
  out.clear();
  if (count_ == 0 || k <= 0) return;
  search_->knn(query.data(), static_cast<std::size_t>(k), out);
  for (Neighbour& n : out) n.id = first_id_[n.id];
}

}  // namespace tooluse::learning
