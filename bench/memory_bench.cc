// What a fresh page of memory costs: the price of every page a growing
// array reaches for the first time (core/realloc_buffer.h, apps/main.cc's
// mmap threshold). Maps 64 MiB, writes one byte per 4 KiB page, unmaps;
// "per_page" is the time per 4 KiB, the mapping and unmapping included.
// `small_pages` advises MADV_NOHUGEPAGE (where transparent huge pages are
// "always", the kernel would otherwise use them); `huge_pages` aligns the
// mapping to 2 MiB and advises MADV_HUGEPAGE (a fault then maps 512 pages
// at once, where the kernel has a free 2 MiB frame). The label is the
// kernel's transparent huge page setting: with "[never]", both measure
// small pages.
#include <benchmark/benchmark.h>
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace {

constexpr std::size_t kBytes = std::size_t(64) << 20;
constexpr std::size_t kHuge = std::size_t(2) << 20;

std::string transparent_huge_pages() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  return line.empty() ? "thp: unknown" : "thp: " + line;
}

void BM_FreshPages(benchmark::State& state, bool huge) {
  for (auto _ : state) {
    const std::size_t length = kBytes + kHuge;
    void* m = mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) {
      state.SkipWithError("mmap failed");
      break;
    }
    auto* p = static_cast<char*>(m);
    if (huge) {
      const auto at = reinterpret_cast<std::uintptr_t>(p);
      p += ((at + kHuge - 1) & ~std::uintptr_t(kHuge - 1)) - at;
    }
    if (madvise(p, kBytes, huge ? MADV_HUGEPAGE : MADV_NOHUGEPAGE) != 0) {
      munmap(m, length);
      state.SkipWithError("madvise failed (a kernel without transparent huge pages?)");
      break;
    }
    for (std::size_t o = 0; o < kBytes; o += 4096) p[o] = 1;
    benchmark::DoNotOptimize(p);
    munmap(m, length);
  }
  state.SetLabel(transparent_huge_pages());
  state.counters["per_page"] = benchmark::Counter(
      double(state.iterations()) * double(kBytes / 4096),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK_CAPTURE(BM_FreshPages, small_pages, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FreshPages, huge_pages, true)->Unit(benchmark::kMillisecond);
