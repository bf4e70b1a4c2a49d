#include "learning/models/row_distances.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define TOOLUSE_ROW_DISTANCES_AVX2 1
#endif

namespace tooluse::learning {

void squared_distances_scalar(const double* q, const double* rows, std::size_t n,
                              std::size_t dims, double* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const double* p = rows + i * dims;
    double s = 0;
    for (std::size_t d = 0; d < dims; ++d) {
      const double diff = q[d] - p[d];
      s += diff * diff;
    }
    out[i] = s;
  }
}

#if defined(TOOLUSE_ROW_DISTANCES_AVX2)
namespace {

// Lane l holds row i + l. The lanes' values of a dim are four loads a row
// apart (the rows stay as they are stored: nothing is transposed in
// memory). No multiply-add is fused (-ffp-contract=off, and the
// intrinsics name each operation).
__attribute__((target("avx2"))) void squared_distances_avx2(const double* q, const double* rows,
                                                            std::size_t n, std::size_t dims,
                                                            double* out) {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const double* p = rows + i * dims;
    __m256d s = _mm256_setzero_pd();
    for (std::size_t d = 0; d < dims; ++d) {
      const __m256d v = _mm256_set_pd(p[3 * dims + d], p[2 * dims + d], p[dims + d], p[d]);
      const __m256d diff = _mm256_sub_pd(_mm256_set1_pd(q[d]), v);
      s = _mm256_add_pd(s, _mm256_mul_pd(diff, diff));
    }
    _mm256_storeu_pd(out + i, s);
  }
  squared_distances_scalar(q, rows + i * dims, n - i, dims, out + i);
}

bool has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
}

}  // namespace
#endif

void squared_distances(const double* q, const double* rows, std::size_t n, std::size_t dims,
                       double* out) {
#if defined(TOOLUSE_ROW_DISTANCES_AVX2)
  if (has_avx2()) {
    squared_distances_avx2(q, rows, n, dims, out);
    return;
  }
#endif
  squared_distances_scalar(q, rows, n, dims, out);
}

bool squared_distances_vectorised() {
#if defined(TOOLUSE_ROW_DISTANCES_AVX2)
  return has_avx2();
#else
  return false;
#endif
}

}  // namespace tooluse::learning
