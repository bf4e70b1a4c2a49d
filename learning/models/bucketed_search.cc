#include "learning/models/bucketed_search.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <limits>
#include <span>

#include "learning/models/box_distance.h"
#include "learning/models/row_distances.h"
#include "learning/models/space.h"
#include "learning/models/tight_kd_tree.h"

namespace tooluse::learning {

bool nearer(const Neighbour& a, const Neighbour& b) {
  const bool a_nan = std::isnan(a.squared_distance), b_nan = std::isnan(b.squared_distance);
  if (a_nan != b_nan) return b_nan;
  if (!a_nan && a.squared_distance != b.squared_distance) {
    return a.squared_distance < b.squared_distance;
  }
  return a.id < b.id;
}

namespace {

// A key byte: 0 for a dim that varies, 1 + the value's position otherwise.
constexpr char kVaries = 0;

// The newest members of a bucket, scanned, before they become a tree.
constexpr std::size_t kTail = 256;
constexpr std::size_t kMergeFactor = 8;

// The k best (squared distance, point index) pairs, compared exactly:
// whatever proposed a point, its distance is recomputed over all dims in
// dim order (Bucket::exact_distance), so that results do not depend on the
// path taken.
class Collector {
 public:
  Collector(std::vector<Neighbour>& best, std::size_t k) : best_(best), k_(k) { best_.clear(); }

  bool full() const { return best_.size() >= k_; }

  // The largest squared distance that may still enter. The trees' box
  // bounds and the partial distances of trees and tail scan leave out the
  // constant dims, which are subtracted from this bound instead, so they
  // may round a few ulps away from the exact distance of a point that ties
  // the current worst; a relative margin of 1e-10 (rounding is ~1e-15 here) keeps every
  // tie reachable, and offer() then decides exactly. The margin is relative
  // to the full distance, so it stays valid after the constant part of a
  // bucket is subtracted.
  double bound() const {
    if (!full()) return std::numeric_limits<double>::max();
    const double worst = best_.back().squared_distance;
    return worst + worst * 1e-10 + std::numeric_limits<double>::min();
  }

  // `d`: the point's exact squared distance (squared_distance() of the
  // query and the point).
  void offer(std::uint32_t index, double d) {
    // A NaN distance is after every number (BucketedSearch::knn): never
    // admitted here, where it would compare with nothing; knn appends such
    // points last when it is short of k.
    if (std::isnan(d)) return;
    const Neighbour n{d, index};
    if (full() && !nearer(n, best_.back())) return;
    // Buckets are disjoint and tree and tail never overlap: each point is
    // offered at most once per query, so no duplicate check is needed.
    best_.insert(std::upper_bound(best_.begin(), best_.end(), n, nearer), n);
    if (best_.size() > k_) best_.pop_back();
  }

 private:
  std::vector<Neighbour>& best_;
  std::size_t k_;
};

// A hash table slot of count_frequent(): a value's bits and how often it
// occurs. The bits of a NaN mark an empty slot (NaNs are never counted).
struct ValueCount {
  std::uint64_t bits;
  std::uint32_t count;
};
constexpr std::uint64_t kEmptySlot = 0x7ff8'0000'0000'0001ull;

// Puts in `frequent` (cleared) each value of `column` that occurs at least
// `min_count` times, with its count, in no particular order. The column
// holds no NaN and no -0.0, so equal values are equal bits. Counted in an
// open-addressing table at most half full, where sorting the column, as
// before 2026-12-22, cost 5 % of a 20 000-iteration trial (every index
// examines 4 096 values per dim at each doubling); the same pairs.
void count_frequent(const std::vector<double>& column, std::size_t min_count,
                    std::vector<ValueCount>& table,
                    std::vector<std::pair<std::size_t, double>>& frequent) {
  frequent.clear();
  if (column.size() < min_count) return;
  const std::size_t size = std::bit_ceil(2 * column.size());
  const int shift = 64 - std::countr_zero(size);
  table.assign(size, ValueCount{kEmptySlot, 0});
  for (const double v : column) {
    const auto bits = std::bit_cast<std::uint64_t>(v);
    // Fibonacci hashing: the top bits of the product mix every bit of the value.
    std::size_t at = static_cast<std::size_t>((bits * 0x9e37'79b9'7f4a'7c15ull) >> shift);
    while (table[at].bits != bits && table[at].bits != kEmptySlot) at = (at + 1) & (size - 1);
    table[at].bits = bits;
    ++table[at].count;
  }
  for (const ValueCount& slot : table) {
    if (slot.bits != kEmptySlot && slot.count >= min_count) {
      frequent.emplace_back(slot.count, std::bit_cast<double>(slot.bits));
    }
  }
}

}  // namespace

struct BucketedSearch::Bucket {
  std::vector<int> varying;            // the dims that vary in this bucket
  std::vector<int> keyed;              // the dims at a frequent value ...
  std::vector<double> keyed_values;    // ... and that value
  // A member's point is `pattern` with its varying values put in: every
  // keyed dim holds its value, bit for bit (key_of() keys -0.0 apart from
  // 0.0), so point() gives back what was added.
  std::vector<double> pattern;
  // Point indices by position. Positions are oldest first by run; inside a
  // run they follow its tree's slots, and a tree's slot s is the member at
  // position start + s; the tail's are in the order of placement (insertion,
  // or examine()'s re-placement). Without varying dims (no trees) they are
  // ascending (examine() sorts them back). Only that case's search depends
  // on the order.
  core::ReallocBuffer<std::uint32_t> members;
  // (Its bounding box is the search's, BucketedSearch::box_lo_.)
  // Trees over consecutive runs of members, oldest and largest first, each
  // more than kMergeFactor times the size of the next. They cover the first
  // `built` members; the varying dims of the others (fewer than kTail) are
  // in `tail`, in blocks as the trees' rows are (learning/models/row_distances.h),
  // scanned.
  struct Run {
    std::size_t start = 0;
    TightKdTree tree;
  };
  std::vector<Run> runs;
  std::size_t built = 0;
  core::ReallocBuffer<double> tail;

  // Appends a member; returns its position.
  std::uint32_t add(std::uint32_t index, const double* p) {
    const std::size_t nv = varying.size(), t = members.size() - built;
    members.push_back(index);
    if (nv > 0) {
      if (t % kBlockRows == 0) tail.resize(tail.size() + kBlockRows * nv, 0.0);
      double* v = tail.data() + block_offset(t, nv);
      for (std::size_t d = 0; d < nv; ++d) v[d * kBlockRows] = p[varying[d]];
    }
    return static_cast<std::uint32_t>(members.size() - 1);
  }

  // The member at `position`, all dims, into out[0, pattern.size()).
  void put(std::size_t position, double* out) const {
    std::copy(pattern.begin(), pattern.end(), out);
    if (varying.empty()) return;
    const double* v = values(position);
    for (std::size_t d = 0; d < varying.size(); ++d) out[varying[d]] = v[d * kBlockRows];
  }

  // Where the varying values of the member at `position` start (stride
  // kBlockRows).
  const double* values(std::size_t position) const {
    const std::size_t nv = varying.size();
    if (position >= built) return tail.data() + block_offset(position - built, nv);
    std::size_t r = runs.size() - 1;
    while (runs[r].start > position) --r;
    return runs[r].tree.row(position - runs[r].start);
  }

  // A full tail becomes a tree, merged with the newest runs while they are
  // not much larger (a logarithmic method): the tail scan stays short, a
  // query searches about log(n / kTail) / log(kMergeFactor) trees, and each
  // member is rebuilt into a tree a few times per such level. Measured on
  // H0-GB's 300 000 25-D points (kTail 128-512, factor 2-16): factor 2
  // searched too many trees, 8 and 16 were equal, kTail barely mattered.
  // The merged trees' values are moved, not copied, into the new tree, and
  // `places` follows the members the new tree reorders.
  void grow_trees(core::ReallocBuffer<Place>& places) {
    if (varying.empty()) return;  // all members are the same point
    if (members.size() - built < kTail) return;
    std::size_t first = runs.size();  // the runs to merge: [first, end)
    std::size_t start = built;
    while (first > 0 && (members.size() - start) * kMergeFactor >= start - runs[first - 1].start) {
      start = runs[--first].start;
    }
    const std::size_t nv = varying.size();
    const std::size_t t = members.size() - built;
    // The values of positions [start, end) in position order: each merged
    // tree's in its slot order, then the tail's. With no tree to merge,
    // the tail's own block becomes the new tree's rows: after examine()
    // the tail holds every member of the bucket, and copying it would keep
    // both (the copy's block, and the tail's, whose room a vector kept:
    // 46 MB of H0-TR's peak at 300 000 iterations before 2026-12-24).
    TightKdTree::Storage storage;
    if (first < runs.size()) {
      storage = std::move(runs[first].tree).take();
    } else {
      from_blocks(tail.data(), t, nv);
      tail.resize(t * nv, 0.0);
      storage.rows = std::move(tail);
    }
    core::ReallocBuffer<double>& rows = storage.rows;
    // (The tree pads its last block of four rows: learning/models/row_distances.h.)
    const std::size_t needed = blocked_size(members.size() - start, nv);
    // Room for the next merges too: this tree is merged again once its
    // newer neighbours reach 1/kMergeFactor of it, so the next merge finds
    // room and the largest rows are not moved again (only the smaller
    // trees' and the tail's are copied). Room not yet written is address
    // space only where a block is its own mapping (in `tooluse`, from
    // core::kOwnMappingBytes up, apps/main.cc): it costs no memory there,
    // and growing such a block moves its pages instead of copying them
    // (core/realloc_buffer.h).
    if (rows.capacity() < needed) rows.reserve(needed + needed / 4);
    if (first < runs.size()) {
      for (std::size_t r = first + 1; r < runs.size(); ++r) {
        const core::ReallocBuffer<double> merged = std::move(runs[r].tree).take_rows();
        rows.append(merged.data(), merged.size());
      }
      from_blocks(tail.data(), t, nv);
      rows.append(tail.data(), t * nv);
    }
    runs.resize(first);
    std::vector<std::uint32_t> order;
    TightKdTree tree(std::move(storage), nv, order);
    // The members into the tree's slot order.
    const std::vector<std::uint32_t> before(members.begin() + static_cast<std::ptrdiff_t>(start),
                                            members.end());
    for (std::size_t slot = 0; slot < order.size(); ++slot) {
      const std::uint32_t index = before[order[slot]];
      members[start + slot] = index;
      places[index].position = static_cast<std::uint32_t>(start + slot);
    }
    runs.push_back({start, std::move(tree)});
    built = members.size();
    tail.clear();
  }

  // The squared distance from `query` to the keyed values.
  double constant(const double* query) const {
    double s = 0;
    for (std::size_t i = 0; i < keyed.size(); ++i) {
      const double d = query[keyed[i]] - keyed_values[i];
      s += d * d;
    }
    return s;
  }

  // The exact squared distance from `query` to the member whose varying
  // values are `values`: squared_distance() of the query and its point,
  // summed over all dims in dim order (`values` with stride kBlockRows).
  // `point` holds `pattern`.
  double exact_distance(const double* query, const double* values, double* point) const {
    for (std::size_t d = 0; d < varying.size(); ++d) point[varying[d]] = values[d * kBlockRows];
    double s = 0;  // as squared_distance(), inlined
    for (std::size_t j = 0; j < pattern.size(); ++j) {
      const double diff = query[j] - point[j];
      s += diff * diff;
    }
    return s;
  }

  // A tree proposes rows by their distance over the varying dims only, so
  // the admission limit is lowered by the bucket's constant part.
  class Visitor {
   public:
    Visitor(const Bucket& bucket, Collector& result, const double* query, double* point,
            const std::uint32_t* members, double constant)
        : bucket_(bucket), result_(result), query_(query), point_(point), members_(members),
          constant_(constant) {}
    double limit() const { return result_.bound() - constant_; }
    void offer(std::uint32_t slot, const double* values) {
      result_.offer(members_[slot], bucket_.exact_distance(query_, values, point_));
    }

   private:
    const Bucket& bucket_;
    Collector& result_;
    const double* query_;
    double* point_;
    const std::uint32_t* members_;
    double constant_;
  };

  // Offers the members that may be among the k nearest. `scratch` holds
  // room for the query's varying dims, `point` for a point.
  void search(const double* query, double constant, std::size_t k, double* scratch,
              double* point, Collector& result) const {
    std::copy(pattern.begin(), pattern.end(), point);
    if (varying.empty()) {
      // Copies of one point (a store without deduplication): equal
      // distances, so only the k oldest can enter.
      const std::size_t n = std::min(k, members.size());
      const double d = exact_distance(query, nullptr, point);
      for (std::size_t i = 0; i < n; ++i) result.offer(members[i], d);
      return;
    }
    const std::size_t nv = varying.size();
    for (std::size_t d = 0; d < nv; ++d) scratch[d] = query[varying[d]];
    for (const Run& run : runs) {
      Visitor visitor(*this, result, query, point, members.data() + run.start, constant);
      run.tree.search(scratch, visitor);
    }
    offer_rows_within(
        scratch, tail.data(), 0, members.size() - built, nv,
        [&] { return result.bound() - constant; },
        [&](std::size_t j, const double* c) {
          result.offer(members[built + j], exact_distance(query, c, point));
        });
  }
};

BucketedSearch::BucketedSearch(int dims) : dims_(dims), values_(std::size_t(dims)) {
  assert(dims > 0);
}

BucketedSearch::~BucketedSearch() = default;

std::string BucketedSearch::key_of(const double* p) const {
  std::string key(std::size_t(dims_), kVaries);
  for (int j = 0; j < dims_; ++j) {
    const auto& vs = values_[j];
    for (std::size_t i = 0; i < vs.size(); ++i) {
      // Bit for bit, so that the bucket's pattern is the point's own value:
      // a -0.0 varies where 0.0 is keyed (a frequent value is never -0.0).
      if (p[j] == vs[i] && std::signbit(p[j]) == std::signbit(vs[i])) {
        key[j] = static_cast<char>(i + 1);
        break;
      }
    }
  }
  return key;
}

BucketedSearch::Bucket& BucketedSearch::place(std::uint32_t index, const double* p) {
  std::string key = key_of(p);
  auto [it, inserted] =
      bucket_of_key_.try_emplace(key, static_cast<std::uint32_t>(buckets_.size()));
  if (inserted) {
    auto nb = std::make_unique<Bucket>();
    for (int j = 0; j < dims_; ++j) {
      if (key[j] == kVaries) {
        nb->varying.push_back(j);
      } else {
        nb->keyed.push_back(j);
        nb->keyed_values.push_back(values_[j][std::size_t(key[j] - 1)]);
      }
    }
    nb->pattern.assign(std::size_t(dims_), 0.0);
    for (std::size_t i = 0; i < nb->keyed.size(); ++i) {
      nb->pattern[nb->keyed[i]] = nb->keyed_values[i];
    }
    buckets_.push_back(std::move(nb));
    widen_boxes();
  }
  Bucket& b = *buckets_[it->second];
  places_[index] = {it->second, b.add(index, p)};
  set_box(it->second, p, /*first=*/inserted);
  return b;
}

void BucketedSearch::widen_boxes() {
  if (buckets_.size() <= box_stride_) return;
  const std::size_t stride = std::max<std::size_t>(8, 2 * box_stride_);
  std::vector<double> lo(stride * dims_), hi(stride * dims_);
  for (std::size_t j = 0; j < std::size_t(dims_); ++j) {
    std::copy_n(box_lo_.begin() + j * box_stride_, box_stride_, lo.begin() + j * stride);
    std::copy_n(box_hi_.begin() + j * box_stride_, box_stride_, hi.begin() + j * stride);
  }
  box_lo_.swap(lo);
  box_hi_.swap(hi);
  box_stride_ = stride;
}

void BucketedSearch::set_box(std::uint32_t b, const double* p, bool first) {
  const Bucket& bucket = *buckets_[b];
  if (first) {
    for (std::size_t i = 0; i < bucket.keyed.size(); ++i) {
      const std::size_t at = bucket.keyed[i] * box_stride_ + b;
      box_lo_[at] = box_hi_[at] = bucket.keyed_values[i];
    }
  }
  for (int j : bucket.varying) {
    const std::size_t at = j * box_stride_ + b;
    box_lo_[at] = first ? p[j] : std::min(box_lo_[at], p[j]);
    box_hi_[at] = first ? p[j] : std::max(box_hi_[at], p[j]);
  }
}

void BucketedSearch::add(const double* point) {
  const auto index = static_cast<std::uint32_t>(count_++);
  places_.push_back(Place{});
  Bucket& b = place(index, point);
  if (count_ == next_examination_) {
    next_examination_ *= 2;
    if (examine()) return;  // every point, this one included, placed anew
  }
  b.grow_trees(places_);
}

void BucketedSearch::point(std::uint32_t index, double* out) const {
  assert(index < count_);
  const Place w = places_[index];
  buckets_[w.bucket]->put(w.position, out);
}

bool BucketedSearch::examine() {
  // A deterministic, evenly spread sample of the points so far.
  const std::size_t n = count_;
  const std::size_t s = std::min(n, kSample);
  const std::size_t dims = std::size_t(dims_);
  std::vector<double> sample(s * dims);
  for (std::size_t i = 0; i < s; ++i) point(static_cast<std::uint32_t>(i * n / s), &sample[i * dims]);
  const std::size_t min_count = std::max<std::size_t>(s / kFrequentShare, 4);

  std::vector<std::vector<double>> values(dims);
  std::vector<std::size_t> coverage(dims, 0);  // sample points keyed in dim j
  std::vector<double> column;
  std::vector<std::pair<std::size_t, double>> frequent;  // (count, value)
  std::vector<ValueCount> counts;
  for (std::size_t j = 0; j < dims; ++j) {
    column.clear();
    for (std::size_t i = 0; i < s; ++i) {
      const double v = sample[i * dims + j];
      if (!std::isnan(v)) column.push_back(v == 0 ? 0.0 : v);
    }
    count_frequent(column, min_count, counts, frequent);
    // Most frequent first (the key lookup scans the list), then by value.
    std::sort(frequent.begin(), frequent.end(), [](const auto& x, const auto& y) {
      return x.first > y.first || (x.first == y.first && x.second < y.second);
    });
    if (frequent.size() > kMaxValues) frequent.resize(kMaxValues);
    for (const auto& [c, v] : frequent) {
      values[j].push_back(v);
      coverage[j] += c;
    }
  }

  // Too many distinct keys: stop keying the dims that key the fewest points
  // (they save the least) until the sample fits in kMaxBuckets buckets.
  std::swap(values_, values);
  for (;;) {
    std::unordered_map<std::string, int> keys;
    for (std::size_t i = 0; i < s; ++i) {
      keys.emplace(key_of(&sample[i * dims]), 0);
      if (keys.size() > kMaxBuckets) break;
    }
    if (keys.size() <= kMaxBuckets) break;
    int drop = -1;
    for (int j = 0; j < dims_; ++j) {
      if (!values_[j].empty() && (drop < 0 || coverage[j] < coverage[drop])) drop = j;
    }
    values_[drop].clear();
  }
  if (values_ == values) return false;  // same keys: the buckets stand

  // Every point anew, read from the buckets as they were, one tree at a
  // time, each freed once read: the index is never held twice (reading the
  // points in index order, as before 2026-12-24, kept every old bucket to
  // the end: H0-TR's peak was its 25-D index twice over at 262 144 points).
  std::vector<std::unique_ptr<Bucket>> old_buckets;
  old_buckets.swap(buckets_);
  box_lo_.clear();
  box_hi_.clear();
  box_stride_ = 0;
  bucket_of_key_.clear();
  std::vector<double> p(dims);
  for (std::unique_ptr<Bucket>& old : old_buckets) {
    Bucket& o = *old;
    for (std::size_t r = 0; r <= o.runs.size(); ++r) {
      const std::size_t begin = r < o.runs.size() ? o.runs[r].start : o.built;
      const std::size_t end =
          r + 1 < o.runs.size() ? o.runs[r + 1].start : (r < o.runs.size() ? o.built : o.members.size());
      for (std::size_t position = begin; position < end; ++position) {
        o.put(position, p.data());
        place(o.members[position], p.data());
      }
      if (r < o.runs.size()) o.runs[r].tree = TightKdTree();  // its storage freed
    }
    old.reset();
  }
  old_buckets.clear();
  for (auto& b : buckets_) {
    // Members of a bucket without varying dims are its oldest first
    // (Bucket::search takes the first k): by index again.
    if (b->varying.empty()) {
      std::sort(b->members.begin(), b->members.end());
      for (std::size_t i = 0; i < b->members.size(); ++i) {
        places_[b->members[i]].position = static_cast<std::uint32_t>(i);
      }
    }
    b->grow_trees(places_);
  }
  return true;
}

void BucketedSearch::knn(const double* query, std::size_t k, std::vector<Neighbour>& out) const {
  out.clear();
  if (count_ == 0 || k == 0) return;
  // A lower bound per bucket: the squared distance to its box, summed in
  // dim order. Each term is at most the same dim's term of any member's
  // exact distance, and rounding is monotone, so the bound is never above
  // a member's exact distance. It orders and prunes the buckets only: every
  // candidate is then decided on its exact distance.
  const std::size_t nb = buckets_.size();
  bound_.assign(nb, 0.0);
  double* bound = bound_.data();
  for (std::size_t j = 0; j < std::size_t(dims_); ++j) {
    // A NaN in a box (a point with a NaN) bounds by 0 (box_term()), so that
    // the sort below never sees a NaN.
    add_box_terms(query[j], box_lo_.data() + j * box_stride_, box_hi_.data() + j * box_stride_,
                  bound, nb);
  }
  // Visited nearest bound first: the nearest bucket, whose members set the
  // bound that prunes most of the others, then the others still within
  // it, sorted (sorting every bucket's bound was 2 % of an H0-GB trial, 41
  // buckets a query). The order decides only how soon buckets are pruned:
  // every candidate is decided on its exact distance and index, and a
  // bucket is skipped only when its bound exceeds the k-th distance found.
  Collector result(out, k);
  scratch_.resize(2 * static_cast<std::size_t>(dims_));
  auto search = [&](std::size_t b) {
    const Bucket& bucket = *buckets_[b];
    bucket.search(query, bucket.constant(query), k, scratch_.data(), scratch_.data() + dims_,
                  result);
  };
  std::size_t nearest = 0;
  for (std::size_t b = 1; b < nb; ++b) {
    if (bound[b] < bound[nearest]) nearest = b;
  }
  // As in the loop below: nothing is within reach of an infinite bound.
  if (bound[nearest] <= result.bound()) {
    search(nearest);
    auto& order = order_;
    order.clear();
    const double reach = result.bound();
    for (std::size_t b = 0; b < nb; ++b) {
      if (b != nearest && bound[b] <= reach) {
        order.emplace_back(bound[b], static_cast<std::uint32_t>(b));
      }
    }
    std::sort(order.begin(), order.end());
    for (const auto& [lower, b] : order) {
      if (lower > result.bound()) break;
      search(b);
    }
  }
  // While fewer than k are found, every point at a squared distance below
  // the largest double is offered; so when the search ends short, the
  // others are at an infinite or NaN one, which no bound or scan admits.
  if (out.size() < std::min(k, count_)) complete_by_scan(query, k, out);
}

void BucketedSearch::complete_by_scan(const double* query, std::size_t k,
                                      std::vector<Neighbour>& out) const {
  // Only values whose squares overflow, or NaN, come here, which no run
  // makes since profiles bound their spaces (sim/profile.cc); a caller of
  // the library may. Every point is read once, as by a brute-force search.
  std::vector<bool> found(count_, false);
  for (const Neighbour& n : out) found[n.id] = true;
  std::vector<double> p(static_cast<std::size_t>(dims_));
  const std::span<const double> q(query, p.size());
  for (std::uint32_t i = 0; i < count_; ++i) {
    if (found[i]) continue;
    point(i, p.data());
    out.push_back({squared_distance(q, p), i});
  }
  std::sort(out.begin(), out.end(), nearer);
  if (out.size() > k) out.resize(k);
}

BucketedSearch::Stats BucketedSearch::stats() const {
  Stats s;
  s.buckets = buckets_.size();
  for (const auto& vs : values_) s.keyed_values += vs.size();
  s.fewest_varying_dims = dims_;
  for (const auto& b : buckets_) {
    s.largest_bucket = std::max(s.largest_bucket, b->members.size());
    if (b->members.size() > 1) {
      s.fewest_varying_dims = std::min(s.fewest_varying_dims, static_cast<int>(b->varying.size()));
    }
  }
  return s;
}

}  // namespace tooluse::learning
