#pragma once
// Squared distances from a query to many rows at once, the nearest-neighbour
// search's inner loop (the leaves of learning/models/tight_kd_tree.h and the
// tails of learning/models/bucketed_search.h scan their rows with it).
//
// The rows are stored in blocks of four (kBlockRows): block b holds rows
// 4b to 4b + 3, dim by dim, the four rows' values of a dim side by side.
// Row i's value in dim d is at rows[block_offset(i, dims) + d * kBlockRows].
// A block takes the memory the same four rows take one after the other,
// so a buffer of rows goes from one layout to the other in place
// (to_blocks(), from_blocks()); a last block of fewer rows is padded.
//
// A squared distance is the sum over d < dims, in dim order, of
// (q[d] - row[d])^2, starting from 0: the same IEEE operations in the same
// order as the scalar loop, so the same bits. Where the machine has AVX2
// (checked once, at run time: the build stays for any x86-64), a block is
// computed a step, one row in each lane, each dim's four values one load. A
// row's sum is a chain of dependent additions that the compiler may not
// reorder; in four lanes, four rows' chains advance together. With the
// rows one after the other, as before 2026-12-24, each lane's value was a
// load of its own and a shuffle into place: `BM_SquaredDistances` 1.1 ->
// 0.6 ns a 6-D row in cache, and in trials at 300 000 iterations, whose
// scans also wait on memory, H1 -6 %, H0-GB -12 %, H0-TR -10 %
// (docs/benchmarks.md, 2026-12-24).
#include <bit>
#include <cstddef>
#include <cstdint>

namespace tooluse::learning {

inline constexpr std::size_t kBlockRows = 4;

// Where row i's values start: dim d is at that plus d * kBlockRows.
inline std::size_t block_offset(std::size_t i, std::size_t dims) {
  return (i & ~(kBlockRows - 1)) * dims + (i & (kBlockRows - 1));
}
// The values n rows take in blocks: whole blocks, the last one padded.
inline std::size_t blocked_size(std::size_t n, std::size_t dims) {
  return (n + kBlockRows - 1) / kBlockRows * kBlockRows * dims;
}

// In place, in a buffer of blocked_size(n, dims) values: the n rows one
// after the other at its front into blocks (padding lanes set to 0), and
// back (the rows then at the front, one after the other).
void to_blocks(double* rows, std::size_t n, std::size_t dims);
void from_blocks(double* rows, std::size_t n, std::size_t dims);

// The squared distances of the 4 * count rows of the `count` blocks at
// `blocks` (count at most 16) into out[0, 4 * count); bit r of the result is
// set when out[r] < bound (false for a NaN).
std::uint64_t squared_distances_below(const double* q, const double* blocks, std::size_t count,
                                      std::size_t dims, double bound, double* out);

// The same in plain C++, each row's sum in its own variable, on every
// machine (tests compare the two).
std::uint64_t squared_distances_below_scalar(const double* q, const double* blocks,
                                             std::size_t count, std::size_t dims, double bound,
                                             double* out);

// Whether squared_distances_below() runs the four-lane code on this machine.
bool squared_distances_vectorised();

// A scan of rows [begin, end) of a blocked buffer: calls offer(i, values)
// for each row i whose squared distance is below limit(), in row order,
// limit() re-read after each offer, so that every decision is the one a
// row-by-row loop makes; `values` is where row i's values start (stride
// kBlockRows). The distances are computed first, kScanChunk rows at a
// time, with the rows below the limit the chunk began with marked: a
// row not marked is not below a limit that has since shrunk, and the
// marks are dropped for a limit that grew.
inline constexpr std::size_t kScanChunk = 64;
template <class Limit, class Offer>
void offer_rows_within(const double* q, const double* rows, std::size_t begin, std::size_t end,
                       std::size_t dims, Limit&& limit, Offer&& offer) {
  double bound = limit();
  double s[kScanChunk];
  for (std::size_t base = begin & ~(kBlockRows - 1); base < end; base += kScanChunk) {
    const std::size_t m = end - base < kScanChunk ? end - base : kScanChunk;  // rows [base, base + m)
    std::uint64_t in_range = m == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << m) - 1;
    if (begin > base) in_range &= ~std::uint64_t(0) << (begin - base);
    const double marked_under = bound;
    std::uint64_t marked =
        squared_distances_below(q, rows + base * dims, (m + kBlockRows - 1) / kBlockRows, dims,
                                bound, s) &
        in_range;
    while (marked != 0) {
      const int j = std::countr_zero(marked);
      marked &= marked - 1;
      if (s[j] < bound) {
        offer(base + std::size_t(j), rows + block_offset(base + std::size_t(j), dims));
        bound = limit();
        // A limit above the one the rows were marked under (the search's
        // only shrink, but for one step: from the largest double to
        // infinity, when its k-th distance nears the largest double; a
        // caller's may do anything): every row after this one is compared
        // again.
        if (bound > marked_under) marked = in_range & (~std::uint64_t(0) << j << 1);
      }
    }
  }
}

}  // namespace tooluse::learning
