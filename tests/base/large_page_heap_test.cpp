// The huge-page heap: reserved once, usable as ordinary memory, and populated ahead of use
// without changing what is already in it.

#include "ergon/base/large_page_heap.h"

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <memory>
#include <thread>
#include <vector>

namespace {

constexpr std::size_t kMB = std::size_t{1} << 20;

// Whether every page of [begin, begin + bytes) is present (mincore).
bool allPresent(void* begin, std::size_t bytes) {
  const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  std::vector<unsigned char> present((bytes + page - 1) / page);
  if (mincore(begin, bytes, present.data()) != 0) return false;
  for (unsigned char p : present)
    if (!(p & 1)) return false;
  return true;
}

// Waits up to 20 s for the range to become present.
bool becomesPresent(void* begin, std::size_t bytes) {
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline) {
    if (allPresent(begin, bytes)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return allPresent(begin, bytes);
}

// Whether this kernel can populate ranges (Linux 5.14 and later).
bool kernelPopulates() {
  void* probe = mmap(nullptr, 4096, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (probe == MAP_FAILED) return false;
  bool ok = madvise(probe, 4096, MADV_POPULATE_WRITE) == 0;
  munmap(probe, 4096);
  return ok;
}

// Sanitizers bring their own malloc, which the heap policy leaves alone.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kOwnMalloc = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
constexpr bool kOwnMalloc = true;
#else
constexpr bool kOwnMalloc = false;
#endif
#else
constexpr bool kOwnMalloc = false;
#endif

}  // namespace

// The reservation is made once, lies in the heap, and memory allocated from it holds what
// is written into it.
TEST(LargePageHeap, ReservesOnceAndTheHeapStaysUsable) {
  if (kOwnMalloc) GTEST_SKIP() << "a sanitizer's malloc";
  const ergon::LargePageHeap heap = ergon::reserveLargePageHeap(64 * kMB);
  ASSERT_TRUE(heap.reserved);
  EXPECT_GE(heap.bytes, 60 * kMB);
  EXPECT_LE(heap.bytes, 66 * kMB);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(heap.begin) % (2 * kMB), 0u);
  EXPECT_FALSE(ergon::reserveLargePageHeap(64 * kMB).reserved) << "a second call must do nothing";

  // 32 MB in 4 KB blocks, inside the reservation, each with its own pattern.
  std::vector<std::unique_ptr<unsigned char[]>> blocks;
  const auto begin = reinterpret_cast<std::uintptr_t>(heap.begin);
  int inside = 0;
  for (int k = 0; k < 8192; ++k) {
    blocks.emplace_back(new unsigned char[4096]);
    std::memset(blocks.back().get(), k & 0xff, 4096);
    auto at = reinterpret_cast<std::uintptr_t>(blocks.back().get());
    inside += at >= begin && at < begin + heap.bytes;
  }
  // All but those in the free space below the reservation's first 2 MB boundary (at most
  // 512 blocks).
  EXPECT_GE(inside, 8192 - 512) << "the blocks should come from the reserved heap";
  for (int k = 0; k < 8192; ++k)
    for (int i = 0; i < 4096; i += 511) ASSERT_EQ(blocks[static_cast<size_t>(k)][static_cast<size_t>(i)], k & 0xff);
}

// Announced growth becomes present in the background, and populating leaves the data
// already allocated there as it was.
TEST(LargePageHeap, AnnouncedGrowthBecomesPresentWithoutChangingData) {
  if (kOwnMalloc) GTEST_SKIP() << "a sanitizer's malloc";
  if (!kernelPopulates()) GTEST_SKIP() << "this kernel has no MADV_POPULATE_WRITE";
  const ergon::LargePageHeap heap = ergon::reserveLargePageHeap(128 * kMB);
  ASSERT_TRUE(heap.reserved);

  // Data in the reservation before the announcement.
  std::vector<std::unique_ptr<std::uint64_t[]>> blocks;
  for (int k = 0; k < 1024; ++k) {
    blocks.emplace_back(new std::uint64_t[512]);
    for (int i = 0; i < 512; ++i) blocks.back()[static_cast<size_t>(i)] = 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(k * 512 + i + 1);
  }
  ergon::expectHeapGrowth(64 * kMB);
  EXPECT_TRUE(becomesPresent(heap.begin, 64 * kMB));
  for (int k = 0; k < 1024; ++k)
    for (int i = 0; i < 512; ++i)
      ASSERT_EQ(blocks[static_cast<size_t>(k)][static_cast<size_t>(i)],
                0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(k * 512 + i + 1));
}

// Without a reservation an announcement changes nothing (and costs nothing).
TEST(LargePageHeap, AnnouncementWithoutReservationDoesNothing) {
  std::unique_ptr<unsigned char[]> block(new unsigned char[1024]);
  std::memset(block.get(), 0x5a, 1024);
  ergon::expectHeapGrowth(256 * kMB);
  for (int i = 0; i < 1024; ++i) ASSERT_EQ(block[static_cast<size_t>(i)], 0x5a);
  EXPECT_FALSE(ergon::reserveLargePageHeap(0).reserved) << "a reservation of nothing is no reservation";
}
