#pragma once
// Process-wide heap policy for building large models. Two parts:
// - a heap reserved in one step and backed by transparent huge pages, so that a build
//   touching a few hundred megabytes takes a few hundred page faults instead of ~100 000;
// - pages of that heap made present ahead of use by a helper thread (MADV_POPULATE_WRITE),
//   when a build announces how much it is about to allocate: in a virtual machine the first
//   touch of a page costs microseconds (the host backs it), which the helper then pays on
//   the second core instead of the build.
// Called once at the start of the programs that build models (ergon, ergon-editor, the
// benchmarks). The core libraries only announce their needs (expectHeapGrowth), which does
// nothing unless the program reserved the heap.

#include <cstddef>

namespace ergon {

/// What reserveLargePageHeap() did (for benchmarks and diagnostics).
struct LargePageHeap {
  bool reserved = false;      ///< the main heap was extended by the reservation
  bool hugePages = false;     ///< the kernel accepted MADV_HUGEPAGE for it
  void* begin = nullptr;      ///< start of the advised range (2 MB aligned)
  std::size_t bytes = 0;      ///< size of the advised range [bytes]
};

/// Extends the main heap by `bytes` of address space (pages are still given out only when
/// touched), asks for transparent huge pages over it, and keeps freed memory in the process
/// instead of returning it at each free. Call before any large allocation, on the main
/// thread, at most once; later calls do nothing. Without glibc's malloc or without THP it
/// changes nothing harmful (the result says what happened).
LargePageHeap reserveLargePageHeap(std::size_t bytes = std::size_t{512} << 20);

/// Announces that the caller is about to allocate about `bytes` more: a helper thread makes
/// that much of the reservation (beyond what is in use) present in the background. Does
/// nothing without a reservation, for small amounts, or where the kernel cannot populate.
void expectHeapGrowth(std::size_t bytes);

}  // namespace ergon
