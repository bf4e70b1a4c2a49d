#include "learning/models/nearest_index.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <optional>

namespace tooluse::learning {

namespace {

std::uint64_t hash_point(std::span<const double> p) {
  // A value at a time (every query of a deduplicated index is hashed, so
  // this is on the search's path): multiply, fold the high half into the
  // low one (the table uses the low 32 bits), and a finaliser
  // (MurmurHash3's fmix64).
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (double v : p) {
    if (v == 0) v = 0;  // -0.0 and 0.0 are the same point
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof v);
    h = (h ^ bits) * 0xff51afd7ed558ccdull;
    h ^= h >> 32;
  }
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return h;
}

}  // namespace

NearestIndex::NearestIndex(int dims, bool deduplicate, bool keep_copies)
    : dims_(dims),
      deduplicate_(deduplicate),
      keep_copies_(deduplicate && keep_copies),
      search_(std::make_unique<BucketedSearch>(dims)),
      stored_(static_cast<std::size_t>(dims)) {
  assert(dims > 0);
}
NearestIndex::~NearestIndex() = default;
NearestIndex::NearestIndex(NearestIndex&&) noexcept = default;
NearestIndex& NearestIndex::operator=(NearestIndex&&) noexcept = default;

std::optional<std::uint32_t> NearestIndex::probe(std::span<const double> point, std::uint32_t h,
                                                 std::size_t& at) const {
  const std::size_t mask = slots_.size() - 1;
  for (at = h & mask; slots_[at] != 0; at = (at + 1) & mask) {
    if (slots_[at] >> 32 != h) continue;
    const auto d = static_cast<std::uint32_t>(slots_[at] & 0xffffffffu) - 1;
    search_->point(d, stored_.data());
    // Equal values (0.0 and -0.0 alike) are one point; at most one stored
    // point equals this one, since equal points are stored once.
    if (std::equal(point.begin(), point.end(), stored_.begin())) return d;
  }
  return std::nullopt;
}

std::uint32_t NearestIndex::add(std::span<const double> point) {
  assert(static_cast<int>(point.size()) == dims_);
  const std::uint32_t id = count_++;
  if (deduplicate_) {
    if (2 * (first_id_.size() + 1) > slots_.size()) grow_slots();
    const auto h = static_cast<std::uint32_t>(hash_point(point));
    std::size_t at = 0;
    if (const auto d = probe(point, h, at)) {  // a copy: reachable by a tie rule only
      distinct_of_.push_back(*d);
      if (keep_copies_) {
        std::vector<std::uint32_t>& ids = copies_[*d];
        if (ids.empty()) ids.push_back(first_id_[*d]);
        ids.push_back(id);
      }
      return id;
    }
    const auto d = static_cast<std::uint32_t>(first_id_.size());
    slots_[at] = std::uint64_t(h) << 32 | (std::uint64_t(d) + 1);
    distinct_of_.push_back(d);
  }
  // Two different values of magnitude at least 2^-480 (or one of them 0)
  // differ by at least 2^-532, whose square, 2^-1064, is no underflow to
  // 0; smaller values, infinities and NaN end the hash's answers.
  for (std::size_t j = 0; deduplicate_ && hash_answers_ && j < point.size(); ++j) {
    const double v = point[j];
    if (!std::isfinite(v) || (v != 0 && std::abs(v) < 0x1p-480)) hash_answers_ = false;
  }
  first_id_.push_back(id);
  search_->add(point.data());
  return id;
}

Neighbour NearestIndex::nearest(std::span<const double> query) const {
  Neighbour n = nearest_distinct(query);
  n.id = first_id_[n.id];
  return n;
}

Neighbour NearestIndex::nearest_distinct(std::span<const double> query,
                                         bool may_be_stored) const {
  assert(count_ > 0 && static_cast<int>(query.size()) == dims_);
  // A query equal to a stored point has it as its nearest: at distance 0
  // (every term (q - p)^2 is exactly 0) and alone there, since the points
  // equal to it are that one distinct point, as long as no other point's
  // squared differences can underflow to 0 (hash_answers_). So the
  // brute-force answer is found in the hash, without a search. In a
  // hierarchy this is the rule, not the exception: a module below the
  // babbling one is asked for a point its producer stored, which it stored
  // too (H1's mod1 is given hand values that mod2 and mod5 learnt, mod1
  // having learnt every one).
  if (may_be_stored && deduplicate_ && hash_answers_) {
    std::size_t at = 0;
    if (const auto d = probe(query, static_cast<std::uint32_t>(hash_point(query)), at)) {
      return {0.0, *d};
    }
  }
  search_->knn(query.data(), 1, best_);
  return best_.front();
}

std::span<const std::uint32_t> NearestIndex::copies(std::uint32_t d) const {
  assert(d < first_id_.size());
  if (auto it = copies_.find(d); it != copies_.end()) return it->second;
  return {&first_id_[d], 1};
}

void NearestIndex::grow_slots() {
  std::vector<std::uint64_t> old(std::max<std::size_t>(64, 2 * slots_.size()), 0);
  old.swap(slots_);
  const std::size_t mask = slots_.size() - 1;
  for (std::uint64_t s : old) {
    if (s == 0) continue;
    std::size_t at = (s >> 32) & mask;
    while (slots_[at] != 0) at = (at + 1) & mask;
    slots_[at] = s;
  }
}

std::vector<double> NearestIndex::point(std::uint32_t id) const {
  assert(id < count_);
  const std::uint32_t d = deduplicate_ ? distinct_of_[id] : id;
  std::vector<double> p(static_cast<std::size_t>(dims_));
  search_->point(d, p.data());
  return p;
}

void NearestIndex::distinct_point(std::uint32_t d, double* out) const {
  assert(d < first_id_.size());
  search_->point(d, out);
}

void NearestIndex::knn(std::span<const double> query, int k, std::vector<Neighbour>& out) const {
  out.clear();
  if (count_ == 0 || k <= 0) return;
  search_->knn(query.data(), static_cast<std::size_t>(k), out);
  for (Neighbour& n : out) n.id = first_id_[n.id];
}

}  // namespace tooluse::learning
