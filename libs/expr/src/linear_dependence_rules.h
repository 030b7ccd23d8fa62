#pragma once
// Private: how an operator's dependence on one leaf follows from its operands' (the rules of
// linearDependence() in differentiate.h) and the walk that applies them, shared by the tree
// and the graph versions.

#include "ergon/expr/differentiate.h"
#include "ergon/expr/recipe_trace.h"
#include "ergon/expr/resolve.h"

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

/// Under a recipe trace: `result`'s coefficient with its recipe, by the operations
/// combineDependence() applied (`firstRecipe`, `secondRecipe`: the constant operands').
inline void traceDependence(Op op, const LinearDependence& a, const LinearDependence& b,
                            const double* first, const double* second, int firstRecipe,
                            int secondRecipe, LinearDependence& result) {
  if (!result.contains || !result.linear) return;
  auto number = [](const LinearDependence& d) { return TracedNumber{d.coefficient, d.recipe}; };
  switch (op) {
    case Op::Neg:
      result.recipe = traced::apply(Op::Neg, number(a)).recipe;
      return;
    case Op::Add:
    case Op::Sub: {
      const TracedNumber sign{op == Op::Add ? 1.0 : -1.0, -1};
      result.recipe =
          traced::apply(Op::Add, number(a), traced::apply(Op::Mul, sign, number(b))).recipe;
      return;
    }
    case Op::Mul:
      if (a.contains && second)
        result.recipe = traced::apply(Op::Mul, number(a), {*second, secondRecipe}).recipe;
      else if (b.contains && first)
        result.recipe = traced::apply(Op::Mul, number(b), {*first, firstRecipe}).recipe;
      return;
    case Op::Div:
      if (a.contains && second)
        result.recipe = traced::apply(Op::Div, number(a), {*second, secondRecipe}).recipe;
      return;
    default:
      return;
  }
}

/// linearDependence() over any representation of expressions, bottom-up without recursion (an
/// operator waits on a stack while its operands' dependences are found): `view` gives op(x),
/// index(x), arity(x), arg(x, k) and constantOf(x) (the value of a Constant, else null) of its
/// node references `Ref`.
template <class Ref, class View>
LinearDependence linearDependenceOf(const View& view, Ref root, int index, bool isDerivative) {
  const Op leafOp = isDerivative ? Op::Derivative : Op::Variable;
  struct Pending {
    Ref node;
    size_t firstFound;
  };
  WalkStack<Pending, 32> pending;
  WalkStack<LinearDependence, 64> found;
  // A leaf's dependence at once; an operator's once its operands' are found.
  auto enter = [&](Ref x) {
    switch (view.op(x)) {
      case Op::Variable:
      case Op::Derivative:
        found.push_back(view.op(x) == leafOp && view.index(x) == index
                            ? LinearDependence{true, true, 1.0}
                            : LinearDependence{});
        return;
      case Op::Constant:
      case Op::Time:
      case Op::Symbol:
      case Op::External:
      case Op::Held:
        found.push_back({});
        return;
      default:
        pending.push_back({x, found.size()});
    }
  };
  enter(root);
  while (!pending.empty()) {
    const Pending top = pending.back();
    const size_t done = found.size() - top.firstFound;
    const auto count = static_cast<size_t>(view.arity(top.node));
    if (done < count) {
      enter(view.arg(top.node, done));
      continue;
    }
    pending.pop();
    const LinearDependence none{};
    bool any = false;
    for (size_t k = 0; k < count; ++k)
      any = any || found[top.firstFound + k].contains;
    const LinearDependence& a = count > 0 ? found[top.firstFound] : none;
    const LinearDependence& b = count > 1 ? found[top.firstFound + 1] : none;
    const double* first = count > 0 ? view.constantOf(view.arg(top.node, 0)) : nullptr;
    const double* second = count > 1 ? view.constantOf(view.arg(top.node, 1)) : nullptr;
    LinearDependence result = combineDependence(view.op(top.node), a, b, any, first, second);
    if (activeTrace())
      traceDependence(view.op(top.node), a, b, first, second,
                      first ? view.recipeOf(view.arg(top.node, 0)) : -1,
                      second ? view.recipeOf(view.arg(top.node, 1)) : -1, result);
    found.truncate(top.firstFound);
    found.push_back(result);
  }
  return found.pop();
}

}  // namespace ergon::expr::detail
