#pragma once
// Squared distances from a query to axis-aligned boxes, the lower bounds by
// which the nearest-neighbour search prunes (learning/models/bucketed_search.h,
// learning/models/tight_kd_tree.h), in two vector lanes where the machine
// has them (SSE2, every x86-64). Each lane computes the same IEEE
// operations in the same order as the scalar code, so the results are the
// scalar ones bit for bit (a test compares them, NaN and infinities
// included), and the search's decisions do not depend on which version a
// machine runs.
//
// box_pair_distances(): the boxes of a k-d tree node's two children at once
// (the tree keeps both in the parent's record, per dim lo0, lo1, hi0, hi1 as
// float bits), each the full sum over the dims in dim order, or a partial
// sum that already reaches `limit` (the terms are non-negative: the full sum
// would too, and the child is pruned either way). The search is bound by
// memory latency: one record read bounds both children.
//
// add_box_terms(): one dim's terms of many boxes (the buckets' boxes,
// stored dim-major), two boxes a step.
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

#if defined(__SSE2__)
// box_term() in two lanes: maxpd returns its second operand when either is
// NaN, std::max(x, y) its first, so the operands are swapped.
inline __m128d box_terms(__m128d q, __m128d l, __m128d h) {
  const __m128d o = _mm_max_pd(_mm_max_pd(_mm_sub_pd(q, h), _mm_sub_pd(l, q)), _mm_setzero_pd());
  return _mm_mul_pd(o, o);
}
#endif

// sums[i] += box_term(q, lo[i], hi[i]) for i < n.
inline void add_box_terms_scalar(double q, const double* lo, const double* hi, double* sums,
                                 std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) sums[i] += box_term(q, lo[i], hi[i]);
}

inline void add_box_terms(double q, const double* lo, const double* hi, double* sums,
                          std::size_t n) {
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128d qd = _mm_set1_pd(q);
  for (; i + 1 < n; i += 2) {
    const __m128d t = box_terms(qd, _mm_loadu_pd(lo + i), _mm_loadu_pd(hi + i));
    _mm_storeu_pd(sums + i, _mm_add_pd(_mm_loadu_pd(sums + i), t));
  }
#endif
  add_box_terms_scalar(q, lo + i, hi + i, sums + i, n - i);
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
  const __m128d lim = _mm_set1_pd(limit);
  __m128d s = _mm_setzero_pd();
  for (std::size_t d = 0; d < dims; ++d, box += 4) {
    const __m128 f = _mm_loadu_ps(reinterpret_cast<const float*>(box));
    const __m128d l = _mm_cvtps_pd(f);
    const __m128d h = _mm_cvtps_pd(_mm_movehl_ps(f, f));
    s = _mm_add_pd(s, box_terms(_mm_set1_pd(q[d]), l, h));
    if (_mm_movemask_pd(_mm_cmpge_pd(s, lim)) == 3) break;
  }
  a = _mm_cvtsd_f64(s);
  b = _mm_cvtsd_f64(_mm_unpackhi_pd(s, s));
#else
  box_pair_distances_scalar(box, q, dims, limit, a, b);
#endif
}

}  // namespace tooluse::learning
