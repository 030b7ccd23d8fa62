#pragma once
// Private: making expression nodes. Every node of the library is made by newNode() in a
// block of the node pool and freed by detail::destroyNode() when its last ExprPtr goes;
// releasing a very deep tree (a long generated sum, say) does not recurse, so it cannot
// overflow the stack.

#include <new>

#include "ergon/expr/node.h"
#include "node_pool.h"

namespace ergon::expr::detail {

static_assert(sizeof(Node) <= kNodeBlockSize, "expression nodes grew past a pool block");
static_assert(alignof(Node) <= alignof(std::max_align_t), "pool blocks are malloc-aligned");

/// A node being made: writable through ->, until it is handed on as an ExprPtr.
class NewNode {
 public:
  NewNode() : ref_(ExprPtr::adopt(make())) {}
  Node* operator->() const { return const_cast<Node*>(ref_.get()); }
  Node& operator*() const { return const_cast<Node&>(*ref_); }
  operator ExprPtr() const& { return ref_; }
  operator ExprPtr() && { return std::move(ref_); }

 private:
  // A default node with one reference, in a fresh pool block.
  static const Node* make() {
    void* block = allocateNodeBlock();
    Node* node = new (block) Node;
    node->references.store(1, std::memory_order_relaxed);
    return node;
  }
  ExprPtr ref_;
};

/// A fresh default node.
inline NewNode newNode() { return NewNode(); }

/// make() over `count` operands at `args` (no vector to allocate): the library's rebuilders
/// call this.
ExprPtr make(Op op, const ExprPtr* args, size_t count, int index);

}  // namespace ergon::expr::detail
