#include "ergon/base/large_page_heap.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <thread>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace ergon {

namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;

// The reservation, [begin, end), set once by reserveLargePageHeap().
std::atomic<std::uintptr_t> reservationBegin{0}, reservationEnd{0};
// Populating: addresses below `populatedTo` are present; the helper works up to `target`.
std::atomic<std::uintptr_t> populatedTo{0}, populateTarget{0};
std::atomic<bool> helperRunning{false}, populateUnsupported{false};

#if defined(__GLIBC__) && defined(MADV_POPULATE_WRITE)
// The helper: populates in huge-page steps until it reaches the target (which later
// announcements may raise), then ends.
void populateAhead() {
  for (;;) {
    std::uintptr_t from = populatedTo.load();
    std::uintptr_t to = populateTarget.load();
    if (from >= to) {
      helperRunning.store(false);
      // An announcement made while we were finishing raises the target after our last look.
      if (populateTarget.load() > populatedTo.load() && !helperRunning.exchange(true)) continue;
      return;
    }
    const std::uintptr_t step = std::min<std::uintptr_t>(to - from, 8 * kHugePage);
    if (madvise(reinterpret_cast<void*>(from), step, MADV_POPULATE_WRITE) != 0) {
      populateUnsupported.store(true);
      helperRunning.store(false);
      return;
    }
    populatedTo.store(from + step);
  }
}
#endif

}  // namespace

LargePageHeap reserveLargePageHeap(std::size_t bytes) {
  static bool done = false;
  LargePageHeap result;
  if (done) return result;
  done = true;
#if defined(__GLIBC__) && defined(MADV_HUGEPAGE)
  // glibc's main arena grows the heap by `M_TOP_PAD` beyond each request and gives memory
  // back only past `M_TRIM_THRESHOLD`; blocks up to `M_MMAP_THRESHOLD` come from the heap
  // (above it, each block is an mmap of its own, with small pages). Large vectors of a
  // large model (unknowns, equations, tapes) stay below 32 MB, the largest threshold glibc
  // accepts on 64-bit.
  constexpr std::size_t kMmapThreshold = std::size_t{32} << 20;
  constexpr std::size_t kMaxReservation = std::size_t{1} << 30;
  if (bytes > kMaxReservation) bytes = kMaxReservation;
  if (mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMmapThreshold)) != 1) return result;
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(2 * bytes));  // the reservation is never trimmed
  mallopt(M_TOP_PAD, static_cast<int>(bytes));

  // A request larger than the heap's free top makes malloc extend the heap by it plus the
  // pad, in one brk; the extension lies between the block and the new end of the heap.
  void* probe = std::malloc(std::size_t{1} << 20);
  void* end = sbrk(0);
  mallopt(M_TOP_PAD, 128 * 1024);  // glibc's default: later growth in ordinary steps
  if (!probe || end == reinterpret_cast<void*>(-1)) {
    std::free(probe);
    return result;
  }
  const auto first = (reinterpret_cast<std::uintptr_t>(probe) + kHugePage - 1) & ~(kHugePage - 1);
  const auto last = reinterpret_cast<std::uintptr_t>(end) & ~(kHugePage - 1);
  // (Were the heap not contiguous, the block would not lie below the end.)
  if (last > first + kHugePage && last - first <= bytes + kHugePage) {
    result.reserved = true;
    result.begin = reinterpret_cast<void*>(first);
    result.bytes = static_cast<std::size_t>(last - first);
    result.hugePages = madvise(reinterpret_cast<void*>(first), result.bytes, MADV_HUGEPAGE) == 0;
    reservationBegin.store(first);
    reservationEnd.store(last);
    populatedTo.store(first);
    populateTarget.store(first);
  }
  std::free(probe);
#else
  (void)bytes;
#endif
  return result;
}

void expectHeapGrowth(std::size_t bytes) {
#if defined(__GLIBC__) && defined(MADV_POPULATE_WRITE)
  constexpr std::size_t kWorthIt = std::size_t{16} << 20;  // below this, faults cost little
  const std::uintptr_t begin = reservationBegin.load(), end = reservationEnd.load();
  if (begin == 0 || bytes < kWorthIt || populateUnsupported.load()) return;
  // The heap fills the reservation from its start: what is in use, then the growth.
  const std::uintptr_t inUse = static_cast<std::uintptr_t>(mallinfo2().uordblks);
  const std::uintptr_t target = std::min(end, begin + inUse + static_cast<std::uintptr_t>(bytes));
  std::uintptr_t previous = populateTarget.load();
  while (previous < target && !populateTarget.compare_exchange_weak(previous, target)) {
  }
  if (target <= populatedTo.load() || helperRunning.exchange(true)) return;
  std::thread(populateAhead).detach();
#else
  (void)bytes;
#endif
}

}  // namespace ergon
