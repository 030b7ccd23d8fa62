#pragma once
// Expression trees: immutable nodes shared by pointer.

#include <memory>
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

/// One node. Leaves use `value`, `name` or `index`; operators use `args`.
struct Node {
  Op op = Op::Constant;
  double value = 0.0;        ///< Constant
  std::string name;          ///< Symbol: identifier as written, e.g. "k", "m.p", "J[2]" -> name "J", symbolIndex 2
  int symbolIndex = 0;       ///< Symbol: 1-based index written as name[i], 0 when absent
  int index = -1;            ///< Variable/Derivative: unknown index; Table/TableSlope: table id; External: slot
  int position = -1;         ///< 0-based character offset in the source text (-1 when synthesised)
  std::vector<ExprPtr> args; ///< operands
};

}  // namespace ergon::expr
