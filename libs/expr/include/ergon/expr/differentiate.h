#pragma once
// Symbolic differentiation.

#include <cstdint>
#include <functional>
#include <vector>

#include "ergon/expr/node.h"

namespace ergon::expr {

class Graph;
using NodeId = std::uint32_t;

/// Total derivative by the chain rule: d e = sum over leaves L of (de/dL) * leafDerivative(L).
/// `leafDerivative` gives the derivative of each leaf (Variable, Derivative, Time, Symbol;
/// nullptr means zero). Examples:
///  - partial derivative by y[j]: Variable j -> 1, everything else -> nullptr;
///  - time derivative: Time -> 1, Variable i -> Derivative i, ...
/// Non-smooth functions: abs' = sign, sign' = 0, comparisons' = 0, min/max/if differentiate
/// branch-wise (if(c, a', b')), Table -> TableSlope * arg'.
ExprPtr differentiate(const ExprPtr& e,
                      const std::function<ExprPtr(const Node& leaf)>& leafDerivative);

/// Partial derivative by the unknown y[index] (isDerivative false) or y'[index] (true).
ExprPtr partial(const ExprPtr& e, int index, bool isDerivative);

/// An unknown's leaf: y[index] (isDerivative false) or y'[index] (true).
struct UnknownLeaf {
  int index = -1;
  bool isDerivative = false;
};

/// partial() by each of `leaves` in one walk of `e` (the Jacobian's rows): entry k is
/// partial(e, leaves[k].index, leaves[k].isDerivative) made by the same rules, operand by
/// operand, except that a subtree without the leaf is not differentiated (its derivative is
/// the constant 0), so the walk costs the sum over nodes of the leaves below each, not the
/// number of leaves times the size of `e`. Where partial() builds a derivative that is zero
/// without folding to the constant (if(c, 0, 0) of a condition without the leaf), this gives
/// the constant: the same values wherever the expressions are finite.
std::vector<ExprPtr> partials(const ExprPtr& e, const std::vector<UnknownLeaf>& leaves);

/// How `e` depends on the leaf y[index] (or y'[index]): through +, -, unary minus and
/// products or quotients by constants only (`linear`, with the constant `coefficient`),
/// otherwise (`linear` false), or not at all (`contains` false). A cheap structural test,
/// no derivative is built.
struct LinearDependence {
  bool contains = false;
  bool linear = true;
  double coefficient = 0.0;
  /// Under a recipe trace (recipe_trace.h): the coefficient's recipe, -1 when none.
  int recipe = -1;
};
LinearDependence linearDependence(const ExprPtr& e, int index, bool isDerivative);

/// linearDependence() for every Variable and Derivative leaf of `e` in one walk (the
/// Jacobian of a large model asks it for every entry): one entry per leaf, sorted by index,
/// a Variable before the Derivative of the same index; each `dependence` is bit for bit what
/// linearDependence(e, index, isDerivative) gives, but for the sign of a zero coefficient.
struct LeafDependence {
  int index = -1;
  bool isDerivative = false;
  LinearDependence dependence;
};
std::vector<LeafDependence> linearDependences(const ExprPtr& e);
/// linearDependences() of the expression at node `root` of an arena: what the same walk gives
/// for the tree TreeExporter makes of it.
std::vector<LeafDependence> linearDependences(const Graph& g, NodeId root);

}  // namespace ergon::expr
