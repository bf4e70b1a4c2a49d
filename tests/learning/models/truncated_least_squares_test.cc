#include "learning/models/truncated_least_squares.h"

#include <gtest/gtest.h>

namespace tooluse::learning {
namespace {

// More rows than columns, full rank: the least-squares solution.
TEST(TruncatedLeastSquares, SolvesAnOverdeterminedSystem) {
  // Rows (1, t) for t = 0..3, b = 1 + 2t + (+-0.1): beta = (1, 2) exactly
  // since the perturbations are orthogonal to both columns.
  const std::vector<double> m{1, 0, 1, 1, 1, 2, 1, 3};
  const std::vector<double> b{1.1, 2.9, 4.9, 7.1};
  TruncatedLeastSquares ls;
  std::vector<double> beta;
  EXPECT_EQ(ls.solve(4, 2, m.data(), 1, b.data(), beta), 2);
  EXPECT_NEAR(beta[0], 1.0, 1e-14);
  EXPECT_NEAR(beta[1], 2.0, 1e-14);
}

// Fewer rows than columns: the minimum-norm solution, pinv(M) b = M^T (M M^T)^-1 b.
TEST(TruncatedLeastSquares, TakesTheMinimumNormSolution) {
  const std::vector<double> m{1, 2, 2};  // one row
  const std::vector<double> b{9, 18};    // two right-hand sides
  TruncatedLeastSquares ls;
  std::vector<double> beta;
  EXPECT_EQ(ls.solve(1, 3, m.data(), 2, b.data(), beta), 1);
  const std::vector<double> expected{1, 2, 2, 4, 2, 4};  // (1,2,2)^T (9,18) / 9
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(beta[i], expected[i], 1e-14) << i;
}

// A singular value with sigma^2 <= 1e-15 sigma_max^2 is dropped, as numpy's
// pinv drops it from (WX)^T WX; one just above is kept.
TEST(TruncatedLeastSquares, DropsWhatNumpysCutoffDrops) {
  TruncatedLeastSquares ls;
  std::vector<double> beta;
  const std::vector<double> dropped{1, 0, 0, 1e-8};  // sigma^2 ratio 1e-16
  const std::vector<double> b{1, 1};
  EXPECT_EQ(ls.solve(2, 2, dropped.data(), 1, b.data(), beta), 1);
  EXPECT_EQ(beta[1], 0.0);
  const std::vector<double> kept{1, 0, 0, 1e-7};  // ratio 1e-14
  EXPECT_EQ(ls.solve(2, 2, kept.data(), 1, b.data(), beta), 2);
  EXPECT_NEAR(beta[1], 1e7, 1e-3);
}

}  // namespace
}  // namespace tooluse::learning
