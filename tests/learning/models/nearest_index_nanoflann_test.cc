// NearestIndex against nanoflann 1.4's exact k-d tree on the same points and
// queries: the project's own search (README, "Layout") must find the same
// neighbours as the library it replaced. Ties aside: nanoflann orders equally
// near points arbitrarily, so what is compared is the sorted squared
// distances of the k nearest, which are the same whichever of the tied points
// each search keeps.
//
// Bit for bit, not within a tolerance: both sum (query - point)^2 in
// dimension order (learning/models/space.h, nanoflann's L2_Simple_Adaptor;
// tests/learning/models/nanoflann_rows.h), so equal neighbours have equal
// distances to the last bit, and any difference is a different neighbour.
#include "learning/models/nearest_index.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <ostream>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "learning/experiment/trial.h"
#include "learning/models/random.h"
#include "learning/models/space.h"
#include "sim/sensory.h"
#include "tests/learning/models/nanoflann_rows.h"

namespace tooluse::learning {
namespace {

// Points as rows, in insertion order, and the queries to ask of them.
struct Data {
  int dims = 0;
  std::vector<double> rows;  // count x dims, insertion order
  std::vector<std::vector<double>> queries;
  std::size_t count() const { return rows.size() / static_cast<std::size_t>(dims); }
  std::span<const double> row(std::size_t i) const {
    return {rows.data() + i * static_cast<std::size_t>(dims), static_cast<std::size_t>(dims)};
  }
};

// What the index holds: every insertion, or (deduplicate) the first copy of
// each distinct point, as NearestIndex counts them (-0.0 equals 0.0 there
// and in std::vector's ordering alike).
std::vector<double> indexed_rows(const Data& d, bool deduplicate) {
  if (!deduplicate) return d.rows;
  std::set<std::vector<double>> seen;
  std::vector<double> out;
  for (std::size_t i = 0; i < d.count(); ++i) {
    const auto r = d.row(i);
    if (seen.emplace(r.begin(), r.end()).second) out.insert(out.end(), r.begin(), r.end());
  }
  return out;
}

// Queries of three kinds, a third each: uniform in `box` (as goals are
// drawn), stored points themselves (distance 0, and copies tie there), and
// stored points moved by a few ulps in one dim (near ties, and cells cut
// right at the query).
void add_queries(Data& d, const std::vector<sim::Interval>& box, int n, std::uint64_t seed) {
  Random random(seed);
  std::vector<double> q;
  for (int i = 0; i < n; ++i) {
    if (i % 3 == 0) {
      random.uniform_in(box, q);
    } else {
      const auto r = d.row(static_cast<std::size_t>(random.index(static_cast<int>(d.count()))));
      q.assign(r.begin(), r.end());
      if (i % 3 == 2) {
        double& v = q[static_cast<std::size_t>(random.index(d.dims))];
        for (int step = 0; step < 4; ++step) v = std::nextafter(v, 10.0);
      }
    }
    d.queries.push_back(q);
  }
}

struct Agreement {
  int compared = 0;     // (query, k) pairs
  int disagreeing = 0;  // of which the distances (or our ids) disagreed
  int with_ties = 0;    // k = 10 answers holding two equal distances
  std::string first;    // the first disagreement, described
};

// Each query at k = 1 and k = 10: our knn()'s squared distances (already
// sorted: it orders by distance, then id) against nanoflann's, sorted; our
// ids must be distinct and each at the distance reported for it.
Agreement compare(const Data& d, bool deduplicate, const std::vector<double>& theirs_rows) {
  NearestIndex ours(d.dims, deduplicate);
  for (std::size_t i = 0; i < d.count(); ++i) ours.add(d.row(i));
  const NanoflannRows theirs(theirs_rows, d.dims);
  Agreement a;
  std::vector<Neighbour> got;
  std::vector<std::uint32_t> their_ids;
  std::vector<double> want;
  for (std::size_t qi = 0; qi < d.queries.size(); ++qi) {
    const std::vector<double>& q = d.queries[qi];
    for (int k : {1, 10}) {
      ++a.compared;
      ours.knn(q, k, got);
      theirs.knn(q, static_cast<std::size_t>(k), their_ids, want);
      std::sort(want.begin(), want.end());
      std::vector<double> ours_d;
      std::set<std::uint32_t> ids;
      bool consistent = true;
      for (const Neighbour& n : got) {
        ours_d.push_back(n.squared_distance);
        consistent = consistent && ids.insert(n.id).second &&
                     squared_distance(q, d.row(n.id)) == n.squared_distance;
      }
      if (k == 10 && std::adjacent_find(ours_d.begin(), ours_d.end()) != ours_d.end()) {
        ++a.with_ties;
      }
      if (ours_d == want && consistent) continue;
      if (a.disagreeing++ > 0) continue;
      std::ostringstream s;
      s.precision(17);
      s << "query " << qi << ", k = " << k << (consistent ? "" : ", ids inconsistent") << ": ours";
      for (double v : ours_d) s << ' ' << v;
      s << "; nanoflann's";
      for (double v : want) s << ' ' << v;
      a.first = s.str();
    }
  }
  return a;
}

// Ties are expected where the index holds copies: with every copy counted,
// a query at a copied point has them all at distance 0.
void expect_agreement(const Data& d, bool deduplicate) {
  const std::vector<double> rows = indexed_rows(d, deduplicate);
  const Agreement a = compare(d, deduplicate, rows);
  EXPECT_EQ(a.compared, 2 * static_cast<int>(d.queries.size()));
  EXPECT_EQ(a.disagreeing, 0) << a.first;
  if (rows.size() > indexed_rows(d, true).size()) {
    EXPECT_GT(a.with_ties, 0) << "copies must make ties";
  }
}

// Random data: uniform in [-1,1]^dims, one point in eight a copy of an
// earlier one (with copies counted, k-NN sees ties at every copied point).
Data random_data(int dims, int count, std::uint64_t seed) {
  Random random(seed);
  Data d;
  d.dims = dims;
  for (int i = 0; i < count; ++i) {
    if (i > 0 && i % 8 == 0) {
      const auto r = d.row(static_cast<std::size_t>(random.index(i)));
      const std::vector<double> copy(r.begin(), r.end());
      d.rows.insert(d.rows.end(), copy.begin(), copy.end());
    } else {
      for (int j = 0; j < dims; ++j) d.rows.push_back(random.uniform(-1, 1));
    }
  }
  add_queries(d, std::vector<sim::Interval>(static_cast<std::size_t>(dims), {-1.2, 1.2}), 1500,
              seed + 1);
  return d;
}

class RandomData : public ::testing::TestWithParam<int> {};

TEST_P(RandomData, SameDistancesAsNanoflann) {
  const Data d = random_data(GetParam(), 3000, 11 + static_cast<std::uint64_t>(GetParam()));
  for (bool deduplicate : {false, true}) {
    SCOPED_TRACE(deduplicate ? "deduplicated" : "every copy");
    expect_agreement(d, deduplicate);
  }
}

INSTANTIATE_TEST_SUITE_P(Dims, RandomData, ::testing::Values(2, 6, 12, 25));

// The study's data: the outcomes of a short trial (20 000 iterations) in one
// of its sensory spaces, where many values are exact and shared (the gripper
// at +-1, the sticks and the sphere at rest, values clipped to a bound), and
// in the spaces of the sticks and the sphere most outcomes are copies of the
// rest position; queried at uniform goals of the space (as an inverse is)
// and at and near its outcomes.
struct StudyCase {
  const char* condition;
  const char* space;
};
void PrintTo(const StudyCase& c, std::ostream* os) { *os << c.condition << ' ' << c.space; }

// One trial per condition for the whole binary: its sensory vectors, flat.
struct TrialOutcomes {
  sim::SensoryLayout layout;
  std::vector<std::vector<double>> sensory;
};

const TrialOutcomes& trial_outcomes(const std::string& condition) {
  static std::map<std::string, TrialOutcomes> cache;
  if (auto it = cache.find(condition); it != cache.end()) return it->second;
  TrialConfig config;
  config.condition = condition;
  config.iterations = 20000;
  config.seed = 1;
  Trial trial(config);
  TrialOutcomes o{trial.environment().layout(), {}};
  while (!trial.finished()) {
    trial.step();
    o.sensory.push_back(trial.last().sensory);
  }
  return cache.emplace(condition, std::move(o)).first->second;
}

Data study_data(const StudyCase& c) {
  const TrialOutcomes& o = trial_outcomes(c.condition);
  const SpaceDef space = sensory_space(o.layout, c.space);
  Data d;
  d.dims = space.size;
  for (const std::vector<double>& s : o.sensory) {
    for (int j : space.columns()) d.rows.push_back(s[static_cast<std::size_t>(j)]);
  }
  add_queries(d, space.bounds, 1000, 5);
  return d;
}

// Whether some dim holds one value in at least half of the points.
bool has_a_shared_value(const Data& d) {
  for (int j = 0; j < d.dims; ++j) {
    std::map<double, std::size_t> counts;
    for (std::size_t i = 0; i < d.count(); ++i) {
      if (2 * ++counts[d.row(i)[static_cast<std::size_t>(j)]] >= d.count()) return true;
    }
  }
  return false;
}

class StudyData : public ::testing::TestWithParam<StudyCase> {};

TEST_P(StudyData, SameDistancesAsNanoflann) {
  const Data d = study_data(GetParam());
  EXPECT_TRUE(has_a_shared_value(d)) << "the data must have the study's exact values";
  for (bool deduplicate : {false, true}) {
    SCOPED_TRACE(deduplicate ? "deduplicated" : "every copy");
    expect_agreement(d, deduplicate);
  }
}

INSTANTIATE_TEST_SUITE_P(Spaces, StudyData,
                         ::testing::Values(StudyCase{"H0-GB", "sensory"}, StudyCase{"H1", "hand"},
                                           StudyCase{"H1", "stick1"}, StudyCase{"H1", "stick2"},
                                           StudyCase{"H1", "object"}),
                         [](const ::testing::TestParamInfo<StudyCase>& info) {
                           std::string name =
                               std::string(info.param.condition) + "_" + info.param.space;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// The comparison sees a wrong neighbour: against a nanoflann tree without
// the first point (nor its copies), the queries at that point must disagree.
TEST(NearestIndexNanoflann, TheComparisonCanFail) {
  Data d = random_data(6, 500, 3);
  const std::vector<double> first(d.row(0).begin(), d.row(0).end());
  d.queries.assign(1, first);
  std::vector<double> without_first;
  for (std::size_t i = 0; i < d.count(); ++i) {
    const auto r = d.row(i);
    if (!std::equal(r.begin(), r.end(), first.begin())) {
      without_first.insert(without_first.end(), r.begin(), r.end());
    }
  }
  const Agreement a = compare(d, false, without_first);
  EXPECT_EQ(a.compared, 2);
  EXPECT_EQ(a.disagreeing, 2) << "k = 1 and k = 10 must both miss the point at distance 0";
}

}  // namespace
}  // namespace tooluse::learning
