#include "learning/experiment/space_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace tooluse::learning {
namespace {

std::int64_t product(const std::vector<int>& cells) {
  std::int64_t p = 1;
  for (int c : cells) p *= c;
  return p;
}

TEST(SpaceGrid, TheDefaultIsAboutTenThousandCellsInAnyDimension) {
  EXPECT_EQ(SpaceGrid::default_cells(1), std::vector<int>{10000});
  EXPECT_EQ(SpaceGrid::default_cells(2), (std::vector<int>{100, 100}));  // the study's
  EXPECT_EQ(SpaceGrid::default_cells(6), (std::vector<int>{5, 5, 5, 5, 4, 4}));  // 10 000
  EXPECT_EQ(SpaceGrid::default_cells(9), (std::vector<int>{3, 3, 3, 3, 3, 3, 3, 2, 2}));
  // At least two cells a dimension: 2^d beyond 13 dimensions.
  EXPECT_EQ(SpaceGrid::default_cells(15), std::vector<int>(15, 2));
  EXPECT_EQ(SpaceGrid::default_cells(25), std::vector<int>(25, 2));
  for (int d = 1; d <= 13; ++d) {
    const std::vector<int> cells = SpaceGrid::default_cells(d);
    ASSERT_EQ(cells.size(), static_cast<std::size_t>(d));
    EXPECT_GE(product(cells), 8192) << d;
    EXPECT_LE(product(cells), 11664) << d;
    EXPECT_LE(*std::max_element(cells.begin(), cells.end()) -
                  *std::min_element(cells.begin(), cells.end()),
              1)
        << d;
  }
}

TEST(SpaceGrid, CellsAreTruncatedLikeTheStudysAndClippedToTheGrid) {
  // A 2-D grid over [-2, 2]^2 of 100 x 100 is the study's object grid.
  SpaceGrid g("plane", {100, 100}, {{-2, 2}, {-2, 2}});
  EXPECT_EQ(g.total(), 10000);
  EXPECT_EQ(g.cell(0, -2.0), 0);
  EXPECT_EQ(g.cell(0, 0.0), 50);
  EXPECT_EQ(g.cell(0, 0.039), 50);
  EXPECT_EQ(g.cell(0, 2.0), 99);
  EXPECT_EQ(g.cell(1, -7.0), 0);
}

TEST(SpaceGrid, CountsEachCellOnceCumulatively) {
  SpaceGrid g("two", {4, 2}, {{0, 1}, {-1, 1}});
  EXPECT_EQ(g.total(), 8);
  const std::vector<std::vector<double>> points = {
      {0.1, -0.5}, {0.2, -0.9}, {0.1, 0.5}, {0.99, 0.99}, {1.5, 3.0}, {0.8, 0.1}};
  const std::vector<int> after = {1, 1, 2, 3, 3, 3};  // the 5th and 6th: cell (3, 1) again
  for (std::size_t i = 0; i < points.size(); ++i) {
    g.observe(points[i]);
    EXPECT_EQ(g.cells(), after[i]) << i;
  }
}

TEST(SpaceGrid, ALargeGridCountsInAHashSetAlike) {
  // 2^30 cells: too many for a bitmap; the same counts as a small grid of
  // the same points would give.
  std::vector<int> cells(30, 2);
  std::vector<sim::Interval> bounds(30, {-1, 1});
  SpaceGrid big("big", cells, bounds);
  EXPECT_EQ(big.total(), std::int64_t(1) << 30);
  std::vector<double> p(30, -0.5);
  big.observe(p);
  big.observe(p);
  p[29] = 0.5;
  big.observe(p);
  p[0] = 0.7;
  big.observe(p);
  EXPECT_EQ(big.cells(), 3);
}

}  // namespace
}  // namespace tooluse::learning
