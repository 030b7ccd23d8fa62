#pragma once
// Private: the numeric meaning of each operator, shared by constant folding, tree evaluation
// and the tape so that all three give bit-identical results; which operators give truth values.

#include <cmath>

#include "ergon/expr/node.h"

namespace ergon::expr::detail {

/// Sign with sign(0) = 0 and sign(NaN) = NaN.
inline double signOf(double a) {
  if (a > 0.0) return 1.0;
  if (a < 0.0) return -1.0;
  return a == 0.0 ? 0.0 : a;
}

/// Truth value of an operand: nonzero (including NaN) is true.
inline bool truthOf(double a) {
  return a != 0.0;
}

/// Operators of one argument (Neg, Not and the one-argument functions).
inline double applyUnary(Op op, double a) {
  switch (op) {
    case Op::Neg:
      return -a;
    case Op::Not:
      return truthOf(a) ? 0.0 : 1.0;
    case Op::Sin:
      return std::sin(a);
    case Op::Cos:
      return std::cos(a);
    case Op::Tan:
      return std::tan(a);
    case Op::Asin:
      return std::asin(a);
    case Op::Acos:
      return std::acos(a);
    case Op::Atan:
      return std::atan(a);
    case Op::Exp:
      return std::exp(a);
    case Op::Log:
      return std::log(a);
    case Op::Sqrt:
      return std::sqrt(a);
    case Op::Abs:
      return std::fabs(a);
    case Op::Sign:
      return signOf(a);
    default:
      return std::nan("");
  }
}

/// Operators of two arguments. Min/Max are defined as if(a < b, a, b) and if(a > b, a, b),
/// matching their derivatives.
inline double applyBinary(Op op, double a, double b) {
  switch (op) {
    case Op::Add:
      return a + b;
    case Op::Sub:
      return a - b;
    case Op::Mul:
      return a * b;
    case Op::Div:
      return a / b;
    case Op::Pow:
      return std::pow(a, b);
    case Op::Lt:
      return a < b ? 1.0 : 0.0;
    case Op::Le:
      return a <= b ? 1.0 : 0.0;
    case Op::Gt:
      return a > b ? 1.0 : 0.0;
    case Op::Ge:
      return a >= b ? 1.0 : 0.0;
    case Op::Eq:
      return a == b ? 1.0 : 0.0;
    case Op::Ne:
      return a != b ? 1.0 : 0.0;
    case Op::And:
      return truthOf(a) && truthOf(b) ? 1.0 : 0.0;
    case Op::Or:
      return truthOf(a) || truthOf(b) ? 1.0 : 0.0;
    case Op::Atan2:
      return std::atan2(a, b);
    case Op::Min:
      return a < b ? a : b;
    case Op::Max:
      return a > b ? a : b;
    default:
      return std::nan("");
  }
}

/// Number of operands `op` takes (0 for leaves).
inline int arityOf(Op op) {
  switch (op) {
    case Op::Constant:
    case Op::Symbol:
    case Op::Variable:
    case Op::Derivative:
    case Op::Time:
    case Op::External:
    case Op::Held:
      return 0;
    case Op::Add:
    case Op::Sub:
    case Op::Mul:
    case Op::Div:
    case Op::Pow:
    case Op::Lt:
    case Op::Le:
    case Op::Gt:
    case Op::Ge:
    case Op::Eq:
    case Op::Ne:
    case Op::And:
    case Op::Or:
    case Op::Atan2:
    case Op::Min:
    case Op::Max:
      return 2;
    case Op::If:
      return 3;
    case Op::Call:
      return -1;  // varies with the function; only in parsed trees
    default:
      return 1;
  }
}

// Whether an operator's value is a truth value (a comparison or logic: 0 or 1).
inline bool isTruthValue(Op op) {
  switch (op) {
    case Op::Lt:
    case Op::Le:
    case Op::Gt:
    case Op::Ge:
    case Op::Eq:
    case Op::Ne:
    case Op::And:
    case Op::Or:
    case Op::Not:
      return true;
    default:
      return false;
  }
}

}  // namespace ergon::expr::detail
