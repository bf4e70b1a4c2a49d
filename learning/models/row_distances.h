#pragma once
// Squared distances from a query to many rows at once, the nearest-neighbour
// search's inner loop (the leaves of learning/models/tight_kd_tree.h and the
// tails of learning/models/bucketed_search.h scan their rows with it).
//
// out[i] is the sum over d < dims, in dim order, of (q[d] - row_i[d])^2,
// starting from 0: the same IEEE operations in the same order as the scalar
// loop, so the same bits. Where the machine has AVX2 (checked once, at run
// time: the build stays for any x86-64), four rows are computed a step, one
// in each lane of the same operations. A row's sum is a chain of dependent
// additions that the compiler may not reorder, so it could only work
// inside a row (as before 2026-12-22, whatever -march); in four lanes, four
// rows' chains advance together: `BM_SquaredDistances` 1.6 -> 1.1 ns a 6-D
// row in cache, and in a trial, whose scans also wait on memory, H1 -3 %,
// H0-GB -7 % (docs/benchmarks.md, 2026-12-22).
#include <cstddef>

namespace tooluse::learning {

// Rows are `dims` consecutive values each, row i at rows + i * dims.
void squared_distances(const double* q, const double* rows, std::size_t n, std::size_t dims,
                       double* out);

// The one-row-a-step loop, on every machine (tests compare the two).
void squared_distances_scalar(const double* q, const double* rows, std::size_t n,
                              std::size_t dims, double* out);

// Whether squared_distances() runs the four-lane code on this machine.
bool squared_distances_vectorised();

// A scan of n rows: calls offer(i, row_i) for each row whose squared
// distance is below limit(), in row order, limit() re-read after each
// offer, so that every decision is the one a row-by-row loop makes. The
// distances are computed first, kScanChunk rows at a time.
inline constexpr std::size_t kScanChunk = 64;
template <class Limit, class Offer>
void offer_rows_within(const double* q, const double* rows, std::size_t n, std::size_t dims,
                       Limit&& limit, Offer&& offer) {
  double bound = limit();
  double s[kScanChunk];
  for (std::size_t i = 0; i < n; i += kScanChunk) {
    const std::size_t m = n - i < kScanChunk ? n - i : kScanChunk;
    const double* p = rows + i * dims;
    squared_distances(q, p, m, dims, s);
    for (std::size_t j = 0; j < m; ++j) {
      if (s[j] < bound) {
        offer(i + j, p + j * dims);
        bound = limit();
      }
    }
  }
}

}  // namespace tooluse::learning
