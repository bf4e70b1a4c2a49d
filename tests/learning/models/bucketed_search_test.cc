// The bucketed exact search against brute force, on data shaped like the
// real spaces (docs/model.md §2.6): rest positions, gripper dims at exactly -1 or +1,
// integer box ids, values clipped to a bound, exact duplicates, and pairs of
// distinct points queried at their midpoint, an exact tie.
#include "learning/models/bucketed_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <functional>
#include <random>
#include <set>
#include <vector>

#include "learning/models/box_distance.h"
#include "learning/models/nearest_index.h"
#include "learning/models/space.h"
#include "learning/models/tight_kd_tree.h"

namespace tooluse::learning {
namespace {

using Rng = std::mt19937_64;

// A continuous coordinate, on a grid of step 1/1024 so that midpoints and
// their distances are exact, yet fine enough that no value is frequent.
double grid(Rng& rng, double lo, double hi) {
  const int steps = static_cast<int>((hi - lo) * 1024);
  return lo + std::uniform_int_distribution<int>(0, steps)(rng) / 1024.0;
}

double clip(double v, double lo, double hi) { return std::min(hi, std::max(lo, v)); }

// Three samples of a moving stick end, clipped to the stick bounds (the y
// dims often hit 0), or the rest position.
void stick(Rng& rng, bool moved, double rest_x, double rest_y, double* out) {
  for (int t = 0; t < 3; ++t) {
    out[t] = moved ? grid(rng, -1.5, 1.5) : rest_x;
    out[3 + t] = moved ? clip(grid(rng, -0.5, 1.5), 0, 1.5) : rest_y;
  }
}

void hand(Rng& rng, double* out) {
  for (int j = 0; j < 6; ++j) out[j] = grid(rng, -1, 1);
}

void gripper(Rng& rng, double* out) {
  for (int j = 0; j < 3; ++j) out[j] = rng() % 2 ? 1.0 : -1.0;
}

void object(Rng& rng, bool moved, double* out) {
  out[0] = moved ? grid(rng, -2, 2) : 0.0;
  out[1] = moved ? grid(rng, -2, 2) : 1.2;
}

void boxes(Rng& rng, bool moved, double* out) {
  out[0] = moved ? static_cast<double>(rng() % 11) : 0.0;
  out[1] = moved ? clip(grid(rng, 0, 0.5), 0, 0.3) : 0.2;
}

using Shape = std::function<void(Rng&, double*)>;

struct Case {
  const char* name;
  int dims;
  Shape point;      // one stored point
  Shape query;      // one goal
  bool structured;  // the data have dims worth keying
  int twin_dim;     // a continuous dim, to make near twins in
};

bool chance(Rng& rng, double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; }

std::vector<Case> cases() {
  return {
      {"object_2d", 2, [](Rng& r, double* p) { object(r, chance(r, 0.3), p); },
       [](Rng& r, double* g) { object(r, true, g); }, false, 0},
      {"boxes_2d", 2, [](Rng& r, double* p) { boxes(r, chance(r, 0.6), p); },
       [](Rng& r, double* g) {
         g[0] = grid(r, 0, 10);
         g[1] = grid(r, 0, 0.3);
       },
       true, 1},
      {"stick_6d", 6, [](Rng& r, double* p) { stick(r, chance(r, 0.4), -1.174264, 0.674264, p); },
       [](Rng& r, double* g) { stick(r, true, 0, 0, g); }, true, 0},
      {"hand_9d", 9,
       [](Rng& r, double* p) {
         hand(r, p);
         gripper(r, p + 6);
       },
       [](Rng& r, double* g) {
         hand(r, g);
         for (int j = 6; j < 9; ++j) g[j] = grid(r, -1, 1);
       },
       true, 0},
      // Motor commands after noise: each dim clipped to +-1 a fifth of the
      // time, so the keys would explode without the bucket cap.
      {"motor_12d", 12,
       [](Rng& r, double* p) {
         for (int j = 0; j < 12; ++j) p[j] = clip(grid(r, -1.25, 1.25), -1, 1);
       },
       [](Rng& r, double* g) {
         for (int j = 0; j < 12; ++j) g[j] = grid(r, -1, 1);
       },
       true, 0},
      {"sensory_25d", 25,
       [](Rng& r, double* p) {
         hand(r, p);
         gripper(r, p + 6);
         const bool s1 = chance(r, 0.1), s2 = !s1 && chance(r, 0.1);
         stick(r, s1, -1.174264, 0.674264, p + 9);
         stick(r, s2, 0.962132, 0.462132, p + 15);
         const bool moved = (s1 || s2) && chance(r, 0.5);
         object(r, moved, p + 21);
         boxes(r, moved, p + 23);
       },
       [](Rng& r, double* g) {
         hand(r, g);
         for (int j = 6; j < 9; ++j) g[j] = grid(r, -1, 1);
         stick(r, true, 0, 0, g + 9);
         stick(r, true, 0, 0, g + 15);
         object(r, true, g + 21);
         g[23] = grid(r, 0, 10);
         g[24] = grid(r, 0, 0.3);
       },
       true, 0},
  };
}

bool less(const Neighbour& a, const Neighbour& b) {
  return a.squared_distance < b.squared_distance ||
         (a.squared_distance == b.squared_distance && a.id < b.id);
}

// Every stored point in insertion order; with `dedup`, later copies of a
// point are skipped (they can never win).
std::vector<Neighbour> brute_knn(const std::vector<double>& pts, int dims,
                                 const std::vector<double>& q, int k, bool dedup) {
  const std::size_t n = pts.size() / dims;
  std::vector<Neighbour> all;
  std::set<std::vector<double>> seen;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> p(pts.begin() + i * dims, pts.begin() + (i + 1) * dims);
    if (dedup && !seen.insert(p).second) continue;
    all.push_back({squared_distance(q, p), static_cast<std::uint32_t>(i)});
  }
  std::sort(all.begin(), all.end(), less);
  if (static_cast<int>(all.size()) > k) all.resize(k);
  return all;
}

class BucketedVsBruteForce : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(BucketedVsBruteForce, NearestAndKnnMatchTiesAndDuplicatesIncluded) {
  const Case c = cases()[std::get<0>(GetParam())];
  const bool dedup = std::get<1>(GetParam());
  Rng rng(99 + c.dims + 1000 * dedup);
  NearestIndex index(c.dims, dedup);
  std::vector<double> pts, p(c.dims), q(c.dims);
  std::vector<Neighbour> got;
  std::vector<std::pair<std::size_t, std::size_t>> twins;
  int ties = 0, queries = 0;
  const int n = 6000;
  for (int i = 0; i < n; ++i) {
    // One point in ten repeats an earlier one exactly (beyond the repeats
    // that rest positions make anyway); one in ten is a near twin of an
    // earlier one, remembered for a tie query.
    const int kind = i > 0 ? static_cast<int>(rng() % 10) : 9;
    if (kind < 2) {
      const std::size_t j = rng() % i;
      std::copy_n(pts.begin() + j * c.dims, c.dims, p.begin());
      if (kind == 1) {
        p[c.twin_dim] += rng() % 2 ? 1 / 512.0 : -1 / 512.0;
        twins.emplace_back(j, i);
      }
    } else {
      c.point(rng, p.data());
    }
    pts.insert(pts.end(), p.begin(), p.end());
    index.add(p);
    // Dense queries early (before and across the first examinations and
    // trees), then sparser.
    if (i < 300 || i % 29 == 0) {
      c.query(rng, q.data());
      const int how = static_cast<int>(rng() % 8);
      if (how == 0) {
        // A stored point itself: distance 0, and its copies.
        std::copy_n(pts.begin() + (rng() % (i + 1)) * c.dims, c.dims, q.begin());
      } else if (how < 4 && !twins.empty()) {
        // Midway between twins: two distinct points at exactly the same
        // distance, usually the nearest.
        const auto [a, b] = twins[rng() % twins.size()];
        for (int j = 0; j < c.dims; ++j) q[j] = (pts[a * c.dims + j] + pts[b * c.dims + j]) / 2;
      }
      const int k = i % 3 == 0 ? 20 : 1;
      const auto want = brute_knn(pts, c.dims, q, k, dedup);
      const Neighbour nn = index.nearest(q);
      ASSERT_EQ(nn.id, want[0].id) << c.name << " at size " << i + 1;
      ASSERT_EQ(nn.squared_distance, want[0].squared_distance);
      index.knn(q, k, got);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t r = 0; r < got.size(); ++r) {
        ASSERT_EQ(got[r].id, want[r].id) << c.name << " rank " << r << " at size " << i + 1;
        ASSERT_EQ(got[r].squared_distance, want[r].squared_distance);
      }
      ++queries;
      if (want.size() > 1 && want[0].squared_distance == want[1].squared_distance) ++ties;
    }
  }
  EXPECT_GT(ties, queries / 20) << "the data must exercise the tie rule";
  const BucketedSearch::Stats s = index.stats();
  if (c.structured) {
    // The structure was found and used: several buckets, some of which
    // search fewer dims than the space has.
    EXPECT_GT(s.buckets, 1u) << c.name;
    EXPECT_GT(s.keyed_values, 0u) << c.name;
    EXPECT_LT(s.fewest_varying_dims, c.dims) << c.name;
  }
  if (dedup) {
    EXPECT_LT(index.distinct(), index.size());
  }
  // The index keeps no points of its own: each comes back from the search
  // (a copy as its first insertion, which equals it).
  for (int i = 0; i < n; ++i) {
    const std::vector<double> back = index.point(static_cast<std::uint32_t>(i));
    ASSERT_TRUE(std::equal(back.begin(), back.end(), pts.begin() + std::ptrdiff_t(i) * c.dims))
        << c.name << " point " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Spaces, BucketedVsBruteForce,
                         ::testing::Combine(::testing::Range(0, static_cast<int>(cases().size())),
                                            ::testing::Bool()),
                         [](const auto& info) {
                           return std::string(cases()[std::get<0>(info.param)].name) +
                                  (std::get<1>(info.param) ? "_dedup" : "_copies");
                         });

TEST(BucketedSearch, FindsTheGripperStructureOfTheHandSpace) {
  // Eight gripper patterns, the hand continuous: eight buckets of 6 dims.
  Rng rng(5);
  std::vector<double> pts;
  BucketedSearch search(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 2000; ++i) {
    for (int j = 0; j < 6; ++j) pts.push_back(u(rng));
    for (int j = 0; j < 3; ++j) pts.push_back(rng() % 2 ? 1.0 : -1.0);
    search.add(pts.data() + pts.size() - 9);
  }
  const BucketedSearch::Stats s = search.stats();
  EXPECT_EQ(s.buckets, 8u);
  EXPECT_EQ(s.keyed_values, 6u);
  EXPECT_EQ(s.fewest_varying_dims, 6);
}

TEST(BucketedSearch, ContinuousDataMakeOneBucket) {
  Rng rng(6);
  std::vector<double> pts;
  BucketedSearch search(6);
  std::normal_distribution<double> g(0, 1);
  for (int i = 0; i < 3000; ++i) {
    for (int j = 0; j < 6; ++j) pts.push_back(g(rng));
    search.add(pts.data() + pts.size() - 6);
  }
  EXPECT_EQ(search.stats().buckets, 1u);
  EXPECT_EQ(search.stats().keyed_values, 0u);
}

// A value is frequent from 1/64 of the sample, at least 4 times (at the
// first examination, 128 points: 4): 0.25 four times is, 0.5 three times is
// not, 0.0 twice and -0.0 twice are one value four times, and four NaN are
// no value at all.
TEST(BucketedSearch, AValueIsFrequentFromItsShareOfTheSample) {
  ASSERT_EQ(BucketedSearch::kFirstExamination, 128u);
  Rng rng(9);
  std::uniform_real_distribution<double> u(1, 2);
  BucketedSearch search(2);
  for (int i = 0; i < 128; ++i) {
    double p[2] = {u(rng), u(rng)};
    if (i < 4) p[0] = 0.25;
    if (i >= 4 && i < 7) p[0] = 0.5;
    if (i >= 7 && i < 9) p[0] = 0.0;
    if (i >= 9 && i < 11) p[0] = -0.0;
    if (i >= 11 && i < 15) p[1] = std::numeric_limits<double>::quiet_NaN();
    search.add(p);
  }
  EXPECT_EQ(search.stats().keyed_values, 2u);  // 0.25 and 0.0, in dim 0
  // Their buckets: 0.25, 0.0 (which keys the two 0.0 only: a -0.0 varies,
  // so that its point comes back bit for bit), and the rest.
  EXPECT_EQ(search.stats().buckets, 3u);
}

TEST(BucketedSearch, TooManyKeysAreCapped) {
  // Every dim takes one of two values: 2^14 patterns, far more than a
  // bucket per pattern can pay for.
  Rng rng(8);
  std::vector<double> pts;
  BucketedSearch search(16);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 8192; ++i) {
    for (int j = 0; j < 14; ++j) pts.push_back(rng() % 2 ? 0.5 : -0.5);
    pts.push_back(u(rng));
    pts.push_back(u(rng));
    search.add(pts.data() + pts.size() - 16);
  }
  // Examined last at 8192 points: the sample's keys fit in the cap.
  EXPECT_LE(search.stats().buckets, BucketedSearch::kMaxBuckets);
  EXPECT_GT(search.stats().buckets, 1u);
}

// A visitor with a fixed limit: a radius search.
struct Radius {
  double r2;
  std::vector<std::uint32_t> rows;
  double limit() const { return r2; }
  void offer(std::uint32_t row, const double*) { rows.push_back(row); }
};

tooluse::core::ReallocBuffer<double> rows_of(const std::vector<double>& v) {
  tooluse::core::ReallocBuffer<double> b;
  b.append(v.data(), v.size());
  return b;
}

// The slots offered for `q` within r2, as rows of the input (order[slot]).
std::set<std::uint32_t> offered_rows(const TightKdTree& tree, const std::vector<std::uint32_t>& order,
                                     const double* q, double r2) {
  Radius visitor{r2, {}};
  tree.search(q, visitor);
  std::set<std::uint32_t> rows;
  for (std::uint32_t slot : visitor.rows) rows.insert(order[slot]);
  return rows;
}

TEST(TightKdTree, OffersEveryRowWithinTheLimitAndKeepsTheRowsInSlotOrder) {
  Rng rng(3);
  // Not a multiple of the blocks' four rows: the last block is padded.
  const std::size_t n = 4999, dims = 5;
  std::vector<double> coords(n * dims);
  // Clustered rows with repeated values, some rows identical.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t d = 0; d < dims; ++d) {
      coords[i * dims + d] = i % 7 == 0 ? 0.25 : grid(rng, -1, 1) * (d + 1);
    }
  }
  std::vector<std::uint32_t> order;
  const TightKdTree tree(rows_of(coords), dims, order);
  ASSERT_EQ(tree.size(), n);
  ASSERT_EQ(order.size(), n);
  // A permutation, and slot s holds row order[s]: the rows were reordered
  // in place, none lost or repeated.
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(sorted[i], i);
  std::size_t moved = 0;
  for (std::size_t s = 0; s < n; ++s) {
    for (std::size_t d = 0; d < dims; ++d) {
      ASSERT_EQ(tree.row(s)[d * kBlockRows], coords[order[s] * dims + d]) << "slot " << s;
    }
    moved += order[s] != s;
  }
  EXPECT_GT(moved, n / 2) << "the tree reorders its rows";
  for (int t = 0; t < 200; ++t) {
    std::vector<double> q(dims);
    for (double& v : q) v = grid(rng, -3, 3);
    Radius visitor{grid(rng, 0, 4), {}};
    tree.search(q.data(), visitor);
    std::set<std::uint32_t> offered;  // as rows of `coords`
    for (std::uint32_t slot : visitor.rows) offered.insert(order[slot]);
    EXPECT_EQ(offered.size(), visitor.rows.size()) << "a row offered twice";
    for (std::size_t i = 0; i < n; ++i) {
      double s = 0;
      for (std::size_t d = 0; d < dims; ++d) {
        const double diff = q[d] - coords[i * dims + d];
        s += diff * diff;
      }
      if (s < visitor.r2) {
        EXPECT_TRUE(offered.count(static_cast<std::uint32_t>(i))) << i;
      }
    }
  }
  // Moving the rows out leaves the tree empty, the rows in slot order.
  TightKdTree moved_out(rows_of(coords), dims, order);
  const tooluse::core::ReallocBuffer<double> rows = std::move(moved_out).take_rows();
  ASSERT_EQ(rows.size(), n * dims);
  for (std::size_t s = 0; s < n; ++s) {
    for (std::size_t d = 0; d < dims; ++d) {
      ASSERT_EQ(rows[s * dims + d], coords[order[s] * dims + d]) << "slot " << s;
    }
  }
  Radius none{1e9, {}};
  moved_out.search(coords.data(), none);
  EXPECT_TRUE(none.rows.empty());
  EXPECT_EQ(moved_out.size(), 0u);
  // A tree moved from has no rows either, and gives none; nor has a tree
  // built over none.
  TightKdTree source(rows_of(coords), dims, order);
  const TightKdTree target(std::move(source));
  EXPECT_EQ(target.size(), n);
  EXPECT_EQ(source.size(), 0u);
  EXPECT_EQ(std::move(source).take_rows().size(), 0u);
  TightKdTree empty(tooluse::core::ReallocBuffer<double>{}, dims, order);
  EXPECT_EQ(empty.size(), 0u);
  EXPECT_TRUE(order.empty());
  EXPECT_EQ(std::move(empty).take_rows().size(), 0u);
}

// Brute force: the rows of `coords` within r2 of q (distances summed in
// dim order, as the tree's contract says).
std::set<std::uint32_t> rows_within(const std::vector<double>& coords, std::size_t dims,
                                    const double* q, double r2) {
  std::set<std::uint32_t> rows;
  for (std::size_t i = 0; i < coords.size() / dims; ++i) {
    double s = 0;
    for (std::size_t d = 0; d < dims; ++d) {
      const double diff = q[d] - coords[i * dims + d];
      s += diff * diff;
    }
    if (s < r2) rows.insert(static_cast<std::uint32_t>(i));
  }
  return rows;
}

// Trees whose root is a leaf (at most kLeafSize rows, or identical rows),
// just above it, and trees built in the storage of an older, larger or
// smaller tree (as a merge does) offer every row within the limit; a tree
// built in reused storage is the same tree.
TEST(TightKdTree, SmallTreesAndTreesInReusedStorageOfferEveryRowWithinTheLimit) {
  Rng rng(31);
  // Shapes: spread, identical rows, a few ulps apart (a midpoint cut may
  // round onto an end of the range), beyond half the double range (the
  // width overflows), clustered at two far-apart points, with NaN values
  // (a box whose first row has a NaN must not lose its other rows),
  // geometric (each midpoint cut peels off a row or two, down to the
  // levels where medians take over).
  enum Shape { spread, identical, ulps, huge, clusters, nans, geometric };
  auto random_rows = [&](std::size_t n, std::size_t dims, Shape shape) {
    std::vector<double> v(n * dims);
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double u = grid(rng, -1, 1);
      switch (shape) {
        case spread: v[i] = u; break;
        case identical: v[i] = 0.5 * double(i % dims); break;
        case ulps: v[i] = std::nextafter(1.0, u < 0 ? 0.0 : 2.0) + (u > 0.5 ? 2e-16 : 0.0); break;
        case huge: v[i] = u < 0 ? -1.7e308 : (u < 0.5 ? 1.7e308 : u); break;
        case clusters: v[i] = (i / dims) % 2 ? 1e6 + u * 1e-3 : u; break;
        case nans: v[i] = rng() % 5 == 0 ? std::numeric_limits<double>::quiet_NaN() : u; break;
        case geometric: v[i] = std::pow(1.5, double(i / dims % 400)) * (1 + 0.01 * u); break;
      }
    }
    return v;
  };
  TightKdTree::Storage previous;
  std::size_t previous_dims = 0;
  constexpr std::size_t leaf = TightKdTree::kLeafSize;
  for (std::size_t n : {std::size_t{1}, std::size_t{2}, leaf, leaf + 1, std::size_t{40},
                        std::size_t{3000}, 2 * leaf + 3, std::size_t{5}, std::size_t{1000}}) {
    for (Shape shape : {spread, identical, ulps, huge, clusters, nans, geometric}) {
      // The dims change, so that reused node arrays of another stride
      // would show.
      const std::size_t dims = 1 + (n + shape) % 4;
      const std::vector<double> coords = random_rows(n, dims, shape);
      std::vector<std::uint32_t> fresh_order, reused_order;
      const TightKdTree fresh(rows_of(coords), dims, fresh_order);
      TightKdTree::Storage storage = std::move(previous);
      storage.rows.clear();
      storage.rows.append(coords.data(), coords.size());
      TightKdTree reused(std::move(storage), dims, reused_order);
      ASSERT_EQ(reused.size(), n);
      EXPECT_EQ(reused_order, fresh_order) << n;
      for (int t = 0; t < 200; ++t) {
        std::vector<double> q(dims);
        for (std::size_t d = 0; d < dims; ++d) {
          q[d] = t % 5 == 0 ? coords[(rng() % n) * dims + d] : grid(rng, -1.5, 1.5);
        }
        const double r2 = t % 7 == 0 ? std::numeric_limits<double>::infinity() : grid(rng, 0, 1);
        const std::set<std::uint32_t> expected = rows_within(coords, dims, q.data(), r2);
        EXPECT_EQ(offered_rows(fresh, fresh_order, q.data(), r2), expected)
            << n << " rows, shape " << shape;
        EXPECT_EQ(offered_rows(reused, reused_order, q.data(), r2), expected)
            << n << " rows, shape " << shape << ", in storage of a " << previous_dims
            << "-dim tree";
      }
      previous = std::move(reused).take();
      previous_dims = dims;
      EXPECT_EQ(previous.rows.size(), n * dims);
    }
  }
}

// The two lanes of box_pair_distances() and add_box_terms() in vector
// registers are the scalar sums bit for bit: boxes and queries with NaN, infinities, signed zeros,
// queries inside, below and above, and limits that stop the sums early.
TEST(BoxDistance, TwoLanesEqualTheScalarSumsBitForBit) {
  Rng rng(41);
  const float specials[] = {0.0f, -0.0f, std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::quiet_NaN(), 1e-40f, 3.0f};
  auto value = [&](bool special) {
    return special ? specials[rng() % std::size(specials)] : static_cast<float>(grid(rng, -2, 2));
  };
  for (int t = 0; t < 20000; ++t) {
    const std::size_t dims = 1 + rng() % 13;
    std::vector<std::uint32_t> box(4 * dims);
    std::vector<double> q(dims);
    for (std::size_t d = 0; d < dims; ++d) {
      for (int k = 0; k < 4; ++k) box[4 * d + k] = std::bit_cast<std::uint32_t>(value(rng() % 8 == 0));
      q[d] = rng() % 8 == 0 ? static_cast<double>(value(true)) : grid(rng, -3, 3);
    }
    const double limit = t % 3 == 0 ? std::numeric_limits<double>::max() : grid(rng, 0, 6);
    double a = -1, b = -1, sa = -2, sb = -2;
    box_pair_distances(box.data(), q.data(), dims, limit, a, b);
    box_pair_distances_scalar(box.data(), q.data(), dims, limit, sa, sb);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(sa)) << t;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(b), std::bit_cast<std::uint64_t>(sb)) << t;
    // A bound, never above the distance to the box: each term at most the
    // exact one (0 where a NaN leaves it unknown).
    EXPECT_FALSE(std::isnan(a) || std::isnan(b));
  }
  // add_box_terms(), the buckets' bounds: the same, over odd and even counts.
  for (int t = 0; t < 5000; ++t) {
    const std::size_t n = rng() % 9;
    std::vector<double> lo(n), hi(n), sums(n), scalar(n);
    for (std::size_t i = 0; i < n; ++i) {
      lo[i] = value(rng() % 6 == 0);
      hi[i] = rng() % 2 ? lo[i] : value(rng() % 6 == 0);
      sums[i] = scalar[i] = grid(rng, 0, 3);
    }
    const double q = rng() % 8 == 0 ? static_cast<double>(value(true)) : grid(rng, -3, 3);
    add_box_terms(q, lo.data(), hi.data(), sums.data(), n);
    add_box_terms_scalar(q, lo.data(), hi.data(), scalar.data(), n);
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(sums[i]), std::bit_cast<std::uint64_t>(scalar[i]))
          << t << " box " << i;
      EXPECT_FALSE(std::isnan(sums[i]));
    }
  }
}

// Copies of a point that becomes frequent only later, after the first of
// them are in a tree (in its slot order), make a bucket without varying
// dims when the keys are re-examined: its members must be oldest first
// again, since a search there offers the first k (and the re-placement
// reads the old buckets tree by tree, not in index order).
TEST(BucketedSearch, CopiesKeyedAtALaterExaminationAreTakenOldestFirst) {
  Rng rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  BucketedSearch search(2);
  std::vector<double> pts;
  const int n = 12000;
  for (int i = 0; i < n; ++i) {
    // Up to 4 096 points the copy is rare (1 in 200, never frequent), then
    // every other point: frequent at the examination of 8 192 points.
    const bool copy = i < 4096 ? rng() % 200 == 0 : rng() % 2 == 0;
    const double p[2] = {0.5, copy ? 0.25 : u(rng)};
    pts.insert(pts.end(), p, p + 2);
    search.add(p);
  }
  EXPECT_EQ(search.stats().fewest_varying_dims, 0) << "the copies make a bucket of their own";
  const double q[2] = {0.5, 0.25};
  std::vector<Neighbour> got;
  search.knn(q, 40, got);
  std::vector<std::uint32_t> oldest;
  for (int i = 0; i < n && oldest.size() < 40; ++i) {
    if (pts[2 * i + 1] == 0.25) oldest.push_back(static_cast<std::uint32_t>(i));
  }
  ASSERT_EQ(got.size(), 40u);
  for (std::size_t r = 0; r < got.size(); ++r) {
    EXPECT_EQ(got[r].squared_distance, 0.0);
    EXPECT_EQ(got[r].id, oldest[r]) << "rank " << r;
  }
  EXPECT_LT(oldest[19], 4096u) << "some copies were in a tree before the examination";
}

// The search is the points' only store: every point comes back bit for
// bit, through examinations that re-key the buckets and tree merges,
// signed zeros (a -0.0 where 0.0 is frequent) and NaN included.
TEST(BucketedSearch, GivesEveryPointBackBitForBit) {
  Rng rng(12);
  const int dims = 4;
  BucketedSearch search(dims);
  std::vector<double> pts;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    double p[dims];
    // Early points continuous, later ones mostly at rest in dims 0 and 1:
    // the keys change at a later examination.
    const bool rest = i > 3000 && rng() % 4 != 0;
    p[0] = rest ? 0.0 : grid(rng, -1, 1);
    p[1] = rest ? (rng() % 2 ? 1.0 : -1.0) : grid(rng, -1, 1);
    p[2] = rng() % 50 == 0 ? -0.0 : grid(rng, -2, 2);
    p[3] = rng() % 997 == 0 ? std::numeric_limits<double>::quiet_NaN() : grid(rng, 0, 1);
    if (i % 101 == 0) p[0] = -0.0;
    pts.insert(pts.end(), p, p + dims);
    search.add(p);
  }
  ASSERT_EQ(search.size(), std::size_t(n));
  EXPECT_GT(search.stats().buckets, 1u) << "the rest values must have been keyed";
  double got[dims];
  int negative_zeros = 0;
  for (int i = 0; i < n; ++i) {
    search.point(static_cast<std::uint32_t>(i), got);
    ASSERT_EQ(std::memcmp(got, &pts[std::size_t(i) * dims], sizeof got), 0) << "point " << i;
    for (double v : got) negative_zeros += v == 0 && std::signbit(v);
  }
  EXPECT_GT(negative_zeros, 100);
}

// Queries and points whose squared distances overflow to infinity, or are
// NaN, which no box bound or scan admits: knn still answers with
// min(k, size()) points, those of a brute-force scan ordered by (distance,
// index), a NaN distance after every number. (Before 2026-12-22 it returned
// none, or a point at a NaN distance, and a nearest-neighbour inverse read
// past an empty result: a user profile with sensory bounds of 1e300
// crashed `tooluse run`.)
TEST(BucketedSearch, OverflowingAndNaNDistancesGetTheScansAnswer) {
  Rng rng(77);
  const int dims = 3;
  BucketedSearch search(dims);
  std::vector<std::vector<double>> pts;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3000; ++i) {
    std::vector<double> p(dims);
    for (int j = 0; j < dims; ++j) {
      const auto r = rng() % 100;
      // Frequent values (buckets, infinity among them), ordinary ones,
      // huge ones whose squares overflow against a far query, and NaN.
      p[j] = r < 30   ? 1.0
             : r < 90 ? grid(rng, -1, 1)
             : r < 97 ? grid(rng, -1, 1) * 1e200
             : r < 99 ? inf
                      : nan;
    }
    search.add(p.data());
    pts.push_back(p);
  }
  auto scan_order = [](const Neighbour& a, const Neighbour& b) {
    const bool a_nan = std::isnan(a.squared_distance), b_nan = std::isnan(b.squared_distance);
    if (a_nan != b_nan) return b_nan;
    if (!a_nan && a.squared_distance != b.squared_distance) {
      return a.squared_distance < b.squared_distance;
    }
    return a.id < b.id;
  };
  std::vector<Neighbour> got;
  int short_searches = 0;
  for (int t = 0; t < 300; ++t) {
    std::vector<double> q(dims);
    for (int j = 0; j < dims; ++j) {
      const auto r = rng() % 10;
      q[j] = r < 4 ? grid(rng, -1, 1) : r < 8 ? grid(rng, -1, 1) * 1e200 : r < 9 ? -inf : nan;
    }
    std::vector<Neighbour> all;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      all.push_back({squared_distance(q, pts[i]), static_cast<std::uint32_t>(i)});
    }
    std::sort(all.begin(), all.end(), scan_order);
    for (std::size_t k : {std::size_t{1}, std::size_t{7}, std::size_t{40}}) {
      search.knn(q.data(), k, got);
      ASSERT_EQ(got.size(), k) << t;
      for (std::size_t i = 0; i < k; ++i) {
        ASSERT_EQ(got[i].id, all[i].id) << "query " << t << ", k " << k << ", rank " << i;
        ASSERT_EQ(std::bit_cast<std::uint64_t>(got[i].squared_distance),
                  std::bit_cast<std::uint64_t>(all[i].squared_distance));
      }
      short_searches += !std::isfinite(all[k - 1].squared_distance);
    }
  }
  EXPECT_GT(short_searches, 100) << "queries whose k-th neighbour is at an infinite or NaN distance";
}

}  // namespace
}  // namespace tooluse::learning
