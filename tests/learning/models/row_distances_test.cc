// The nearest-neighbour scans' distances (learning/models/row_distances.h):
// blocks keep the rows bit for bit, the four lanes and the plain C++ kernel
// both give the sum in dim order written out, bit for bit, and a scan offers
// what a row-by-row loop would.
#include "learning/models/row_distances.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace tooluse::learning {
namespace {

using Rng = std::mt19937_64;

// Values that make sums differ when operations are reordered, fused or
// mixed up between rows: wide magnitudes, NaN, infinities (inf - inf is a
// NaN), signed zeros, subnormals, squares that overflow or underflow.
double value(Rng& rng) {
  static const double specials[] = {0.0,
                                    -0.0,
                                    std::numeric_limits<double>::infinity(),
                                    -std::numeric_limits<double>::infinity(),
                                    std::numeric_limits<double>::quiet_NaN(),
                                    std::numeric_limits<double>::denorm_min(),
                                    1e-160,
                                    1e160,
                                    1.7e308,
                                    -1.7e308};
  if (rng() % 10 == 0) return specials[rng() % std::size(specials)];
  const double u = std::uniform_real_distribution<double>(-1, 1)(rng);
  return rng() % 4 == 0 ? u * 1e8 : u;
}

// The sum as docs/model.md §4.2 defines it, for row i.
double written_out(const std::vector<double>& q, const std::vector<double>& rows, std::size_t i) {
  double s = 0;
  for (std::size_t d = 0; d < q.size(); ++d) {
    const double diff = q[d] - rows[i * q.size() + d];
    s = s + diff * diff;
  }
  return s;
}

// A sum's bits, every NaN as one: which NaN a sum of two NaNs gives depends
// on the order of the operands, which a compiler may swap in a + b (GCC 12
// did in written_out() above, giving the other NaN than the kernels), and no
// decision of the search depends on it (a NaN distance is after every
// number, whichever NaN).
std::uint64_t bits(double v) {
  return std::isnan(v) ? 0x7ff8'0000'0000'0000ull : std::bit_cast<std::uint64_t>(v);
}

// `n` rows one after the other, as a blocked buffer.
std::vector<double> blocked(const std::vector<double>& rows, std::size_t n, std::size_t dims) {
  std::vector<double> b(blocked_size(n, dims), 99.0);
  std::copy(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(n * dims), b.begin());
  to_blocks(b.data(), n, dims);
  return b;
}

TEST(RowDistances, BlocksHoldTheRowsAndGiveThemBack) {
  Rng rng(5);
  for (const std::size_t dims : {1, 2, 6, 9, 25}) {
    for (std::size_t n = 0; n < 11; ++n) {
      std::vector<double> rows(n * dims);
      for (double& v : rows) v = value(rng);
      std::vector<double> b = blocked(rows, n, dims);
      ASSERT_EQ(b.size() % (kBlockRows * dims), 0u);
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t d = 0; d < dims; ++d) {
          ASSERT_EQ(std::bit_cast<std::uint64_t>(b[block_offset(i, dims) + d * kBlockRows]),
                    std::bit_cast<std::uint64_t>(rows[i * dims + d]))
              << n << " rows, row " << i << " dim " << d;
        }
      }
      for (std::size_t i = n; i < b.size() / dims; ++i) {
        for (std::size_t d = 0; d < dims; ++d) {
          EXPECT_EQ(b[block_offset(i, dims) + d * kBlockRows], 0.0) << "padding, dim " << d;
        }
      }
      from_blocks(b.data(), n, dims);
      for (std::size_t i = 0; i < n * dims; ++i) {
        ASSERT_EQ(std::bit_cast<std::uint64_t>(b[i]), std::bit_cast<std::uint64_t>(rows[i]));
      }
    }
  }
}

TEST(RowDistances, FourLanesGiveTheBitsOfTheSumInDimOrder) {
  Rng rng(7);
  // Block counts up to the 16 a call takes, dims of the paper's spaces (2,
  // 6, 9, 25) and others; bounds that are numbers, infinite or NaN.
  for (int t = 0; t < 4000; ++t) {
    const std::size_t dims = t % 5 == 0 ? 25 : 1 + rng() % 10;
    const std::size_t count = 1 + rng() % 16, n = count * kBlockRows;
    const double bound = t % 7 == 0   ? std::numeric_limits<double>::infinity()
                         : t % 11 == 0 ? std::numeric_limits<double>::quiet_NaN()
                                       : std::abs(value(rng)) * double(dims);
    std::vector<double> q(dims), rows(n * dims);
    for (double& v : q) v = value(rng);
    for (double& v : rows) v = value(rng);
    const std::vector<double> b = blocked(rows, n, dims);
    // Sentinels after the last output: nothing past it is written.
    std::vector<double> out(n + 1, -1.0), scalar(n + 1, -2.0);
    const std::uint64_t below = squared_distances_below(q.data(), b.data(), count, dims, bound,
                                                        out.data());
    const std::uint64_t scalar_below = squared_distances_below_scalar(
        q.data(), b.data(), count, dims, bound, scalar.data());
    for (std::size_t i = 0; i < n; ++i) {
      const double sum = written_out(q, rows, i);
      ASSERT_EQ(bits(out[i]), bits(sum)) << t << ": row " << i;
      ASSERT_EQ(bits(scalar[i]), bits(sum)) << t << ": row " << i;
      ASSERT_EQ((below >> i) & 1, std::uint64_t(sum < bound)) << t << ": row " << i;
      ASSERT_EQ((scalar_below >> i) & 1, std::uint64_t(sum < bound)) << t << ": row " << i;
    }
    if (n < 64) {
      EXPECT_EQ(below >> n, 0u) << "bits past the rows";
    }
    EXPECT_EQ(out[n], -1.0);
    EXPECT_EQ(scalar[n], -2.0);
  }
}

// The scan makes the decisions of a row-by-row loop that re-reads the limit
// after each offer: with limits that shrink (the search's), that grow (by a
// factor, from the largest double to infinity), that are 0, negative or
// NaN, over any range of rows.
TEST(RowDistances, AScanOffersWhatARowByRowLoopOffers) {
  Rng rng(11);
  for (int t = 0; t < 3000; ++t) {
    const std::size_t dims = 1 + rng() % 9, n = rng() % 200;
    const std::size_t begin = n == 0 ? 0 : rng() % n, end = begin + (n == 0 ? 0 : rng() % (n - begin + 1));
    std::vector<double> q(dims), rows(n * dims);
    for (double& v : q) v = value(rng) * 0.1;
    for (double& v : rows) v = rng() % 3 == 0 ? value(rng) : double(rng() % 4);
    const std::vector<double> b = blocked(rows, n, dims);
    // The limit after each offer: a fixed sequence, drawn per test.
    std::vector<double> limits(end - begin + 1);
    constexpr double kMax = std::numeric_limits<double>::max();
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double l = t % 5 == 0 ? kMax : double(rng() % 40);
    for (double& v : limits) {
      v = l;
      const int kind = int(rng() % 40);
      l = kind < 24  ? l * 0.9
          : kind < 28 ? l * 4
          : kind < 30 ? (l == kMax ? kInf : kMax)
          : kind < 31 ? std::numeric_limits<double>::quiet_NaN()
          : kind < 32 ? 0.0
          : kind < 33 ? -1.0
                      : l;
    }
    std::vector<std::size_t> expected, offered;
    std::size_t k = 0;
    double limit = limits[0];
    for (std::size_t i = begin; i < end; ++i) {
      if (written_out(q, rows, i) < limit) {
        expected.push_back(i);
        limit = limits[++k];
      }
    }
    k = 0;
    offer_rows_within(
        q.data(), b.data(), begin, end, dims, [&] { return limits[k]; },
        [&](std::size_t i, const double* v) {
          for (std::size_t d = 0; d < dims; ++d) {
            ASSERT_EQ(std::bit_cast<std::uint64_t>(v[d * kBlockRows]),
                      std::bit_cast<std::uint64_t>(rows[i * dims + d]));
          }
          offered.push_back(i);
          ++k;
        });
    ASSERT_EQ(offered, expected) << t << ": rows [" << begin << ", " << end << ")";
  }
}

// Which code ran: the comparison above is between two different loops only
// where the machine has AVX2 (every x86-64 since 2013-2015; CI's machines).
TEST(RowDistances, SaysWhetherItRunsTheFourLanes) {
#if defined(__x86_64__)
  EXPECT_EQ(squared_distances_vectorised(), bool(__builtin_cpu_supports("avx2")));
#else
  EXPECT_FALSE(squared_distances_vectorised());
#endif
}

}  // namespace
}  // namespace tooluse::learning
