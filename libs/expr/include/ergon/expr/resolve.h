#pragma once
// Rewriting expressions: resolving symbols, substituting leaves.

#include <functional>
#include <optional>

#include "ergon/expr/node.h"

namespace ergon::expr {

/// Rebuilds `e` bottom-up, replacing each leaf for which `replace` returns a node;
/// leaves for which it returns nullptr stay. Operators are rebuilt with the folding builders.
ExprPtr substitute(const ExprPtr& e, const std::function<ExprPtr(const Node& leaf)>& replace);

/// Resolves every Symbol through `lookup`; a symbol it returns nullptr for is reported by
/// throwing ParseError("unknown name 'x'") at the symbol's position.
/// Built-in names are offered to `lookup` first; when it returns nullptr for "pi" or "e"
/// they become constants, and "t" becomes the Time node.
ExprPtr resolveSymbols(const ExprPtr& e, const std::function<ExprPtr(const Node& symbol)>& lookup);

/// Calls `visit(const Node&)` for every node, parents before children, at each use of a
/// shared subtree. (Templates, so that the visitor is inlined: the build walks every
/// equation of large models several times.)
template <class Visit>
void forEachNode(const Node& e, Visit&& visit) {
  visit(e);
  for (const auto& a : e.args) forEachNode(*a, visit);
}
template <class Visit>
void forEachNode(const ExprPtr& e, Visit&& visit) {
  forEachNode(*e, visit);
}

/// True when some node satisfies `pred(const Node&)`.
template <class Pred>
bool containsNode(const Node& e, Pred&& pred) {
  if (pred(e)) return true;
  for (const auto& a : e.args)
    if (containsNode(*a, pred)) return true;
  return false;
}
template <class Pred>
bool containsNode(const ExprPtr& e, Pred&& pred) {
  return containsNode(*e, pred);
}

/// Number of nodes (a measure of size used to limit substitution).
int nodeCount(const ExprPtr& e);

/// Readable infix text with the minimum of parentheses; Variable/Derivative leaves are
/// printed through `leafName` (default "y[i]" and "der(y[i])").
std::string toString(const ExprPtr& e, const std::function<std::string(const Node& leaf)>& leafName = {});

}  // namespace ergon::expr
