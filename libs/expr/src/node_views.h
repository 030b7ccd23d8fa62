#pragma once
// Private: an expression tree and an arena's nodes read the same way, for the walks written
// once for both (evaluation, the linearity tests, the tapes): a view gives a node's operator,
// operands and payload by reference (a node's address, or its id in the arena).

#include <cstddef>
#include <string>

#include "ergon/expr/graph.h"
#include "ergon/expr/node.h"
#include "ergon/expr/recipe_trace.h"

namespace ergon::expr::detail {

/// A tree, its nodes by address.
struct TreeView {
  using Ref = const Node*;
  static Op op(Ref n) { return n->op; }
  static size_t arity(Ref n) { return n->args.size(); }
  static Ref arg(Ref n, size_t k) { return n->args[k].get(); }
  static double value(Ref n) { return n->value; }
  static int index(Ref n) { return n->index; }
  static const std::string& name(Ref n) { return n->name; }
  /// The value of a constant; null for any other node.
  static const double* constantOf(Ref n) { return n->op == Op::Constant ? &n->value : nullptr; }
  /// A constant's recipe under the active recipe trace (-1: none, or no trace).
  static int recipeOf(Ref n) {
    const RecipeTrace* trace = activeTrace();
    return trace && n->op == Op::Constant ? trace->recipeOf(n) : -1;
  }
};

/// An arena's nodes, by id.
struct GraphView {
  using Ref = NodeId;
  const Graph* g;
  Op op(Ref id) const { return g->op(id); }
  size_t arity(Ref id) const { return static_cast<size_t>(g->arity(id)); }
  Ref arg(Ref id, size_t k) const { return g->arg(id, static_cast<int>(k)); }
  double value(Ref id) const { return g->value(id); }
  int index(Ref id) const { return g->index(id); }
  const std::string& name(Ref id) const { return g->name(id); }
  /// The value of a constant; null for any other node.
  const double* constantOf(Ref id) const {
    return g->isConstant(id) ? &g->constantValue(id) : nullptr;
  }
  /// A constant's recipe (Graph::recipeOf).
  int recipeOf(Ref id) const { return g->recipeOf(id); }
};

}  // namespace ergon::expr::detail
