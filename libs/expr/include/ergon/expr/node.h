#pragma once
// Expression trees: immutable nodes shared by pointer.

#include <atomic>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ergon::expr {

/// Kinds of expression node.
enum class Op : unsigned char {
  // Leaves
  Constant,    ///< value
  Symbol,      ///< name (unresolved identifier, possibly dotted, optional 1-based [index])
  Variable,    ///< index: unknown y[index] of a DAE
  Derivative,  ///< index: its time derivative y'[index]
  Time,        ///< the independent variable t
  External,    ///< index: a value set from outside between samples (IPC returns), held
               ///< constant between two exchanges; name: what it is ("vis.px")
  Held,        ///< index: a relation held between events (discontinuity locking): its value
               ///< (1/0, or -1/0/1 for sign) is read from the run's mode array, slot index
  // Unary
  Neg,
  Not,
  // Binary
  Add,
  Sub,
  Mul,
  Div,
  Pow,
  Lt,
  Le,
  Gt,
  Ge,
  Eq,
  Ne,  ///< comparisons give 1 or 0
  And,
  Or,  ///< logical, operands nonzero = true
  // Ternary
  If,  ///< if(cond, then, else)
  // Functions of one argument
  Sin,
  Cos,
  Tan,
  Asin,
  Acos,
  Atan,
  Exp,
  Log,
  Sqrt,
  Abs,
  Sign,
  // Functions of two arguments
  Atan2,
  Min,
  Max,
  // Piecewise-linear interpolation in table `index` (see Tables) at args[0]; TableSlope
  // is its derivative (slope of the segment), used by differentiation.
  Table,
  TableSlope,
  // A matrix function by name (transpose, skew, cross, dot, norm), or a cell of a vector or
  // matrix literal (parser.h, namespace literal), as parsed: only in parsed trees. expandMatrix
  // (matrix_expression.h) turns it into scalar operations before anything else sees the tree;
  // every other walk treats it as an internal error.
  Call,
};

struct Node;

namespace detail {
void retainNode(const Node* node) noexcept;
void releaseNode(const Node* node) noexcept;
long nodeUseCount(const Node* node) noexcept;
}  // namespace detail

/// A counted, shared reference to an immutable node; the count lives in the node (no
/// separate control block), and the last reference frees the node and, without recursion,
/// every operand it held last. Reads like std::shared_ptr<const Node>.
class ExprPtr {
 public:
  constexpr ExprPtr() noexcept = default;
  constexpr ExprPtr(std::nullptr_t) noexcept {}
  ExprPtr(const ExprPtr& other) noexcept : node_(other.node_) {
    if (node_) detail::retainNode(node_);
  }
  ExprPtr(ExprPtr&& other) noexcept : node_(other.node_) { other.node_ = nullptr; }
  ExprPtr& operator=(const ExprPtr& other) noexcept {
    ExprPtr(other).swap(*this);
    return *this;
  }
  ExprPtr& operator=(ExprPtr&& other) noexcept {
    ExprPtr(std::move(other)).swap(*this);
    return *this;
  }
  ~ExprPtr() {
    if (node_) detail::releaseNode(node_);
  }

  const Node* get() const noexcept { return node_; }
  const Node& operator*() const noexcept { return *node_; }
  const Node* operator->() const noexcept { return node_; }
  explicit operator bool() const noexcept { return node_ != nullptr; }
  /// References to the node (0 for a null pointer).
  long use_count() const noexcept { return node_ ? detail::nodeUseCount(node_) : 0; }
  void reset() noexcept { ExprPtr().swap(*this); }
  void swap(ExprPtr& other) noexcept { std::swap(node_, other.node_); }

  /// Takes over a reference counted already (the library's node making and freeing).
  static ExprPtr adopt(const Node* node) noexcept {
    ExprPtr p;
    p.node_ = node;
    return p;
  }
  /// Gives up this reference without releasing it; returns the node.
  const Node* detach() noexcept {
    const Node* n = node_;
    node_ = nullptr;
    return n;
  }

  friend bool operator==(const ExprPtr& a, const ExprPtr& b) noexcept { return a.node_ == b.node_; }
  friend bool operator!=(const ExprPtr& a, const ExprPtr& b) noexcept { return a.node_ != b.node_; }
  friend bool operator==(const ExprPtr& a, std::nullptr_t) noexcept { return !a.node_; }
  friend bool operator!=(const ExprPtr& a, std::nullptr_t) noexcept { return a.node_ != nullptr; }
  friend bool operator==(std::nullptr_t, const ExprPtr& a) noexcept { return !a.node_; }
  friend bool operator!=(std::nullptr_t, const ExprPtr& a) noexcept { return a.node_ != nullptr; }

 private:
  const Node* node_ = nullptr;
};

/// The operands of a node, stored in the node itself (no operator takes more than three), so
/// that a node is one allocation. Reads like a small vector; operands are never null.
class Operands {
 public:
  static constexpr size_t kCapacity = 3;

  size_t size() const { return items_[2] ? 3 : items_[1] ? 2 : items_[0] ? 1 : 0; }
  bool empty() const { return !items_[0]; }
  const ExprPtr& operator[](size_t i) const { return items_[i]; }
  ExprPtr& operator[](size_t i) { return items_[i]; }
  const ExprPtr& at(size_t i) const {
    if (i >= size()) throw std::out_of_range("expression operand index out of range");
    return items_[i];
  }
  const ExprPtr& back() const { return items_[size() - 1]; }
  const ExprPtr* begin() const { return items_; }
  const ExprPtr* end() const { return items_ + size(); }
  ExprPtr* begin() { return items_; }
  ExprPtr* end() { return items_ + size(); }
  /// Appends a (non-null) operand.
  void push_back(ExprPtr operand) {
    const size_t n = size();
    if (n == kCapacity) throw std::length_error("an expression node takes at most three operands");
    if (!operand) throw std::invalid_argument("null expression operand");
    items_[n] = std::move(operand);
  }

 private:
  ExprPtr items_[kCapacity];
};

/// One node. Leaves use `value`, `name` or `index`; operators use `args`. (The members are
/// ordered so that a node fits a 96-byte block of the node pool.)
struct Node {
  Op op = Op::Constant;
  mutable std::atomic<int> references{0};  ///< ExprPtrs to this node (see ExprPtr)
  int symbolIndex = 0;   ///< Symbol: 1-based index written as name[i] or name[i, j], 0 when
                         ///< absent; a literal's entry cell (Call): its row, 0 in a vector
  int symbolColumn = 0;  ///< Symbol: 1-based column written as name[i, j], 0 when absent
  int index = -1;        ///< Variable/Derivative: unknown index; Table/TableSlope: table id;
                         ///< External, Held: slot; a literal's cell (Call): its entry's or
                         ///< row's number
  int position = -1;     ///< 0-based character offset in the source text (-1 when synthesised)
  double value = 0.0;    ///< Constant
  std::string name;      ///< Symbol: identifier as written, e.g. "k", "m.p", "J[2]" -> name "J",
                         ///< symbolIndex 2; Call: the function's name
  Operands args;         ///< operands
};

namespace detail {
/// Frees `node` (its count has dropped to 0) and the operands it held last.
void destroyNode(const Node* node) noexcept;

inline void retainNode(const Node* node) noexcept {
  node->references.fetch_add(1, std::memory_order_relaxed);
}
inline void releaseNode(const Node* node) noexcept {
  if (node->references.fetch_sub(1, std::memory_order_acq_rel) == 1) destroyNode(node);
}
inline long nodeUseCount(const Node* node) noexcept {
  return node->references.load(std::memory_order_relaxed);
}
}  // namespace detail

}  // namespace ergon::expr
