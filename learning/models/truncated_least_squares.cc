#include "learning/models/truncated_least_squares.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tooluse::learning {

namespace {

// Rotates columns p and q of the n x c column-major matrix `x` (and of `v`,
// c2 columns of length nv) until they are orthogonal; returns whether it
// rotated. The standard Hestenes step (Golub & Van Loan, §8.6.3).
bool rotate(double* x, int n, double* v, int nv, int p, int q) {
  double* xp = x + static_cast<std::ptrdiff_t>(p) * n;
  double* xq = x + static_cast<std::ptrdiff_t>(q) * n;
  double alpha = 0, beta = 0, gamma = 0;
  for (int i = 0; i < n; ++i) {
    alpha += xp[i] * xp[i];
    beta += xq[i] * xq[i];
    gamma += xp[i] * xq[i];
  }
  if (gamma == 0 || std::abs(gamma) <= std::numeric_limits<double>::epsilon() * std::sqrt(alpha) *
                                           std::sqrt(beta)) {
    return false;
  }
  const double zeta = (beta - alpha) / (2 * gamma);
  const double t = std::copysign(1.0, zeta) / (std::abs(zeta) + std::sqrt(1 + zeta * zeta));
  const double c = 1 / std::sqrt(1 + t * t);
  const double s = c * t;
  for (int i = 0; i < n; ++i) {
    const double a = xp[i], b = xq[i];
    xp[i] = c * a - s * b;
    xq[i] = s * a + c * b;
  }
  double* vp = v + static_cast<std::ptrdiff_t>(p) * nv;
  double* vq = v + static_cast<std::ptrdiff_t>(q) * nv;
  for (int i = 0; i < nv; ++i) {
    const double a = vp[i], b = vq[i];
    vp[i] = c * a - s * b;
    vq[i] = s * a + c * b;
  }
  return true;
}

}  // namespace

int TruncatedLeastSquares::solve(int rows, int cols, const double* m, int rhs, const double* b,
                                 std::vector<double>& beta) {
  // Orthogonalise the columns of M (rows >= cols) or of M^T (rows < cols),
  // whichever has fewer: X V = C with C's columns orthogonal, |c_j| = sigma_j.
  //   M:   M = (C S^-1) S V^T, so pinv(M) B = sum_j v_j (c_j^T B) / sigma_j^2
  //   M^T: M = V S (C S^-1)^T, so pinv(M) B = sum_j c_j (v_j^T B) / sigma_j^2
  const bool transposed = rows < cols;
  const int n = transposed ? cols : rows;  // column length
  const int c = transposed ? rows : cols;  // columns
  a_.resize(static_cast<std::size_t>(n) * c);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const double x = m[static_cast<std::ptrdiff_t>(i) * cols + j];
      if (transposed)
        a_[static_cast<std::size_t>(i) * n + j] = x;  // column i of M^T
      else
        a_[static_cast<std::size_t>(j) * n + i] = x;  // column j of M
    }
  }
  v_.assign(static_cast<std::size_t>(c) * c, 0.0);
  for (int j = 0; j < c; ++j) v_[static_cast<std::size_t>(j) * c + j] = 1.0;
  // Cyclic sweeps until a sweep rotates nothing; Jacobi converges
  // quadratically, so the cap is never reached on finite input.
  for (int sweep = 0; sweep < 60; ++sweep) {
    bool rotated = false;
    for (int p = 0; p + 1 < c; ++p) {
      for (int q = p + 1; q < c; ++q) rotated |= rotate(a_.data(), n, v_.data(), c, p, q);
    }
    if (!rotated) break;
  }
  double max_s2 = 0;
  std::vector<double>& s2 = scratch_s2_;
  s2.assign(static_cast<std::size_t>(c), 0.0);
  for (int j = 0; j < c; ++j) {
    const double* cj = a_.data() + static_cast<std::ptrdiff_t>(j) * n;
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += cj[i] * cj[i];
    s2[j] = sum;
    max_s2 = std::max(max_s2, sum);
  }
  beta.assign(static_cast<std::size_t>(cols) * rhs, 0.0);
  int kept = 0;
  for (int j = 0; j < c; ++j) {
    if (!(s2[j] > kCutoff * max_s2)) continue;
    ++kept;
    const double* cj = a_.data() + static_cast<std::ptrdiff_t>(j) * n;
    const double* vj = v_.data() + static_cast<std::ptrdiff_t>(j) * c;
    // The projection of B on the left singular direction (times sigma_j),
    // spread over the right one (times sigma_j): / sigma_j^2 in all.
    const double* left = transposed ? vj : cj;   // length rows
    const double* right = transposed ? cj : vj;  // length cols
    for (int r = 0; r < rhs; ++r) {
      double proj = 0;
      for (int i = 0; i < rows; ++i) proj += left[i] * b[static_cast<std::ptrdiff_t>(i) * rhs + r];
      proj /= s2[j];
      for (int i = 0; i < cols; ++i) beta[static_cast<std::size_t>(i) * rhs + r] += right[i] * proj;
    }
  }
  return kept;
}

}  // namespace tooluse::learning
