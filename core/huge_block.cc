#include "core/huge_block.h"

#include <sys/mman.h>

#include <cstdint>

namespace tooluse::core {

namespace {

// Address space for `length` bytes at a 2 MiB boundary, not yet backed.
void* reserve_aligned(std::size_t length) {
  const std::size_t span = length + kHugePageBytes;
  void* raw = mmap(nullptr, span, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (raw == MAP_FAILED) return nullptr;
  const auto start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (start + kHugePageBytes - 1) & ~(kHugePageBytes - 1);
  if (aligned > start) munmap(raw, aligned - start);
  const std::uintptr_t end = start + span, used = aligned + length;
  if (end > used) munmap(reinterpret_cast<void*>(used), end - used);
  return reinterpret_cast<void*>(aligned);
}

}  // namespace

std::size_t huge_block_length(std::size_t bytes) {
  return (bytes + kHugePageBytes - 1) & ~(kHugePageBytes - 1);
}

void* map_huge_block(std::size_t bytes) {
  const std::size_t length = huge_block_length(bytes);
  void* at = reserve_aligned(length);
  if (at == nullptr) return nullptr;
  void* p = mmap(at, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0);
  if (p == MAP_FAILED) {
    munmap(at, length);
    return nullptr;
  }
  madvise(p, length, MADV_HUGEPAGE);
  return p;
}

void* grow_huge_block(void* p, std::size_t old_bytes, std::size_t new_bytes) {
  const std::size_t old_length = huge_block_length(old_bytes);
  const std::size_t length = huge_block_length(new_bytes);
  if (length == old_length) return p;
  void* at = reserve_aligned(length);
  if (at == nullptr) return nullptr;
  void* q = mremap(p, old_length, length, MREMAP_MAYMOVE | MREMAP_FIXED, at);
  if (q == MAP_FAILED) {
    munmap(at, length);
    return nullptr;
  }
  madvise(q, length, MADV_HUGEPAGE);
  return q;
}

void unmap_huge_block(void* p, std::size_t bytes) {
  if (p != nullptr) munmap(p, huge_block_length(bytes));
}

}  // namespace tooluse::core
