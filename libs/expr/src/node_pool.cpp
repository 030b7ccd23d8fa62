#include "node_pool.h"

#include <cstdlib>
#include <mutex>
#include <new>

namespace ergon::expr::detail {

#if ERGON_NODE_POOL

namespace {

struct FreeBlock {
  FreeBlock* next;
};

// Blocks are carved from chunks that stay for the life of the process (released blocks are
// reused, by nodes only).
constexpr std::size_t kBlocksPerChunk = 512;  // 48 KB chunks

// Each thread keeps a list of free blocks of its own (no locking); a thread that ends hands
// its list to the shared one, from which threads refill before carving a new chunk.
// Trivially destructible, so that it stays usable while the thread's other thread-local
// objects (which may release nodes) are destroyed.
struct ThreadBlocks {
  FreeBlock* head = nullptr;
  enum State : unsigned char { Fresh, Registered, Ended } state = Fresh;
};
thread_local ThreadBlocks threadBlocks;

std::mutex sharedMutex;
FreeBlock* sharedHead = nullptr;

// Appends the list from `head` to the shared list.
void giveToShared(FreeBlock* head) {
  if (!head) return;
  FreeBlock* tail = head;
  while (tail->next) tail = tail->next;
  std::lock_guard<std::mutex> lock(sharedMutex);
  tail->next = sharedHead;
  sharedHead = head;
}

// Registers, on a thread's first use of the pool, the hand-over of its list at its end.
struct ThreadEnd {
  ~ThreadEnd() {
    giveToShared(threadBlocks.head);
    threadBlocks.head = nullptr;
    threadBlocks.state = ThreadBlocks::Ended;
  }
};
void registerThread() {
  thread_local ThreadEnd end;
  (void)end;
  threadBlocks.state = ThreadBlocks::Registered;
}

// Fills this thread's empty list: the shared list if it has blocks, else a new chunk.
void refill() {
  {
    std::lock_guard<std::mutex> lock(sharedMutex);
    if (sharedHead) {
      threadBlocks.head = sharedHead;
      sharedHead = nullptr;
      return;
    }
  }
  auto* chunk = static_cast<unsigned char*>(std::malloc(kNodeBlockSize * kBlocksPerChunk));
  if (!chunk) throw std::bad_alloc();
  for (std::size_t k = kBlocksPerChunk; k-- > 0;) {
    auto* block = reinterpret_cast<FreeBlock*>(chunk + k * kNodeBlockSize);
    block->next = threadBlocks.head;
    threadBlocks.head = block;
  }
}

}  // namespace

void* allocateNodeBlock() {
  if (threadBlocks.state == ThreadBlocks::Fresh) registerThread();
  if (!threadBlocks.head) refill();
  FreeBlock* block = threadBlocks.head;
  threadBlocks.head = block->next;
  return block;
}

void releaseNodeBlock(void* p) noexcept {
  auto* block = static_cast<FreeBlock*>(p);
  // A thread that only releases (nodes made elsewhere) still hands its list on at its end.
  if (threadBlocks.state == ThreadBlocks::Fresh) registerThread();
  if (threadBlocks.state == ThreadBlocks::Ended) {
    block->next = nullptr;
    giveToShared(block);
    return;
  }
  block->next = threadBlocks.head;
  threadBlocks.head = block;
}

#else

void* allocateNodeBlock() {
  void* p = std::malloc(kNodeBlockSize);
  if (!p) throw std::bad_alloc();
  return p;
}

void releaseNodeBlock(void* p) noexcept { std::free(p); }

#endif

}  // namespace ergon::expr::detail
