// The nearest-neighbour scans' distances (learning/models/row_distances.h):
// four lanes give the one-row-a-step sums bit for bit, and both are the sum
// in dim order written out.
#include "learning/models/row_distances.h"

#include <gtest/gtest.h>

#include <bit>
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

// The sum as SPEC §4.2 defines it, for row i.
double written_out(const std::vector<double>& q, const std::vector<double>& rows, std::size_t i) {
  double s = 0;
  for (std::size_t d = 0; d < q.size(); ++d) {
    const double diff = q[d] - rows[i * q.size() + d];
    s = s + diff * diff;
  }
  return s;
}

TEST(RowDistances, FourLanesGiveTheBitsOfTheSumInDimOrder) {
  Rng rng(7);
  // Row counts around multiples of four (the lanes' remainder), dims of the
  // paper's spaces (2, 6, 9, 25) and others.
  for (int t = 0; t < 4000; ++t) {
    const std::size_t dims = t % 5 == 0 ? 25 : 1 + rng() % 10;
    const std::size_t n = rng() % 14;
    std::vector<double> q(dims), rows(n * dims);
    for (double& v : q) v = value(rng);
    for (double& v : rows) v = value(rng);
    // Sentinels after the last row and the last output: nothing past n is
    // read into a result or written.
    rows.push_back(std::numeric_limits<double>::quiet_NaN());
    std::vector<double> out(n + 1, -1.0), scalar(n + 1, -2.0);
    squared_distances(q.data(), rows.data(), n, dims, out.data());
    squared_distances_scalar(q.data(), rows.data(), n, dims, scalar.data());
    for (std::size_t i = 0; i < n; ++i) {
      const auto expected = std::bit_cast<std::uint64_t>(written_out(q, rows, i));
      ASSERT_EQ(std::bit_cast<std::uint64_t>(out[i]), expected) << t << ": row " << i;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(scalar[i]), expected) << t << ": row " << i;
    }
    EXPECT_EQ(out[n], -1.0);
    EXPECT_EQ(scalar[n], -2.0);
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
