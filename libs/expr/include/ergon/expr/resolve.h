#pragma once
// Rewriting expressions: resolving symbols, substituting leaves.

#include <cstddef>
#include <functional>
#include <new>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ergon/expr/node.h"

namespace ergon::expr {

// Every function here walks trees without recursion, so a tree of any depth (a parsed one is
// at most kMaxExpressionDepth deep, but substitution can make deeper ones) is safe.

/// Rebuilds `e` bottom-up, replacing each leaf for which `replace` returns a node;
/// leaves for which it returns nullptr stay. Operators are rebuilt with the folding builders.
ExprPtr substitute(const ExprPtr& e, const std::function<ExprPtr(const Node& leaf)>& replace);

/// Resolves every Symbol through `lookup`; a symbol it returns nullptr for is reported by
/// throwing ParseError("unknown name 'x'") at the symbol's position.
/// Built-in names are offered to `lookup` first; when it returns nullptr for "pi" or "e"
/// they become constants, and "t" becomes the Time node.
ExprPtr resolveSymbols(const ExprPtr& e, const std::function<ExprPtr(const Node& symbol)>& lookup);

namespace detail {

/// The stack of an iterative tree walk: contiguous, in the object itself for the usual small
/// trees (no allocation) and on the heap beyond, so that how deep a tree a walk takes is
/// bounded by memory, not by the call stack. Every walk over expression trees in the library
/// keeps its pending work in one of these instead of recursing. Entries are constructed only
/// when pushed, so that an unused stack costs nothing.
template <class T, size_t kInline = 32>
class WalkStack {
 public:
  WalkStack() = default;
  WalkStack(const WalkStack&) = delete;
  WalkStack& operator=(const WalkStack&) = delete;
  ~WalkStack() {
    truncate(0);
    if (data_ != inlineData()) ::operator delete(data_);
  }

  bool empty() const { return size_ == 0; }
  size_t size() const { return size_; }
  T& operator[](size_t i) { return data_[i]; }
  T& back() { return data_[size_ - 1]; }
  void push_back(T value) {
    if (size_ == capacity_) grow();
    new (data_ + size_) T(std::move(value));
    ++size_;
  }
  /// Removes and returns the top entry.
  T pop() {
    T top = std::move(data_[--size_]);
    data_[size_].~T();
    return top;
  }
  /// Drops the entries from `size` on.
  void truncate(size_t size) {
    while (size_ > size)
      data_[--size_].~T();
  }

 private:
  T* inlineData() { return std::launder(reinterpret_cast<T*>(inline_)); }

  // Twice the room, on the heap; the entries move there.
  void grow() {
    T* bigger = static_cast<T*>(::operator new(2 * capacity_ * sizeof(T)));
    for (size_t i = 0; i < size_; ++i) {
      new (bigger + i) T(std::move(data_[i]));
      data_[i].~T();
    }
    if (data_ != inlineData()) ::operator delete(data_);
    data_ = bigger;
    capacity_ *= 2;
  }

  alignas(T) unsigned char inline_[kInline * sizeof(T)];
  T* data_ = inlineData();
  size_t size_ = 0;
  size_t capacity_ = kInline;
};

}  // namespace detail

/// Calls `visit(const Node&)` for every node, parents before children, operands in order, at
/// each use of a shared subtree. (Templates, so that the visitor is inlined: the build walks
/// every equation of large models several times.) Iterative: trees of any depth.
template <class Visit>
void forEachNode(const Node& e, Visit&& visit) {
  detail::WalkStack<const Node*> pending;
  pending.push_back(&e);
  while (!pending.empty()) {
    const Node* n = pending.pop();
    visit(*n);
    // The operands in reverse, so that the first comes next (the order of a recursive walk).
    for (size_t k = n->args.size(); k-- > 0;)
      pending.push_back(n->args[k].get());
  }
}
template <class Visit>
void forEachNode(const ExprPtr& e, Visit&& visit) {
  forEachNode(*e, visit);
}

/// True when some node satisfies `pred(const Node&)` (asked in the order of forEachNode,
/// stopping at the first that does). Iterative: trees of any depth.
template <class Pred>
bool containsNode(const Node& e, Pred&& pred) {
  detail::WalkStack<const Node*> pending;
  pending.push_back(&e);
  while (!pending.empty()) {
    const Node* n = pending.pop();
    if (pred(*n)) return true;
    for (size_t k = n->args.size(); k-- > 0;)
      pending.push_back(n->args[k].get());
  }
  return false;
}
template <class Pred>
bool containsNode(const ExprPtr& e, Pred&& pred) {
  return containsNode(*e, pred);
}

/// The name a function node is written with ("sin", "atan2", "if"), or nullptr for operators
/// and leaves.
const char* functionName(Op op);

/// A Symbol as written: name, name[i] or name[i, j].
std::string symbolText(const Node& symbol);

/// Number of nodes (a measure of size used to limit substitution).
int nodeCount(const ExprPtr& e);

/// Readable infix text with the minimum of parentheses; Variable/Derivative leaves are
/// printed through `leafName` (default "y[i]" and "der(y[i])").
std::string toString(const ExprPtr& e,
                     const std::function<std::string(const Node& leaf)>& leafName = {});

}  // namespace ergon::expr
