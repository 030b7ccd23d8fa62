#pragma once
// Private: the memory of expression nodes. Large models make and drop millions of nodes of
// one size; a pool of same-sized blocks hands them out and takes them back in a few
// instructions, where malloc would sort freed blocks into bins and consolidate them.

#include <cstddef>

// Under AddressSanitizer each block is its own allocation, so that a use after release is
// still caught.
#if defined(__SANITIZE_ADDRESS__)
#define ERGON_NODE_POOL 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ERGON_NODE_POOL 0
#endif
#endif
#ifndef ERGON_NODE_POOL
#define ERGON_NODE_POOL 1
#endif

namespace ergon::expr::detail {

/// Whether blocks come from the pool (else from malloc, one by one).
inline constexpr bool kNodePool = ERGON_NODE_POOL != 0;

/// Size of every pool block [bytes]: one node.
inline constexpr std::size_t kNodeBlockSize = 96;

/// A block of kNodeBlockSize bytes, aligned for any node. Throws std::bad_alloc when memory
/// runs out.
void* allocateNodeBlock();

/// Gives back a block from allocateNodeBlock(), on any thread.
void releaseNodeBlock(void* block) noexcept;

}  // namespace ergon::expr::detail
