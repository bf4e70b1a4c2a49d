#pragma once
// The minimum-norm least-squares solution of M beta = B with numpy's
// pseudo-inverse cutoff, as explauto's LWLR takes it (learning/models/lwlr_model.h):
// explauto computes pinv((WX)^T WX) (WX)^T, which in exact arithmetic is
// pinv(WX), numpy dropping the singular values s of (WX)^T WX with
// s <= 1e-15 max(s), that is those sigma of WX with sigma^2 <= 1e-15 sigma_max^2.
//
// Computed from the singular values of M itself (one-sided Jacobi, Hestenes),
// not from the normal equations: explauto's product squares the condition
// number, and with sigma = 0.1 in a 12-D motor space of width 2 most of its
// neighbourhoods have weights spread over ten orders of magnitude, where the
// normal equations lose every digit (docs/model.md §4.8). Jacobi rather
// than LAPACK: a few dozen lines, deterministic, and accurate for the small
// singular values, which decide which directions the cutoff keeps; the
// matrices are at most k x (d+1) (10 x 13 in the study).
#include <vector>

namespace tooluse::learning {

class TruncatedLeastSquares {
 public:
  // numpy.linalg.pinv's default rcond, applied to the squared singular values.
  static constexpr double kCutoff = 1e-15;

  // `m`: rows x cols, row-major; `b`: rows x rhs, row-major. Writes beta
  // (cols x rhs, row-major) into `beta`. Returns the number of singular
  // values kept (the rank the cutoff saw). Reuses its buffers between calls.
  int solve(int rows, int cols, const double* m, int rhs, const double* b,
            std::vector<double>& beta);

  // at^T beta (`at`: cols values) into y (rhs values) without forming beta:
  // the weights z = at^T pinv(M) over the rows first, then y = z^T B. A
  // prediction needs only this, and for many right-hand sides (93 outcome
  // columns in the IROS 2016 scene) it costs rows x rhs products instead of
  // rank x (rows + cols) x rhs. Returns the rank kept, as solve().
  int predict(int rows, int cols, const double* m, int rhs, const double* b, const double* at,
              std::vector<double>& y);

 private:
  // The Jacobi decomposition of M into a_ (orthogonalised columns), v_
  // (rotations) and scratch_s2_; returns the rank the cutoff keeps.
  int decompose(int rows, int cols, const double* m);
  // The singular directions of pair j: left (length rows), right (length cols).
  const double* left(int j) const;
  const double* right(int j) const;
  bool kept(int j) const { return scratch_s2_[j] > kCutoff * max_s2_; }

  int rows_ = 0, cols_ = 0, n_ = 0, c_ = 0;
  bool transposed_ = false;
  double max_s2_ = 0;
  std::vector<double> z_;           // predict()'s row weights
  std::vector<double> a_;           // the matrix whose columns are orthogonalised
  std::vector<double> v_;           // the accumulated rotations
  std::vector<double> scratch_s2_;  // the squared singular values
};

}  // namespace tooluse::learning
