// core::ReallocBuffer: a growing array that keeps its values through growth
// (realloc), copies and moves, and grows without copying a mapped block.
#include "core/realloc_buffer.h"

#include <gtest/gtest.h>

#include <malloc.h>

#include <cstdint>
#include <fstream>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

namespace tooluse::core {
namespace {

TEST(ReallocBuffer, KeepsEveryValueThroughGrowthCopiesAndMoves) {
  ReallocBuffer<double> b;
  EXPECT_TRUE(b.empty());
  std::vector<double> expected;
  for (int i = 0; i < 100000; ++i) {
    const double v = i * 0.5 - 7;
    if (i % 3 == 0) {
      b.push_back(v);
      expected.push_back(v);
    } else {
      const double two[2] = {v, -v};
      b.append(two, 2);
      expected.insert(expected.end(), two, two + 2);
    }
  }
  ASSERT_EQ(b.size(), expected.size());
  EXPECT_GE(b.capacity(), b.size());
  EXPECT_TRUE(std::equal(b.begin(), b.end(), expected.begin()));
  EXPECT_EQ(b.back(), expected.back());

  // A value of the buffer itself, appended as it grows (std::vector allows it).
  ReallocBuffer<double> own;
  own.push_back(1.5);
  for (int i = 0; i < 20; ++i) own.push_back(own[0]);
  own.resize(200, own[3]);
  EXPECT_EQ(own.size(), 200u);
  for (double v : own) ASSERT_EQ(v, 1.5);

  const ReallocBuffer<double> copy = b;  // a copy of its own
  b[0] = 42;
  EXPECT_EQ(copy[0], expected[0]);
  EXPECT_TRUE(std::equal(copy.begin(), copy.end(), expected.begin()));

  ReallocBuffer<double> moved = std::move(b);
  EXPECT_EQ(moved[0], 42);
  EXPECT_EQ(moved.size(), expected.size());
  EXPECT_TRUE(b.empty());  // NOLINT(bugprone-use-after-move): moved from is empty
  EXPECT_EQ(b.data(), nullptr);

  moved.resize(10, 0.0);
  EXPECT_EQ(moved.size(), 10u);
  moved.resize(13, 2.5);
  EXPECT_EQ(moved[9], expected[9]);
  EXPECT_EQ(moved[12], 2.5);
  const std::size_t capacity = moved.capacity();
  moved.clear();
  EXPECT_TRUE(moved.empty());
  EXPECT_EQ(moved.capacity(), capacity) << "clear keeps the room";
  moved.assign(5, -1.0);
  EXPECT_EQ(moved.size(), 5u);
  EXPECT_EQ(moved[4], -1.0);
  moved = copy;
  EXPECT_TRUE(std::equal(moved.begin(), moved.end(), expected.begin()));
}

// The process's minor page faults so far (getrusage is per process too, but
// /proc names the field).
long minor_faults() {
  std::ifstream stat("/proc/self/stat");
  std::string field;
  // Field 10 is minflt; the command (field 2) has no spaces here.
  for (int i = 1; i <= 10 && stat >> field; ++i) {
  }
  return std::stol(field);
}

// The reason the buffer exists: growing a block of its own mapping moves its
// pages (mremap), so a buffer grown to n bytes touches about n bytes of
// fresh pages, where a std::vector grown by doubling touches about 2n (each
// new block, while copying into it). Measured in page faults of this
// process, with the mmap threshold that `tooluse` sets (apps/main.cc).
// Not under AddressSanitizer, whose allocator copies on realloc.
TEST(ReallocBuffer, GrowsAMappedBlockWithoutTouchingItsPagesAgain) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan's realloc copies";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "ASan's realloc copies";
#endif
#endif
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(kOwnMappingBytes));
  const std::size_t n = std::size_t(64) << 20 >> 3;  // 64 MiB of doubles
  std::vector<double> chunk(512);
  std::iota(chunk.begin(), chunk.end(), 0.0);
  auto grow_vector = [&] {
    const long before = minor_faults();
    std::vector<double> v;
    while (v.size() < n) v.insert(v.end(), chunk.begin(), chunk.end());
    return minor_faults() - before;
  };
  auto grow_buffer = [&] {
    const long before = minor_faults();
    ReallocBuffer<double> b;
    while (b.size() < n) b.append(chunk.data(), chunk.size());
    return minor_faults() - before;
  };
  const long pages = static_cast<long>(n * sizeof(double) / 4096);
  const long vector_faults = grow_vector();
  const long buffer_faults = grow_buffer();
  // Each is at least one fault per page it ends with (the kernel may map
  // more than a page per fault: then both counts shrink alike).
  EXPECT_LT(buffer_faults, pages * 5 / 4) << "vector: " << vector_faults;
  std::cout << "64 MiB grown: " << buffer_faults << " page faults (std::vector: " << vector_faults
            << ")\n";
  EXPECT_LT(buffer_faults * 3, vector_faults * 2)
      << "buffer " << buffer_faults << ", vector " << vector_faults << " faults, " << pages
      << " pages";
}

}  // namespace
}  // namespace tooluse::core
