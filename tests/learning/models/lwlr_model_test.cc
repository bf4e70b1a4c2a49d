#include "learning/models/lwlr_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>

namespace tooluse::learning {
namespace {

SpaceDef box(const std::string& name, int dims, double lo, double hi, bool motor = false) {
  SpaceDef s;
  s.name = name;
  s.motor = motor;
  s.size = dims;
  s.bounds.assign(dims, sim::Interval{lo, hi});
  return s;
}

// --- The fixture of scripts/lwlr-reference (tests/data/lwlr) -------------------------------

// SplitMix64 and the data sets, draw for draw as scripts/lwlr-reference makes them.
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1p-53; }
  double between(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::uint64_t state_;
};

constexpr int kMotor = 12;

struct FixtureSet {
  std::string name, kind;
  std::uint64_t seed = 0;
  int pairs = 0, out = 0, k = 0, queries = 0, goals = 0;
  double sigma = 0;
  std::vector<sim::Interval> bounds;
  std::vector<std::vector<double>> xs, ys, query, goal;
};

double clip(double v, sim::Interval b) { return b.clip(v); }

void make_set(FixtureSet& s) {
  SplitMix g(s.seed);
  std::vector<std::vector<double>> a(s.out), b(s.out);
  for (auto& row : a)
    for (int i = 0; i < kMotor; ++i) row.push_back(g.between(-1, 1) / 4.0);
  for (auto& row : b)
    for (int i = 0; i < kMotor; ++i) row.push_back(g.between(-1, 1) / 4.0);
  s.bounds.assign(kMotor, {-1.0, 1.0});
  if (s.kind == "flat") s.bounds.back() = {0.0, 0.0};
  const auto outcome = [&](const std::vector<double>& m) {
    std::vector<double> y;
    for (int j = 0; j < s.out; ++j) {
      double sum = 0, t = 0;
      for (int i = 0; i < kMotor; ++i) sum += a[j][i] * m[i];
      for (int i = 0; i < kMotor; ++i) t += b[j][i] * (m[i] * m[(i + j + 1) % kMotor]);
      y.push_back(sum + 0.5 * t);
    }
    return y;
  };
  const auto uniform_motor = [&] {
    std::vector<double> m;
    for (const sim::Interval& iv : s.bounds) m.push_back(g.between(iv.min, iv.max));
    return m;
  };
  const int distinct = s.kind == "duplicates" ? s.pairs / 2 : s.pairs;
  const int half = distinct >= 40 ? distinct / 2 : distinct;
  std::vector<std::vector<double>> centres((distinct - half + 19) / 20);
  for (auto& c : centres)
    for (const sim::Interval& iv : s.bounds) c.push_back(g.between(0.8 * iv.min, 0.8 * iv.max));
  std::vector<std::vector<double>> motors;
  for (int p = 0; p < distinct; ++p) {
    if (p < half) {
      motors.push_back(uniform_motor());
      continue;
    }
    const auto& c = centres[(p - half) / 20];
    std::vector<double> m;
    for (int i = 0; i < kMotor; ++i) m.push_back(clip(c[i] + g.between(-0.1, 0.1), s.bounds[i]));
    motors.push_back(m);
  }
  for (int p = 0; p < s.pairs; ++p) {
    const auto& m = motors[s.kind == "duplicates" ? p / 2 : p];
    std::vector<double> y = outcome(m);
    if (s.kind == "duplicates")
      for (double& v : y) v += p % 2 ? 0.05 : 0.0;
    s.xs.push_back(m);
    s.ys.push_back(y);
  }
  for (int q = 0; q < s.queries; ++q) {
    if (q % 3 == 0) {
      s.query.push_back(uniform_motor());
      continue;
    }
    const auto& base = s.xs[static_cast<std::size_t>(g.uniform() * s.pairs)];
    std::vector<double> x;
    for (int i = 0; i < kMotor; ++i)
      x.push_back(clip(base[i] + g.between(-0.05, 0.05), s.bounds[i]));
    s.query.push_back(x);
  }
  for (int q = 0; q < s.goals; ++q) {
    const auto& base = s.ys[static_cast<std::size_t>(g.uniform() * s.pairs)];
    std::vector<double> y;
    for (double v : base) y.push_back(v + g.between(-0.05, 0.05));
    s.goal.push_back(y);
  }
}

using Table = std::vector<std::map<std::string, std::string>>;

Table read_csv(const std::string& name) {
  std::ifstream in(std::string(TOOLUSE_SOURCE_DIR) + "/tests/data/lwlr/" + name);
  EXPECT_TRUE(in) << name;
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string f; std::getline(hs, f, ',');) header.push_back(f);
  Table rows;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    auto& row = rows.emplace_back();
    std::size_t i = 0;
    for (std::string f; std::getline(ls, f, ',') && i < header.size(); ++i) row[header[i]] = f;
  }
  return rows;
}

std::vector<FixtureSet> fixture_sets() {
  std::vector<FixtureSet> sets;
  for (const auto& row : read_csv("sets.csv")) {
    FixtureSet& s = sets.emplace_back();
    s.name = row.at("set");
    s.kind = row.at("kind");
    s.seed = std::stoull(row.at("seed"));
    s.pairs = std::stoi(row.at("pairs"));
    s.out = std::stoi(row.at("outcome_dims"));
    s.k = std::stoi(row.at("k"));
    s.sigma = std::stod(row.at("sigma"));
    s.queries = std::stoi(row.at("queries"));
    s.goals = std::stoi(row.at("goals"));
    make_set(s);
  }
  return sets;
}

LwlrModel fixture_model(const FixtureSet& s) {
  SpaceDef motor = box("motor", kMotor, -1, 1, true);
  motor.bounds = s.bounds;
  LwlrModel model(motor, box("outcome", s.out, -10, 10), /*explore=*/false, s.k, s.sigma);
  for (int p = 0; p < s.pairs; ++p) model.update(s.xs[p], s.ys[p]);
  return model;
}

// Predictions to 1e-9: against the formula in 60 digits everywhere, and
// against explauto's own numbers wherever those are within 1e-10 of it.
// Elsewhere explauto's normal equations have lost digits (up to 7e-4 here:
// the weights of a 12-D neighbourhood at sigma = 0.1 spread over ten orders
// of magnitude), and no other arithmetic reproduces its rounding.
TEST(LwlrModel, ForwardMatchesExplautoOnTheFixture) {
  double worst_exact = 0, worst_explauto = 0;
  int compared = 0, total = 0;
  for (const FixtureSet& s : fixture_sets()) {
    const LwlrModel model = fixture_model(s);
    const Table rows = read_csv("forward_" + s.name + ".csv");
    ASSERT_EQ(static_cast<int>(rows.size()), s.queries) << s.name;
    for (int q = 0; q < s.queries; ++q) {
      const std::vector<double> y = model.forward(s.query[q]);
      double explauto_error = 0, ours_exact = 0, ours_explauto = 0;
      for (int j = 0; j < s.out; ++j) {
        const double exact = std::stod(rows[q].at("exact" + std::to_string(j)));
        const double theirs = std::stod(rows[q].at("explauto" + std::to_string(j)));
        explauto_error = std::max(explauto_error, std::abs(theirs - exact));
        ours_exact = std::max(ours_exact, std::abs(y[j] - exact));
        ours_explauto = std::max(ours_explauto, std::abs(y[j] - theirs));
      }
      EXPECT_LE(ours_exact, 1e-9) << s.name << " query " << q;
      worst_exact = std::max(worst_exact, ours_exact);
      ++total;
      if (explauto_error <= 1e-10) {
        EXPECT_LE(ours_explauto, 1e-9) << s.name << " query " << q;
        worst_explauto = std::max(worst_explauto, ours_explauto);
        ++compared;
      }
    }
  }
  std::cout << "[ lwlr     ] forward: " << total << " queries, largest difference " << worst_exact
            << " to the exact formula; " << compared << " where explauto is exact to 1e-10, "
            << "largest difference " << worst_explauto << " to explauto\n";
  EXPECT_GE(compared, total / 2);  // the comparison with explauto itself is not vacuous
}

// Inverses: the same start as explauto's, always; then the same L-BFGS-B
// on function values that differ in the last bits (the forward test) or,
// where explauto's normal equations lose digits, in more. The gradient is
// a forward difference of step 1e-8, which turns a difference d in f into
// d / 1e-8 in the gradient, so the two runs follow one path only while
// their function values agree closely, and may part to other points after
// that. So the test compares what each run achieves, |f(m*) - goal|^2 in its
// own model, rather than m* (the optimisers are the same, their inputs are
// not), in three kinds of goal:
// - reached: both errors below 1e-12 (m* may differ along the commands
//   that reach the goal: 12 dims for 2 or 6);
// - one path: the errors agree to 1e-6 (relative); then m* agrees to 1e-5;
// - parted: the rest, where neither run is the right one: ours must not be
//   the worse one systematically (a sign test: lower in a third at least).
// Over the fixture the first two are most goals (at least three in four).
TEST(LwlrModel, InverseMatchesExplautoOnTheFixture) {
  int goals = 0, reached = 0, same_path = 0, ours_lower = 0, theirs_lower = 0;
  double worst_dm = 0;
  for (const FixtureSet& s : fixture_sets()) {
    const LwlrModel model = fixture_model(s);
    const Table rows = read_csv("inverse_" + s.name + ".csv");
    ASSERT_EQ(static_cast<int>(rows.size()), s.goals) << s.name;
    std::vector<double> m;
    for (int q = 0; q < s.goals; ++q) {
      EXPECT_EQ(model.nearest_output_pair(s.goal[q]), std::stoul(rows[q].at("start")))
          << s.name << " goal " << q;
      model.optimise(s.goal[q], m);
      const double ours = model.error(m, s.goal[q]);
      const double theirs = std::stod(rows[q].at("error_0151"));
      double dm = 0;
      for (int j = 0; j < kMotor; ++j) {
        // Appended piece by piece: `"m" + std::to_string(j) + ...` makes GCC 12
        // warn (-Wrestrict, a false positive in its inlined string copy).
        std::string key = "m";
        key += std::to_string(j);
        key += "_0151";
        dm = std::max(dm, std::abs(m[j] - std::stod(rows[q].at(key))));
      }
      ++goals;
      if (ours <= 1e-12 && theirs <= 1e-12) {
        ++reached;
      } else if (std::abs(ours - theirs) <= 1e-6 * theirs) {
        ++same_path;
        worst_dm = std::max(worst_dm, dm);
        EXPECT_LE(dm, 1e-5) << s.name << " goal " << q;
      } else {
        (ours < theirs ? ours_lower : theirs_lower)++;
      }
    }
  }
  std::cout << "[ lwlr     ] inverse: " << goals << " goals, " << reached << " reached by both, "
            << same_path << " on explauto's path (m* within " << worst_dm << "), "
            << ours_lower + theirs_lower << " parted (ours lower in " << ours_lower << ")\n";
  EXPECT_GE(4 * (reached + same_path), 3 * goals);
  EXPECT_GE(3 * ours_lower, ours_lower + theirs_lower);
}

// --- Edge cases ------------------------------------------------------------------------

// One neighbour, weight 1: the minimum-norm fit of one row (1, x1) gives
// y1 (1 + x.x1) / (1 + |x1|^2), not y1 (explauto's pseudo-inverse).
TEST(LwlrModel, FewerPairsThanKUseThemAll) {
  LwlrModel one(box("m", 2, -1, 1, true), box("s", 1, -10, 10), false, 10, 0.1);
  one.update(std::vector<double>{0.5, -0.25}, std::vector<double>{2.0});
  const double dot = 1 + 0.3 * 0.5 + 0.1 * -0.25, norm = 1 + 0.25 + 0.0625;
  EXPECT_NEAR(one.forward(std::vector<double>{0.3, 0.1})[0], 2.0 * dot / norm, 1e-15);
  EXPECT_NEAR(one.forward(std::vector<double>{0.5, -0.25})[0], 2.0, 1e-15);
  EXPECT_FALSE(one.answers());  // explauto's bootstrap: fewer than k pairs
}

// Copies of an input are separate rows: at that input the fit is their mean.
TEST(LwlrModel, DuplicateInputsAverage) {
  LwlrModel model(box("m", 2, -1, 1, true), box("s", 1, -10, 10), false, 2, 0.1);
  model.update(std::vector<double>{0.2, 0.2}, std::vector<double>{1.0});
  model.update(std::vector<double>{0.2, 0.2}, std::vector<double>{3.0});
  model.update(std::vector<double>{0.9, 0.9}, std::vector<double>{50.0});  // not among the 2
  EXPECT_NEAR(model.forward(std::vector<double>{0.2, 0.2})[0], 2.0, 1e-14);
}

// All weights underflow to 0: explauto then weighs the neighbours equally,
// an ordinary least-squares fit, exact on a plane.
TEST(LwlrModel, FarQueriesWeighTheNeighboursEqually) {
  LwlrModel model(box("m", 2, -100, 100, true), box("s", 1, -1e3, 1e3), false, 4, 0.1);
  for (auto [a, b] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}})
    model.update(std::vector<double>{a, b}, std::vector<double>{1 + 2 * a - 3 * b});
  EXPECT_NEAR(model.forward(std::vector<double>{40, 30})[0], 1 + 80 - 90, 1e-9);
}

// A dimension of zero width: constant in the data (a column collinear with
// the intercept, which the pseudo-inverse drops), fixed in the inverse, and
// no noise drawn for it.
TEST(LwlrModel, ZeroWidthDimensionIsFixedAndDrawsNoNoise) {
  SpaceDef motor = box("m", 3, -1, 1, true);
  motor.bounds[2] = {0.5, 0.5};
  LwlrModel model(motor, box("s", 1, -10, 10), /*explore=*/true, 3, 1.0);
  model.set_noise_fraction(0.1);
  for (int i = 0; i < 6; ++i) {
    const double a = 0.1 * i, b = 0.05 * i * i;
    model.update(std::vector<double>{a, b, 0.5}, std::vector<double>{a + b});
  }
  EXPECT_NEAR(model.forward(std::vector<double>{0.2, 0.3, 0.5})[0], 0.5, 1e-12);
  std::vector<double> x;
  model.optimise(std::vector<double>{0.7}, x);
  EXPECT_EQ(x[2], 0.5);
  EXPECT_NEAR(model.error(x, std::vector<double>{0.7}), 0.0, 1e-12);
  Random r(7), same(7);
  model.inverse(std::vector<double>{0.7}, r, x);
  same.normal();
  same.normal();  // two dims of nonzero width: two draws
  EXPECT_EQ(r.uniform01(), same.uniform01());
  EXPECT_EQ(x[2], 0.5);
}

// explauto's NonParametric answers only once it holds k pairs and an
// outcome has differed from the one before it; until then a uniform input.
TEST(LwlrModel, InverseIsUniformUntilBootstrapped) {
  LwlrModel model(box("m", 2, 2, 4, true), box("s", 1, -10, 10), true, 2, 0.1);
  Random r(3), same(3);
  std::vector<double> x, expected;
  model.update(std::vector<double>{3, 3}, std::vector<double>{1});
  model.update(std::vector<double>{3.5, 3}, std::vector<double>{1});
  EXPECT_FALSE(model.answers());  // k pairs, one outcome
  model.inverse(std::vector<double>{1}, r, x);
  same.uniform_in(model.input().bounds, expected);
  EXPECT_EQ(x, expected);
  model.update(std::vector<double>{2.5, 3}, std::vector<double>{0});
  EXPECT_TRUE(model.answers());
  model.update(std::vector<double>{2.5, 3}, std::vector<double>{0});
  EXPECT_TRUE(model.answers());  // stays so
}

// The inverse starts from the input of the nearest stored outcome and only
// improves on it when the optimiser accepts steps.
TEST(LwlrModel, InverseReachesALinearTarget) {
  LwlrModel model(box("m", 2, -1, 1, true), box("s", 2, -10, 10), false, 6, 2.0);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const double a = -1 + 0.5 * i, b = -1 + 0.5 * j;
      model.update(std::vector<double>{a, b}, std::vector<double>{a + b, a - b});
    }
  std::vector<double> x;
  model.optimise(std::vector<double>{0.3, 0.1}, x);
  EXPECT_NEAR(x[0], 0.2, 1e-5);
  EXPECT_NEAR(x[1], 0.1, 1e-5);
}

// A goal on a part of the output: only those dimensions are fitted (the
// exploit answer to a test goal in a space within the module's output);
// with every dimension named it is optimise() itself, bit for bit.
TEST(LwlrModel, OptimisesOnAPartOfTheOutput) {
  LwlrModel model(box("m", 2, -1, 1, true), box("s", 2, -10, 10), false, 6, 2.0);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const double a = -1 + 0.5 * i, b = -1 + 0.5 * j;
      model.update(std::vector<double>{a, b}, std::vector<double>{a + b, a - b});
    }
  const std::vector<double> start{0.5, 0.5};
  std::vector<double> x = start;
  const std::vector<int> second{1};
  model.optimise_from(std::vector<double>{0.4}, second, x);
  EXPECT_NEAR(x[0] - x[1], 0.4, 1e-5);  // the second output reached
  EXPECT_GT(std::abs(x[0] + x[1] - 0.3), 0.1);  // the first, not asked, is not 0.3
  std::vector<double> whole, from_start;
  const std::vector<double> goal{0.3, 0.1};
  model.optimise(goal, whole);
  from_start = model.x(model.nearest_output_pair(goal));
  model.optimise_from(goal, {}, from_start);
  EXPECT_EQ(whole, from_start);
}

// The finite-difference probes near the last query reuse its neighbours:
// bit for bit what a search from scratch gives, at the probes 1e-8 away
// and at points further, on 2 000 pairs in 12 dimensions with duplicates.
TEST(LwlrModel, NearbyQueriesGiveWhatASearchGives) {
  const SpaceDef motor = box("m", 12, -1, 1, true);
  LwlrModel cached(motor, box("s", 3, -10, 10), false), fresh(motor, box("s", 3, -10, 10), false);
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> x(12), y(3);
  for (int i = 0; i < 2000; ++i) {
    if (i % 10 != 9) {
      for (double& v : x) v = u(g);
    }  // else a copy of the previous input
    y = {x[0] * x[1], std::sin(3 * x[2]) + x[3], x[4] - x[5] * x[6]};
    cached.update(x, y);
    fresh.update(x, y);
  }
  const std::vector<double> far(12, 5.0);
  auto same_bits = [](const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
  };
  int compared = 0;
  for (int q = 0; q < 50; ++q) {
    std::vector<double> anchor(12);
    for (double& v : anchor) v = 0.5 * u(g);
    cached.forward(anchor);
    for (int j = 0; j < 12; ++j) {
      for (const double step : {1e-8, -1e-8, 1e-4, 0.05}) {
        std::vector<double> probe = anchor;
        probe[j] += step;
        const std::vector<double> a = cached.forward(probe);
        fresh.forward(far);  // its last query far away: a search
        const std::vector<double> b = fresh.forward(probe);
        ASSERT_TRUE(same_bits(a, b)) << "query " << q << " dim " << j << " step " << step;
        cached.forward(anchor);
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 50 * 12 * 4);
}

}  // namespace
}  // namespace tooluse::learning
