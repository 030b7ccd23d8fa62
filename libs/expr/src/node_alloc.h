#pragma once
// Private: allocation and construction of expression nodes. Nodes made here are destroyed
// iteratively, so releasing a very deep tree (a long generated sum, say) cannot overflow the
// stack.

#include <cstddef>
#include <memory>
#include <type_traits>

#include "ergon/expr/node.h"
#include "node_pool.h"

namespace ergon::expr::detail {

/// Destroys `node` in place; its operands are released by a loop, not by recursion.
void destroyNode(Node* node) noexcept;

/// Allocator for std::allocate_shared whose destroy() hands Nodes to destroyNode().
template <class T>
struct NodeAllocator {
  using value_type = T;
  NodeAllocator() = default;
  template <class U>
  NodeAllocator(const NodeAllocator<U>&) noexcept {}
  // Single nodes (with their control block) come from the node pool.
  T* allocate(std::size_t n) {
    if (n == 1 && sizeof(T) <= kNodeBlockSize && alignof(T) <= alignof(std::max_align_t))
      return static_cast<T*>(allocateNodeBlock());
    return std::allocator<T>().allocate(n);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n == 1 && sizeof(T) <= kNodeBlockSize && alignof(T) <= alignof(std::max_align_t))
      releaseNodeBlock(p);
    else
      std::allocator<T>().deallocate(p, n);
  }
  template <class U>
  void destroy(U* p) noexcept {
    if constexpr (std::is_same_v<U, Node>) destroyNode(p);
    else p->~U();
  }
  template <class U>
  bool operator==(const NodeAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const NodeAllocator<U>&) const noexcept { return false; }
};

// A node and its shared_ptr control block fit one pool block.
static_assert(sizeof(void*) != 8 || sizeof(Node) <= 104, "expression nodes grew");

/// A fresh default node; every node of the library is made by this.
inline std::shared_ptr<Node> newNode() {
  return std::allocate_shared<Node>(NodeAllocator<Node>());
}

/// make() over `count` operands at `args` (no vector to allocate): the library's rebuilders
/// call this.
ExprPtr make(Op op, const ExprPtr* args, size_t count, int index);

}  // namespace ergon::expr::detail
