#pragma once
// Large blocks in their own mappings, aligned to 2 MiB and advised for
// transparent huge pages (core::ReallocBuffer's blocks of kHugeBlockBytes,
// 2 MiB, or more).
//
// Why: a page fault costs about 9 us a 4 KiB page on the project's VM, and
// 0.23 us a 4 KiB page inside a 2 MiB huge page (BM_FreshPages). A trial's
// stores grow for the whole trial, so their first touches were most of
// its system time (H1: 49 000 faults, 0.5 s of 5.3). In 2 MiB-aligned
// mappings advised MADV_HUGEPAGE, grown by moving the pages to a new
// aligned place (mremap with MREMAP_FIXED, which keeps huge pages whole),
// H1 takes 2-3 % less CPU with blocks of 8 MiB or more. Each store's last
// huge page is partly empty: from 2 MiB up, H1 took 4-5 % less but its
// peak rose by 20 MB, to 207 MB on seed 0, beyond the 200 MB a trial may
// take, so the threshold was 8 MiB at first. Once the hierarchy's models
// read their inputs from their producers (31 MB less), 2 MiB became
// affordable: H1 -2.6 % against 8 MiB, peak +10 MB (1 MiB: no faster,
// +23 MB). docs/benchmarks.md, 2026-12-24. Where transparent huge pages
// are off ("never"), the advice does nothing and the blocks behave as
// before.
#include <cstddef>

namespace tooluse::core {

inline constexpr std::size_t kHugePageBytes = std::size_t(2) << 20;
inline constexpr std::size_t kHugeBlockBytes = std::size_t(2) << 20;

// AddressSanitizer checks the blocks of its own allocator only, so a
// sanitized build keeps every block in malloc's (tests keep their checks).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kHugeBlocks = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kHugeBlocks = false;
#else
inline constexpr bool kHugeBlocks = true;
#endif
#else
inline constexpr bool kHugeBlocks = true;
#endif

// The length of the mapping of a block of `bytes` (a multiple of 2 MiB).
std::size_t huge_block_length(std::size_t bytes);
// A new block of at least `bytes`, 2 MiB-aligned; nullptr if out of memory.
void* map_huge_block(std::size_t bytes);
// Block `p` of `old_bytes` grown to `new_bytes`, its pages moved (not
// copied) to a new 2 MiB-aligned place; nullptr (p kept) if out of memory.
void* grow_huge_block(void* p, std::size_t old_bytes, std::size_t new_bytes);
void unmap_huge_block(void* p, std::size_t bytes);

}  // namespace tooluse::core
