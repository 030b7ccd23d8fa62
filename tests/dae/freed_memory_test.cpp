// Memory a build has freed, given back to the system (libs/dae/src/freed_memory.cpp): the
// kernel's count of the process's resident pages (/proc/self/statm) is the oracle.

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <vector>

#include "ergon/dae/freed_memory.h"

namespace ergon::dae::test {
namespace {

// Resident bytes of this process, from the kernel (the second field of /proc/self/statm is
// in pages); -1 where there is no /proc.
long long residentBytes() {
  std::ifstream statm("/proc/self/statm");
  long long size = 0, resident = 0;
  if (!(statm >> size >> resident)) return -1;
  return resident * 4096LL;
}

// 48 MB in blocks of 512 bytes (far below glibc's mmap threshold, so they come from the heap
// itself), written so that their pages are resident, then freed while one block made after
// them stays: the freed pages lie below the heap's top, where glibc keeps them resident.
// Given back, the resident set falls by most of them.
TEST(FreedMemory, FreedPagesInTheMiddleOfTheHeapLeaveTheResidentSet) {
#if !defined(__GLIBC__)
  GTEST_SKIP() << "only glibc's heap keeps freed pages this way";
#endif
  if (residentBytes() < 0) GTEST_SKIP() << "no /proc/self/statm";
  constexpr std::size_t kBlock = 512;
  constexpr std::size_t kBlocks = std::size_t{48} << 20 >> 9;  // 48 MB of blocks
  std::vector<std::unique_ptr<char[]>> blocks;
  blocks.reserve(kBlocks);
  for (std::size_t i = 0; i < kBlocks; ++i) {
    blocks.emplace_back(new char[kBlock]);
    std::memset(blocks.back().get(), static_cast<int>(i & 0x7f) + 1, kBlock);
  }
  const std::unique_ptr<char[]> guard(new char[kBlock]);  // above them in the heap
  std::memset(guard.get(), 1, kBlock);
  const long long full = residentBytes();
  blocks.clear();
  blocks.shrink_to_fit();
  returnFreedMemory();
  const long long after = residentBytes();
  const auto freed = static_cast<long long>(kBlock * kBlocks);
  EXPECT_GE(full - after, freed * 8 / 10) << "resident " << full << " -> " << after << " bytes";
  EXPECT_EQ(guard[kBlock - 1], 1);  // the block still in use keeps its contents
}

// Nothing in use is touched: blocks in use between freed ones read back what was written
// into them before the call.
TEST(FreedMemory, BlocksInUseKeepTheirContents) {
  std::vector<std::vector<int>> blocks;
  for (int i = 0; i < 1000; ++i)
    blocks.emplace_back(static_cast<std::size_t>(100 + i % 50), i);
  for (std::size_t i = 1; i < blocks.size(); i += 2)
    blocks[i] = std::vector<int>();  // every other one freed
  returnFreedMemory();
  for (std::size_t i = 0; i < blocks.size(); i += 2) {
    ASSERT_EQ(blocks[i].size(), 100 + i % 50);
    for (int x : blocks[i])
      ASSERT_EQ(x, static_cast<int>(i));
  }
}

}  // namespace
}  // namespace ergon::dae::test
