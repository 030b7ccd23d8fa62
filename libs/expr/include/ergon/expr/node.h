#pragma once
// Expression trees: immutable nodes shared by pointer.

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ergon::expr {

/// Kinds of expression node.
enum class Op {
  // Leaves
  Constant,  ///< value
  Symbol,    ///< name (unresolved identifier, possibly dotted, optional 1-based [index])
  Variable,  ///< index: unknown y[index] of a DAE
  Derivative,///< index: its time derivative y'[index]
  Time,      ///< the independent variable t
  External,  ///< index: a value set from outside between samples (IPC returns), held
             ///< constant between two exchanges; name: what it is ("vis.px")
  // Unary
  Neg, Not,
  // Binary
  Add, Sub, Mul, Div, Pow,
  Lt, Le, Gt, Ge, Eq, Ne,  ///< comparisons give 1 or 0
  And, Or,                 ///< logical, operands nonzero = true
  // Ternary
  If,        ///< if(cond, then, else)
  // Functions of one argument
  Sin, Cos, Tan, Asin, Acos, Atan, Exp, Log, Sqrt, Abs, Sign,
  // Functions of two arguments
  Atan2, Min, Max,
  // Piecewise-linear interpolation in table `index` (see Tables) at args[0]; TableSlope
  // is its derivative (slope of the segment), used by differentiation.
  Table, TableSlope,
};

struct Node;
using ExprPtr = std::shared_ptr<const Node>;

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
/// ordered so that a node with its shared_ptr control block fits a 128-byte block.)
struct Node {
  Op op = Op::Constant;
  int symbolIndex = 0;       ///< Symbol: 1-based index written as name[i], 0 when absent
  int index = -1;            ///< Variable/Derivative: unknown index; Table/TableSlope: table id; External: slot
  int position = -1;         ///< 0-based character offset in the source text (-1 when synthesised)
  double value = 0.0;        ///< Constant
  std::string name;          ///< Symbol: identifier as written, e.g. "k", "m.p", "J[2]" -> name "J", symbolIndex 2
  Operands args;             ///< operands
};

}  // namespace ergon::expr
