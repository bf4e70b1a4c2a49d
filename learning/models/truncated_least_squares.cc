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

int TruncatedLeastSquares::decompose(int rows, int cols, const double* m) {
  // Orthogonalise the columns of M (rows >= cols) or of M^T (rows < cols),
  // whichever has fewer: X V = C with C's columns orthogonal, |c_j| = sigma_j.
  //   M:   M = (C S^-1) S V^T, so pinv(M) B = sum_j v_j (c_j^T B) / sigma_j^2
  //   M^T: M = V S (C S^-1)^T, so pinv(M) B = sum_j c_j (v_j^T B) / sigma_j^2
  rows_ = rows;
  cols_ = cols;
  transposed_ = rows < cols;
  const int n = n_ = transposed_ ? cols : rows;  // column length
  const int c = c_ = transposed_ ? rows : cols;  // columns
  a_.resize(static_cast<std::size_t>(n) * c);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const double x = m[static_cast<std::ptrdiff_t>(i) * cols + j];
      if (transposed_)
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
  max_s2_ = 0;
  std::vector<double>& s2 = scratch_s2_;
  s2.assign(static_cast<std::size_t>(c), 0.0);
  for (int j = 0; j < c; ++j) {
    const double* cj = a_.data() + static_cast<std::ptrdiff_t>(j) * n;
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += cj[i] * cj[i];
    s2[j] = sum;
    max_s2_ = std::max(max_s2_, sum);
  }
  int rank = 0;
  for (int j = 0; j < c; ++j) rank += kept(j) ? 1 : 0;
  return rank;
}

const double* TruncatedLeastSquares::left(int j) const {
  return transposed_ ? v_.data() + static_cast<std::ptrdiff_t>(j) * c_
                     : a_.data() + static_cast<std::ptrdiff_t>(j) * n_;
}

const double* TruncatedLeastSquares::right(int j) const {
  return transposed_ ? a_.data() + static_cast<std::ptrdiff_t>(j) * n_
                     : v_.data() + static_cast<std::ptrdiff_t>(j) * c_;
}

int TruncatedLeastSquares::solve(int rows, int cols, const double* m, int rhs, const double* b,
                                 std::vector<double>& beta) {
  const int rank = decompose(rows, cols, m);
  beta.assign(static_cast<std::size_t>(cols) * rhs, 0.0);
  for (int j = 0; j < c_; ++j) {
    if (!kept(j)) continue;
    // The projection of B on the left singular direction (times sigma_j),
    // spread over the right one (times sigma_j): / sigma_j^2 in all.
    const double* l = left(j);
    const double* r = right(j);
    for (int k = 0; k < rhs; ++k) {
      double proj = 0;
      for (int i = 0; i < rows; ++i) proj += l[i] * b[static_cast<std::ptrdiff_t>(i) * rhs + k];
      proj /= scratch_s2_[j];
      for (int i = 0; i < cols; ++i) beta[static_cast<std::size_t>(i) * rhs + k] += r[i] * proj;
    }
  }
  return rank;
}

int TruncatedLeastSquares::predict(int rows, int cols, const double* m, int rhs, const double* b,
                                   const double* at, std::vector<double>& y) {
  const int rank = decompose(rows, cols, m);
  // z = at^T pinv(M) = sum_j (at . right_j) left_j^T / sigma_j^2.
  z_.assign(static_cast<std::size_t>(rows), 0.0);
  for (int j = 0; j < c_; ++j) {
    if (!kept(j)) continue;
    const double* l = left(j);
    const double* r = right(j);
    double along = 0;
    for (int i = 0; i < cols; ++i) along += at[i] * r[i];
    along /= scratch_s2_[j];
    for (int i = 0; i < rows; ++i) z_[i] += along * l[i];
  }
  y.assign(static_cast<std::size_t>(rhs), 0.0);
  for (int i = 0; i < rows; ++i) {
    const double* bi = b + static_cast<std::ptrdiff_t>(i) * rhs;
    for (int k = 0; k < rhs; ++k) y[k] += z_[i] * bi[k];
  }
  return rank;
}

}  // namespace tooluse::learning
