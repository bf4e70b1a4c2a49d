// core/huge_block.h, and core::ReallocBuffer's blocks beyond kHugeBlockBytes.
#include "core/huge_block.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <new>

#include "core/realloc_buffer.h"

namespace tooluse::core {
namespace {

bool aligned(const void* p) { return reinterpret_cast<std::uintptr_t>(p) % kHugePageBytes == 0; }

TEST(HugeBlock, MappedAlignedAndGrownWithItsValues) {
  const std::size_t bytes = 3 * kHugePageBytes + 5;
  EXPECT_EQ(huge_block_length(bytes), 4 * kHugePageBytes);
  EXPECT_EQ(huge_block_length(kHugePageBytes), kHugePageBytes);
  auto* p = static_cast<unsigned char*>(map_huge_block(bytes));
  ASSERT_NE(p, nullptr);
  EXPECT_TRUE(aligned(p));
  for (std::size_t i = 0; i < bytes; ++i) p[i] = static_cast<unsigned char>(i * 7);
  // Within the same length: the same block.
  EXPECT_EQ(grow_huge_block(p, bytes, 4 * kHugePageBytes), p);
  auto* q = static_cast<unsigned char*>(grow_huge_block(p, bytes, 9 * kHugePageBytes));
  ASSERT_NE(q, nullptr);
  EXPECT_TRUE(aligned(q));
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < bytes; ++i) wrong += q[i] != static_cast<unsigned char>(i * 7);
  EXPECT_EQ(wrong, 0u);
  q[9 * kHugePageBytes - 1] = 1;  // the new end is writable
  unmap_huge_block(q, 9 * kHugePageBytes);
}

TEST(HugeBlock, ReallocBufferMovesIntoAndGrowsHugeBlocks) {
  ReallocBuffer<std::uint64_t> b;
  const std::size_t n = 3 * kHugeBlockBytes / sizeof(std::uint64_t);  // crosses the threshold
  for (std::uint64_t i = 0; i < n; ++i) b.push_back(i * 2654435761u);
  if (kHugeBlocks) EXPECT_TRUE(aligned(b.data())) << "a block of its own";
  std::size_t wrong = 0;
  for (std::uint64_t i = 0; i < n; ++i) wrong += b[i] != i * 2654435761u;
  EXPECT_EQ(wrong, 0u);
  ReallocBuffer<std::uint64_t> copy(b);
  ReallocBuffer<std::uint64_t> moved(std::move(b));
  EXPECT_EQ(copy.size(), n);
  EXPECT_EQ(std::memcmp(copy.data(), moved.data(), n * sizeof(std::uint64_t)), 0);
  ReallocBuffer<std::uint64_t> small(4, 9);
  small = std::move(moved);  // frees the small block, takes the huge one
  EXPECT_EQ(small.size(), n);
  moved = ReallocBuffer<std::uint64_t>(4, 1);  // a moved-from buffer takes a small one
  EXPECT_EQ(moved[3], 1u);
}

// Sizes whose mapping, alignment included, would wrap around the address
// space are refused before any mapping is made.
TEST(HugeBlock, AbsurdSizesAreRefused) {
  ReallocBuffer<double> b;
  EXPECT_THROW(b.reserve(std::size_t(-1) / sizeof(double)), std::bad_alloc);
  EXPECT_THROW(b.reserve(std::size_t(-1) / 2 / sizeof(double) + 1), std::bad_alloc);
  ReallocBuffer<unsigned char> bytes;
  EXPECT_THROW(bytes.reserve(std::size_t(-1) - 1), std::bad_alloc);
  EXPECT_TRUE(b.empty());
}

}  // namespace
}  // namespace tooluse::core
