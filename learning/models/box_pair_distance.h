#pragma once
// The squared distances from a query to the boxes of a k-d tree node's two
// children at once (learning/models/tight_kd_tree.h keeps both boxes in the
// parent's record, per dim lo0, lo1, hi0, hi1 as float bits), each the full
// sum over the dims in dim order, or a partial sum that already reaches
// `limit` (the terms are non-negative: the full sum would too, and the
// child is pruned either way). The search is bound by memory latency: one
// record read bounds both children, and the two sums run in two lanes.
//
// Both versions compute, per lane, the same IEEE operations in the same
// order, so they give the same sums bit for bit (a test compares them,
// NaN and infinities included); the search's decisions do not depend on
// which one a machine runs.
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace tooluse::learning {

// The squared distance from q to [l, h] in one dim: 0 inside, and 0 when q
// or l is NaN (a bound may only be too small, never too large).
inline double box_term(double q, double l, double h) {
  const double o = std::max(0.0, std::max(l - q, q - h));
  return o * o;
}

inline void box_pair_distances_scalar(const std::uint32_t* box, const double* q, std::size_t dims,
                                      double limit, double& a, double& b) {
  double sa = 0, sb = 0;
  for (std::size_t d = 0; d < dims; ++d, box += 4) {
    sa += box_term(q[d], std::bit_cast<float>(box[0]), std::bit_cast<float>(box[2]));
    sb += box_term(q[d], std::bit_cast<float>(box[1]), std::bit_cast<float>(box[3]));
    if (sa >= limit && sb >= limit) break;
  }
  a = sa;
  b = sb;
}

inline void box_pair_distances(const std::uint32_t* box, const double* q, std::size_t dims,
                               double limit, double& a, double& b) {
#if defined(__SSE2__)
  // box_term() in two lanes: maxpd returns its second operand when either
  // is NaN, std::max(x, y) its first, so the operands are swapped.
  const __m128d zero = _mm_setzero_pd();
  const __m128d lim = _mm_set1_pd(limit);
  __m128d s = zero;
  for (std::size_t d = 0; d < dims; ++d, box += 4) {
    const __m128 f = _mm_loadu_ps(reinterpret_cast<const float*>(box));
    const __m128d l = _mm_cvtps_pd(f);
    const __m128d h = _mm_cvtps_pd(_mm_movehl_ps(f, f));
    const __m128d qd = _mm_set1_pd(q[d]);
    const __m128d o = _mm_max_pd(_mm_max_pd(_mm_sub_pd(qd, h), _mm_sub_pd(l, qd)), zero);
    s = _mm_add_pd(s, _mm_mul_pd(o, o));
    if (_mm_movemask_pd(_mm_cmpge_pd(s, lim)) == 3) break;
  }
  a = _mm_cvtsd_f64(s);
  b = _mm_cvtsd_f64(_mm_unpackhi_pd(s, s));
#else
  box_pair_distances_scalar(box, q, dims, limit, a, b);
#endif
}

}  // namespace tooluse::learning
