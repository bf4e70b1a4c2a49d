#include "learning/models/neighbour_ties.h"

#include <map>
#include <numeric>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"

namespace tooluse::learning {
namespace {

using Ids = std::vector<std::uint32_t>;

Ids range(std::uint32_t from, std::uint32_t to) {
  Ids v(to - from);
  std::iota(v.begin(), v.end(), from);
  return v;
}

TEST(NeighbourTies, OldestTakesTheFirstCopy) {
  const TieBreaker t(NeighbourTies::oldest, 7);
  const Ids copies = {3, 9, 250, 400};
  for (std::size_t size : {401u, 1000u, 5000u}) EXPECT_EQ(t.choose(copies, size, 0), 3u);
}

TEST(NeighbourTies, ASingleCopyIsTheAnswerUnderEitherRule) {
  const TieBreaker t(NeighbourTies::rebuild, 7);
  for (std::size_t size : {1u, 199u, 201u, 5000u}) EXPECT_EQ(t.choose(Ids{0}, size, 4), 0u);
}

// The main k-d tree holds the points stored before the last rebuild, at
// 200, 400, ... points: the choice is one of them, fixed until the next
// rebuild, and uniform over the rebuilds.
TEST(NeighbourTies, RebuildChoosesAmongTheRebuiltCopiesFixedUntilTheNextRebuild) {
  const TieBreaker t(NeighbourTies::rebuild, 11);
  const Ids copies = range(0, 1000);  // every point a copy of one value
  std::map<std::uint32_t, int> counts;
  for (std::size_t rebuilt = 200; rebuilt <= 200 * 400; rebuilt += 200) {
    // Sizes rebuilt+1 .. rebuilt+200 share the main tree of `rebuilt` points.
    const std::uint32_t chosen = t.choose(copies, rebuilt + 1, 0);
    EXPECT_EQ(t.choose(copies, rebuilt + 200, 0), chosen);
    EXPECT_EQ(t.choose(copies, rebuilt + 117, 0), chosen);
    EXPECT_LT(chosen, std::min<std::size_t>(rebuilt, copies.size()));  // never a newest point
    ++counts[chosen];
  }
  // 400 rebuilds spread over up to 1000 copies: many different ones, none
  // dominant (under `oldest` a single copy takes all 400).
  EXPECT_GT(counts.size(), 250u);
  for (const auto& [id, n] : counts) EXPECT_LT(n, 8) << id;
}

TEST(NeighbourTies, RebuildIsUniformOverTheRebuiltCopies) {
  // 4 copies, all in the main tree; over many values and rebuilds each is
  // chosen about a quarter of the time.
  const Ids copies = {10, 20, 30, 40};
  std::array<int, 4> counts{};
  int n = 0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const TieBreaker t(NeighbourTies::rebuild, seed);
    for (std::uint32_t value = 0; value < 40; ++value) {
      for (std::size_t size = 201; size < 4000; size += 200) {
        const std::uint32_t c = t.choose(copies, size, value);
        ++counts[c / 10 - 1];
        ++n;
      }
    }
  }
  for (int c : counts) EXPECT_NEAR(c / double(n), 0.25, 0.01);
}

TEST(NeighbourTies, RebuildCopiesOnlyAmongTheNewestAreChosenAnewAtEveryInsertion) {
  const TieBreaker t(NeighbourTies::rebuild, 5);
  // Before the first rebuild (at most 200 points) every point is newest.
  const Ids copies = {2, 50, 120, 180};
  std::set<std::uint32_t> chosen;
  for (std::size_t size = 181; size <= 200; ++size) chosen.insert(t.choose(copies, size, 3));
  EXPECT_EQ(chosen.size(), 4u);
  // A value whose copies all arrived after the last rebuild (at 400).
  const Ids late = {405, 410, 499};
  std::set<std::uint32_t> late_chosen;
  for (std::size_t size = 500; size <= 560; ++size) {
    const std::uint32_t c = t.choose(late, size, 9);
    EXPECT_TRUE(c == 405 || c == 410 || c == 499);
    late_chosen.insert(c);
  }
  EXPECT_EQ(late_chosen.size(), 3u);
  // Once a copy is in the main tree, the newest copies lose the tie.
  const Ids mixed = {150, 450, 460, 470};
  for (std::size_t size = 401; size <= 600; ++size) EXPECT_EQ(t.choose(mixed, size, 1), 150u);
}

TEST(NeighbourTies, RebuildIsDeterministicAndDependsOnTheSeedAndTheValue) {
  const Ids copies = range(0, 300);
  const TieBreaker a(NeighbourTies::rebuild, 1), again(NeighbourTies::rebuild, 1),
      other(NeighbourTies::rebuild, 2);
  int differ_seed = 0, differ_value = 0;
  for (std::size_t size = 201; size < 20000; size += 200) {
    EXPECT_EQ(a.choose(copies, size, 0), again.choose(copies, size, 0));
    differ_seed += a.choose(copies, size, 0) != other.choose(copies, size, 0);
    differ_value += a.choose(copies, size, 0) != a.choose(copies, size, 1);
  }
  EXPECT_GT(differ_seed, 80);
  EXPECT_GT(differ_value, 80);
}

TEST(NeighbourTies, Names) {
  EXPECT_EQ(parse_neighbour_ties("rebuild"), NeighbourTies::rebuild);
  EXPECT_EQ(to_string(NeighbourTies::oldest), "oldest");
  try {
    parse_neighbour_ties("newest");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "unknown neighbour tie rule 'newest' (known: oldest, rebuild)");
  }
}

}  // namespace
}  // namespace tooluse::learning
