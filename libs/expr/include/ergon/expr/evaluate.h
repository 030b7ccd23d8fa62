#pragma once
// Direct (tree-walking) evaluation: for one-off values such as parameters and start values.
// Hot paths use Tape instead.

#include <cstdint>

#include "ergon/expr/node.h"
#include "ergon/expr/table.h"

namespace ergon::expr {

class Graph;
using NodeId = std::uint32_t;

/// Values of the leaves during evaluation.
struct EvalContext {
  double t = 0.0;
  const double* y = nullptr;   ///< unknowns, indexed by Variable
  const double* yp = nullptr;  ///< derivatives, indexed by Derivative
  const Tables* tables = nullptr;
  const double* externals = nullptr;  ///< values of External leaves, indexed by slot
  const double* modes = nullptr;      ///< values of Held relations, indexed by slot
};

/// Evaluates `e`; throws InternalError on an unresolved Symbol or a missing input array.
double evaluate(const ExprPtr& e, const EvalContext& context);
/// The same for the expression at node `root` of an arena (as its exported tree evaluates).
double evaluate(const Graph& g, NodeId root, const EvalContext& context);

}  // namespace ergon::expr
