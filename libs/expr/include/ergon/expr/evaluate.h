#pragma once
// Direct (tree-walking) evaluation: for one-off values such as parameters and start values.
// Hot paths use Tape instead.

#include "ergon/expr/node.h"
#include "ergon/expr/table.h"

namespace ergon::expr {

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

}  // namespace ergon::expr
