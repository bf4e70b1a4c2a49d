#pragma once
// A growing array of trivially copyable values that grows with realloc.
//
// Why: `tooluse` has glibc map every block of kOwnMappingBytes or more on
// its own (apps/main.cc), so that the large trees and models a trial frees
// go back to the system. A std::vector that grows then maps a new block,
// copies into it (touching every page of it, each a page fault) and unmaps
// the old one: an array that grows to n bytes by doubling touches about 2n
// bytes of fresh pages and copies n. realloc of a mapped block is mremap,
// which moves the pages themselves: nothing is copied, and only the new
// part is touched.
// The models' inputs, the index's rows and its per-point tables grow for a
// whole trial, so this is most of a trial's page faults (docs/benchmarks.md).
// Blocks of kHugeBlockBytes or more are mapped here directly instead, in
// 2 MiB-aligned mappings for transparent huge pages, and grown by moving
// their pages too (core/huge_block.h).
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

#include "core/huge_block.h"

namespace tooluse::core {

// The mmap threshold `tooluse` sets (apps/main.cc): blocks of this many
// bytes or more are mapped on their own, and a ReallocBuffer that large
// grows by moving its pages.
inline constexpr std::size_t kOwnMappingBytes = std::size_t(1) << 20;
// glibc's mallopt refuses a threshold above 32 MiB (HEAP_MAX_SIZE / 2), and
// `tooluse` would then keep glibc's sliding default without a word.
static_assert(kOwnMappingBytes <= (std::size_t(32) << 20));

template <class T>
class ReallocBuffer {
  static_assert(std::is_trivially_copyable_v<T>, "moved by realloc and memcpy");

 public:
  ReallocBuffer() = default;
  ReallocBuffer(std::size_t n, const T& value) { assign(n, value); }
  ~ReallocBuffer() { release(); }
  ReallocBuffer(const ReallocBuffer& o) { append(o.data_, o.size_); }
  ReallocBuffer& operator=(const ReallocBuffer& o) {
    if (this != &o) {
      size_ = 0;
      append(o.data_, o.size_);
    }
    return *this;
  }
  ReallocBuffer(ReallocBuffer&& o) noexcept
      : data_(std::exchange(o.data_, nullptr)),
        size_(std::exchange(o.size_, 0)),
        capacity_(std::exchange(o.capacity_, 0)) {}
  ReallocBuffer& operator=(ReallocBuffer&& o) noexcept {
    if (this != &o) {
      release();
      data_ = std::exchange(o.data_, nullptr);
      size_ = std::exchange(o.size_, 0);
      capacity_ = std::exchange(o.capacity_, 0);
    }
    return *this;
  }

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  bool empty() const { return size_ == 0; }
  T* data() { return data_; }
  const T* data() const { return data_; }
  T* begin() { return data_; }
  T* end() { return data_ + size_; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  T& back() { return data_[size_ - 1]; }
  const T& back() const { return data_[size_ - 1]; }

  // Room for n values in all (never shrinks).
  void reserve(std::size_t n) {
    if (n <= capacity_) return;
    // (Half the address space at most: a huge block's mapping adds up to
    // 4 MiB of alignment to its size, which must not wrap around.)
    if (n > std::size_t(-1) / 2 / sizeof(T)) throw std::bad_alloc();
    void* p = nullptr;
    if (!huge(n)) {
      p = std::realloc(data_, n * sizeof(T));
    } else if (huge(capacity_)) {
      p = grow_huge_block(data_, capacity_ * sizeof(T), n * sizeof(T));
    } else {
      p = map_huge_block(n * sizeof(T));
      if (p != nullptr) {
        if (size_ > 0) std::memcpy(p, data_, size_ * sizeof(T));
        std::free(data_);
      }
    }
    if (p == nullptr) throw std::bad_alloc();
    data_ = static_cast<T*>(p);
    capacity_ = n;
  }
  // `v` may be one of this buffer's values: it is copied before growing.
  void push_back(const T& v) {
    const T copy = v;
    if (size_ == capacity_) grow(size_ + 1);
    data_[size_++] = copy;
  }
  // Appends values [p, p + n), which must not lie in this buffer.
  void append(const T* p, std::size_t n) {
    if (n == 0) return;
    if (size_ + n > capacity_) grow(size_ + n);
    std::memcpy(data_ + size_, p, n * sizeof(T));
    size_ += n;
  }
  void assign(std::size_t n, const T& value) {
    const T copy = value;
    size_ = 0;
    reserve(n);
    for (std::size_t i = 0; i < n; ++i) data_[i] = copy;
    size_ = n;
  }
  // n values: the first n kept, the new ones (if any) set to `value`
  // (which may be one of this buffer's).
  void resize(std::size_t n, const T& value) {
    const T copy = value;
    if (n > capacity_) grow(n);
    for (std::size_t i = size_; i < n; ++i) data_[i] = copy;
    size_ = n;
  }
  void clear() { size_ = 0; }

 private:
  // Doubles (at least 16 values), so that appending is amortised O(1).
  void grow(std::size_t at_least) {
    std::size_t n = capacity_ < 8 ? 16 : 2 * capacity_;
    reserve(n < at_least ? at_least : n);
  }

  // Blocks of kHugeBlockBytes or more are mapped by core/huge_block.h,
  // smaller ones by malloc: the capacity says which.
  static bool huge(std::size_t capacity) {
    return kHugeBlocks && capacity * sizeof(T) >= kHugeBlockBytes;
  }
  void release() {
    if (huge(capacity_)) {
      unmap_huge_block(data_, capacity_ * sizeof(T));
    } else {
      std::free(data_);
    }
  }

  T* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

}  // namespace tooluse::core
