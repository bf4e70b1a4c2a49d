#include "learning/models/row_distances.h"

#include <algorithm>
#include <cassert>
#include <vector>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define TOOLUSE_ROW_DISTANCES_AVX2 1
#endif

namespace tooluse::learning {

namespace {

// Block by block, each through a copy: a block's values take the memory
// its rows take one after the other (the last block's padding after them).
template <bool kToBlocks>
void transpose_blocks(double* rows, std::size_t n, std::size_t dims) {
  std::vector<double> held(kBlockRows * dims);
  for (std::size_t first = 0; first < n; first += kBlockRows) {
    double* block = rows + first * dims;
    const std::size_t m = std::min(kBlockRows, n - first);
    std::copy_n(block, kBlockRows * dims, held.data());
    if (kToBlocks) {
      std::fill_n(block, kBlockRows * dims, 0.0);
      for (std::size_t r = 0; r < m; ++r) {
        for (std::size_t d = 0; d < dims; ++d) block[d * kBlockRows + r] = held[r * dims + d];
      }
    } else {
      for (std::size_t r = 0; r < m; ++r) {
        for (std::size_t d = 0; d < dims; ++d) block[r * dims + d] = held[d * kBlockRows + r];
      }
    }
  }
}

}  // namespace

void to_blocks(double* rows, std::size_t n, std::size_t dims) {
  // The last block's padding is read by the copy before it is written.
  transpose_blocks<true>(rows, n, dims);
}

void from_blocks(double* rows, std::size_t n, std::size_t dims) {
  transpose_blocks<false>(rows, n, dims);
}

std::uint64_t squared_distances_below_scalar(const double* q, const double* blocks,
                                             std::size_t count, std::size_t dims, double bound,
                                             double* out) {
  assert(count * kBlockRows <= 64);
  std::uint64_t below = 0;
  for (std::size_t b = 0; b < count; ++b) {
    // The block's four rows side by side, each its own chain of additions
    // in dim order (as the vector lanes are): four chains advance together.
    const double* p = blocks + b * kBlockRows * dims;
    double s[kBlockRows] = {0, 0, 0, 0};
    for (std::size_t d = 0; d < dims; ++d, p += kBlockRows) {
      for (std::size_t l = 0; l < kBlockRows; ++l) {
        const double diff = q[d] - p[l];
        s[l] += diff * diff;
      }
    }
    for (std::size_t l = 0; l < kBlockRows; ++l) {
      out[b * kBlockRows + l] = s[l];
      below |= std::uint64_t(s[l] < bound) << (b * kBlockRows + l);
    }
  }
  return below;
}

#if defined(TOOLUSE_ROW_DISTANCES_AVX2)
namespace {

// Lane l holds row 4b + l of block b. No multiply-add is fused
// (-ffp-contract=off, and the intrinsics name each operation); the
// comparison is ordered (false for a NaN), as `<` is.
__attribute__((target("avx2"))) std::uint64_t squared_distances_below_avx2(
    const double* q, const double* blocks, std::size_t count, std::size_t dims, double bound,
    double* out) {
  assert(count * kBlockRows <= 64);
  const __m256d limit = _mm256_set1_pd(bound);
  std::uint64_t below = 0;
  for (std::size_t b = 0; b < count; ++b) {
    const double* p = blocks + b * kBlockRows * dims;
    __m256d s = _mm256_setzero_pd();
    for (std::size_t d = 0; d < dims; ++d) {
      const __m256d diff = _mm256_sub_pd(_mm256_set1_pd(q[d]), _mm256_loadu_pd(p + d * kBlockRows));
      s = _mm256_add_pd(s, _mm256_mul_pd(diff, diff));
    }
    _mm256_storeu_pd(out + b * kBlockRows, s);
    below |= std::uint64_t(_mm256_movemask_pd(_mm256_cmp_pd(s, limit, _CMP_LT_OQ)))
             << (b * kBlockRows);
  }
  return below;
}

bool has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
}

}  // namespace
#endif

std::uint64_t squared_distances_below(const double* q, const double* blocks, std::size_t count,
                                      std::size_t dims, double bound, double* out) {
#if defined(TOOLUSE_ROW_DISTANCES_AVX2)
  if (has_avx2()) return squared_distances_below_avx2(q, blocks, count, dims, bound, out);
#endif
  return squared_distances_below_scalar(q, blocks, count, dims, bound, out);
}

bool squared_distances_vectorised() {
#if defined(TOOLUSE_ROW_DISTANCES_AVX2)
  return has_avx2();
#else
  return false;
#endif
}

}  // namespace tooluse::learning
