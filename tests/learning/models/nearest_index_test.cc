#include "learning/models/nearest_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "learning/models/space.h"

namespace tooluse::learning {
namespace {

// Brute force over every insertion in order: strictly nearer replaces, so
// the oldest of equally near points wins.
std::vector<Neighbour> brute_knn(const std::vector<std::vector<double>>& pts,
                                 const std::vector<double>& q, int k, bool dedup) {
  std::vector<Neighbour> all;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (dedup) {
      bool seen = false;
      for (std::size_t j = 0; j < i && !seen; ++j) seen = pts[j] == pts[i];
      if (seen) continue;
    }
    all.push_back({squared_distance(q, pts[i]), static_cast<std::uint32_t>(i)});
  }
  std::sort(all.begin(), all.end(), [](const Neighbour& a, const Neighbour& b) {
    return a.squared_distance < b.squared_distance ||
           (a.squared_distance == b.squared_distance && a.id < b.id);
  });
  if (static_cast<int>(all.size()) > k) all.resize(k);
  return all;
}

// Integer-grid coordinates make exact ties between distinct points common
// (the distances are exact), and a small grid makes duplicates common.
struct Case {
  int dims;
  int points;
  int grid;
  bool dedup;
};

class NearestIndexVsBruteForce : public ::testing::TestWithParam<Case> {};

TEST_P(NearestIndexVsBruteForce, NearestAndKnnMatchTiesIncluded) {
  const Case c = GetParam();
  std::mt19937_64 rng(1234 + c.dims * 7 + c.points);
  std::uniform_int_distribution<int> coord(0, c.grid);
  NearestIndex index(c.dims, c.dedup);
  std::vector<std::vector<double>> pts;
  std::vector<Neighbour> got;
  int ties_seen = 0;
  for (int i = 0; i < c.points; ++i) {
    std::vector<double> p(c.dims);
    // Half of the points at one "rest" value, as in S_Object.
    if (i % 2 == 0) {
      std::fill(p.begin(), p.end(), 1.0);
    } else {
      for (double& v : p) v = coord(rng);
    }
    pts.push_back(p);
    EXPECT_EQ(index.add(p), static_cast<std::uint32_t>(i));
    // Query often early (the tail and the first trees), less often later.
    if (i < 200 || i % 97 == 0) {
      std::vector<double> q(c.dims);
      for (double& v : q) v = coord(rng) + (i % 3 == 0 ? 0.5 : 0.0);
      const auto want = brute_knn(pts, q, 12, c.dedup);
      const Neighbour n = index.nearest(q);
      EXPECT_EQ(n.id, want[0].id) << "query at size " << i + 1;
      EXPECT_EQ(n.squared_distance, want[0].squared_distance);
      index.knn(q, 12, got);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t j = 0; j < got.size(); ++j) {
        EXPECT_EQ(got[j].id, want[j].id) << "rank " << j << " at size " << i + 1;
      }
      if (want.size() > 1 && want[0].squared_distance == want[1].squared_distance) ++ties_seen;
    }
  }
  EXPECT_GT(ties_seen, 0) << "the data must exercise the tie rule";
  if (c.dedup) {
    EXPECT_LT(index.distinct(), index.size());
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, NearestIndexVsBruteForce,
                         ::testing::Values(Case{2, 3000, 6, true}, Case{2, 2000, 6, false},
                                           Case{3, 2500, 4, true}, Case{6, 9000, 3, true},
                                           Case{6, 2000, 3, false}, Case{9, 6000, 2, true},
                                           Case{12, 3000, 2, true}, Case{25, 2500, 1, true}));

TEST(NearestIndex, ContinuousDataManyRebuilds) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0, 1);
  NearestIndex index(6, true);
  std::vector<std::vector<double>> pts;
  for (int i = 0; i < 20000; ++i) {
    std::vector<double> p(6);
    for (double& v : p) v = g(rng);
    pts.push_back(p);
    index.add(p);
  }
  for (int t = 0; t < 50; ++t) {
    std::vector<double> q(6);
    for (double& v : q) v = 2 * g(rng);
    EXPECT_EQ(index.nearest(q).id, brute_knn(pts, q, 1, false)[0].id);
  }
}

TEST(NearestIndex, SurvivesMove) {
  NearestIndex a(2, true);
  a.add(std::vector<double>{0, 0});
  a.add(std::vector<double>{1, 1});
  NearestIndex b = std::move(a);
  b.add(std::vector<double>{2, 2});
  EXPECT_EQ(b.nearest(std::vector<double>{1.9, 1.9}).id, 2u);
  EXPECT_EQ(b.nearest(std::vector<double>{0.5, 0.5}).id, 0u);  // a tie: the oldest
}

// A query equal to a stored point is answered from the hash: the same
// answer as the search, at distance exactly 0, the first of its copies,
// -0.0 matching 0.0; a query that only nearly equals one is searched.
TEST(NearestIndex, AQueryEqualToAStoredPointIsThatPoint) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-1, 1);
  NearestIndex index(3, true);
  std::vector<std::vector<double>> pts;
  for (int i = 0; i < 3000; ++i) {
    std::vector<double> p = {u(rng), i % 3 == 0 ? 0.0 : u(rng), u(rng)};
    if (i > 0 && i % 10 == 0) p = pts[rng() % pts.size()];  // a copy
    pts.push_back(p);
    index.add(p);
  }
  for (int t = 0; t < 500; ++t) {
    const std::size_t i = rng() % pts.size();
    std::vector<double> q = pts[i];
    if (q[1] == 0) q[1] = -0.0;
    const Neighbour n = index.nearest(q);
    EXPECT_EQ(n.squared_distance, 0.0);
    EXPECT_FALSE(std::signbit(n.squared_distance));
    const std::size_t first = static_cast<std::size_t>(
        std::find(pts.begin(), pts.end(), pts[i]) - pts.begin());
    EXPECT_EQ(n.id, first) << "the oldest copy";
    q[0] = std::nextafter(q[0], 2.0);  // not stored: searched
    const auto want = brute_knn(pts, q, 1, true)[0];
    EXPECT_EQ(index.nearest(q).id, want.id);
    EXPECT_GT(index.nearest(q).squared_distance, 0.0);
  }
}

// Squared differences below 2^-1075 round to 0, so a point that differs
// from the query by 1e-170 ties with it at distance 0, and the oldest of
// the tie wins, as in a brute-force scan: the hash must not answer then.
TEST(NearestIndex, AnUnderflowingTieAtZeroGoesToTheOldest) {
  NearestIndex index(2, true);
  index.add(std::vector<double>{0.0, 1.0});
  index.add(std::vector<double>{1e-170, 1.0});
  const std::vector<double> q = {1e-170, 1.0};
  EXPECT_EQ(squared_distance(q, std::vector<double>{0.0, 1.0}), 0.0);
  EXPECT_EQ(index.nearest(q).id, 0u);
  EXPECT_EQ(index.nearest(q).squared_distance, 0.0);
  // Values of ordinary size: the hash answers, and agrees.
  NearestIndex plain(2, true);
  plain.add(std::vector<double>{0.0, 1.0});
  plain.add(std::vector<double>{1e-3, 1.0});
  EXPECT_EQ(plain.nearest(std::vector<double>{1e-3, 1.0}).id, 1u);
}

TEST(NearestIndex, KeepsTheIdOfEveryCopyOnRequest) {
  NearestIndex kept(2, true, true), plain(2, true);
  const std::vector<std::vector<double>> pts = {{0, 1.2}, {1, 1}, {0, 1.2}, {0, 1.2}, {1, 1}, {-0.0, 1.2}};
  for (const auto& p : pts) {
    kept.add(p);
    plain.add(p);
  }
  EXPECT_EQ(kept.distinct(), 2u);
  const Neighbour n = kept.nearest_distinct(std::vector<double>{0.1, 1.2});
  EXPECT_EQ(n.id, 0u);  // the distinct index of (0, 1.2)
  const auto copies = kept.copies(n.id);
  EXPECT_EQ(std::vector<std::uint32_t>(copies.begin(), copies.end()),
            (std::vector<std::uint32_t>{0, 2, 3, 5}));  // -0.0 is the same point
  const auto other = kept.copies(1);
  EXPECT_EQ(std::vector<std::uint32_t>(other.begin(), other.end()),
            (std::vector<std::uint32_t>{1, 4}));
  // Without keep_copies: only the first id, and the same answers otherwise.
  const auto first = plain.copies(0);
  EXPECT_EQ(std::vector<std::uint32_t>(first.begin(), first.end()), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(plain.nearest(std::vector<double>{0.9, 1}).id, kept.nearest(std::vector<double>{0.9, 1}).id);
}

// A query far enough that every squared distance overflows (what a profile
// with sensory bounds of 1e300 made, before such bounds were refused) is
// answered as a scan answers it: every point at infinity, the oldest
// first. It used to read the first of an empty result.
TEST(NearestIndex, AQueryWhoseSquaresOverflowGetsTheOldestPoint) {
  const double inf = std::numeric_limits<double>::infinity();
  for (bool dedup : {false, true}) {
    NearestIndex index(2, dedup);
    for (int i = 0; i < 600; ++i) index.add(std::vector<double>{0.25 * (i % 40), 1.0 * (i % 3)});
    const std::vector<double> far = {1e200, -1e200};
    const Neighbour n = index.nearest(far);
    EXPECT_EQ(n.id, 0u) << dedup;
    EXPECT_EQ(n.squared_distance, inf);
    EXPECT_EQ(index.nearest_distinct(far).id, 0u);
    std::vector<Neighbour> got;
    index.knn(far, 3, got);
    ASSERT_EQ(got.size(), 3u);
    EXPECT_EQ(got[0].id, 0u);
    EXPECT_EQ(got[1].id, 1u);
    EXPECT_EQ(got[2].id, 2u);
  }
}

}  // namespace
}  // namespace tooluse::learning
