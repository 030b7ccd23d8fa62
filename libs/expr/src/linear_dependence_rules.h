#pragma once
// Private: how an operator's dependence on one leaf follows from its operands' (the rules of
// linearDependence() in differentiate.h), shared by the tree and the graph versions.

#include "ergon/expr/differentiate.h"

namespace ergon::expr::detail {

/// The dependence of an `op` node from its first two operands' (`a`, `b`; `any`: whether some
/// operand contains the leaf); `first` and `second` point at the operands' values when they
/// are constants, else are null.
inline LinearDependence combineDependence(Op op, const LinearDependence& a,
                                          const LinearDependence& b, bool any, const double* first,
                                          const double* second) {
  switch (op) {
    case Op::Neg:
      return {a.contains, a.linear, -a.coefficient};
    case Op::Add:
    case Op::Sub: {
      const double sign = op == Op::Add ? 1.0 : -1.0;
      return {a.contains || b.contains, a.linear && b.linear, a.coefficient + sign * b.coefficient};
    }
    case Op::Mul:
      if (!a.contains && !b.contains) return {};
      if (a.contains && !b.contains && second) return {true, a.linear, a.coefficient * *second};
      if (b.contains && !a.contains && first) return {true, b.linear, b.coefficient * *first};
      return {true, false, 0.0};
    case Op::Div:
      if (!a.contains && !b.contains) return {};
      if (a.contains && !b.contains && second) return {true, a.linear, a.coefficient / *second};
      return {true, false, 0.0};
    default:
      return any ? LinearDependence{true, false, 0.0} : LinearDependence{};
  }
}

}  // namespace ergon::expr::detail
