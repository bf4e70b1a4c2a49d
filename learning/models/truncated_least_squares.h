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

 private:
  std::vector<double> a_;           // the matrix whose columns are orthogonalised
  std::vector<double> v_;           // the accumulated rotations
  std::vector<double> scratch_s2_;  // the squared singular values
};

}  // namespace tooluse::learning
