// The input store that models reading the same space share
// (learning/models/input_rows.h).
#include "learning/models/input_rows.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "learning/models/nearest_neighbour_model.h"

namespace tooluse::learning {
namespace {

TEST(InputRows, ASharedStoreKeepsARowOnceWhenItsModelsAddItInTurn) {
  InputRows shared(2, true), own(2, false);
  const std::vector<double> a = {0.5, 1}, b = {0.25, 1}, minus_zero = {-0.0, 1}, zero = {0.0, 1};
  EXPECT_EQ(shared.add(a), 0u);
  EXPECT_EQ(shared.add(a), 0u) << "the same bits as the last row";
  EXPECT_EQ(shared.add(b), 1u);
  EXPECT_EQ(shared.add(a), 2u) << "only the last row is reused";
  EXPECT_EQ(shared.add(zero), 3u);
  EXPECT_EQ(shared.add(minus_zero), 4u) << "-0.0 is kept apart from 0.0";
  EXPECT_TRUE(std::signbit(shared.row(4)[0]));
  EXPECT_EQ(shared.rows(), 5u);
  // A store of its own: a row per pair, repeats included.
  EXPECT_EQ(own.add(a), 0u);
  EXPECT_EQ(own.add(a), 1u);
  EXPECT_EQ(own.rows(), 2u);
}

// Two models that read one space and learn in turn, sometimes the same
// input, sometimes not (as under the `chain` rule), give back every input
// as a model with a store of its own does.
TEST(InputRows, ModelsSharingAStoreGiveBackTheirOwnInputs) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  SpaceDef in;
  in.name = "hand";
  in.size = 2;
  in.bounds = {{-1, 1}, {-1, 1}};
  SpaceDef out = in;
  out.name = "stick1";
  auto store = std::make_shared<InputRows>(2, true);
  const TieBreaker oldest{NeighbourTies::oldest, 0};
  NearestNeighbourModel m2(in, out, false, oldest, true, store), m5(in, out, false, oldest, true, store);
  NearestNeighbourModel own2(in, out, false), own5(in, out, false);
  for (int t = 0; t < 2000; ++t) {
    const std::vector<double> x = {u(rng), u(rng)}, y = {u(rng), u(rng)};
    const int who = t % 5;  // 0-2: both learn from this trial; 3: m2 only; 4: m5 only
    if (who != 4) {
      m2.update(x, y);
      own2.update(x, y);
    }
    if (who != 3) {
      const std::vector<double> x5 = who == 4 ? std::vector<double>{u(rng), u(rng)} : x;
      m5.update(x5, y);
      own5.update(x5, y);
    }
  }
  ASSERT_EQ(m2.size(), own2.size());
  ASSERT_EQ(m5.size(), own5.size());
  for (std::size_t i = 0; i < m2.size(); ++i) {
    ASSERT_EQ(m2.x(i)[0], own2.x(i)[0]);
    ASSERT_EQ(m2.x(i)[1], own2.x(i)[1]);
  }
  for (std::size_t i = 0; i < m5.size(); ++i) {
    ASSERT_EQ(m5.x(i)[0], own5.x(i)[0]);
    ASSERT_EQ(m5.x(i)[1], own5.x(i)[1]);
  }
  // The inputs both learnt from are stored once: 1200 trials of both, 400
  // of m2 alone, 400 of m5 alone.
  EXPECT_EQ(store->rows(), 2000u);
}

}  // namespace
}  // namespace tooluse::learning
