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

// predict() is at^T solve(), to rounding, with the rank solve() sees, on a
// rank-deficient system with more columns than rows and on a tall one.
TEST(TruncatedLeastSquares, PredictsWhatTheSolutionPredicts) {
  TruncatedLeastSquares ls;
  std::vector<double> beta, y;
  const std::vector<double> wide{1, 0.5, 0.25, 2, 1, 0.5};  // 2 x 3, rank 1
  const std::vector<double> tall{1, 0, 1, 1, 1, 2, 1, 3};   // 4 x 2, rank 2
  const std::vector<double> b_wide{1, 2, 3, 4, 5, 6};        // 2 x 3
  const std::vector<double> b_tall{1, -1, 2, 0, 4, 1, 8, 3}; // 4 x 2
  struct Case {
    int rows, cols, rhs;
    const std::vector<double>& m;
    const std::vector<double>& b;
    std::vector<double> at;
  };
  for (const Case& c : {Case{2, 3, 3, wide, b_wide, {1, 0.3, -0.7}},
                        Case{4, 2, 2, tall, b_tall, {1, 2.5}}}) {
    const int rank = ls.solve(c.rows, c.cols, c.m.data(), c.rhs, c.b.data(), beta);
    EXPECT_EQ(ls.predict(c.rows, c.cols, c.m.data(), c.rhs, c.b.data(), c.at.data(), y), rank);
    ASSERT_EQ(y.size(), static_cast<std::size_t>(c.rhs));
    for (int k = 0; k < c.rhs; ++k) {
      double expected = 0;
      for (int i = 0; i < c.cols; ++i) expected += c.at[i] * beta[static_cast<std::size_t>(i) * c.rhs + k];
      EXPECT_NEAR(y[k], expected, 1e-12) << c.rows << "x" << c.cols << " column " << k;
    }
  }
}

}  // namespace
}  // namespace tooluse::learning
