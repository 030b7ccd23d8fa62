#pragma once
// Linear combinations: the linear structure of an expression, c0 + sum_k c_k t_k, collected
// through +, -, unary minus and products or quotients by constants, with equal terms merged.
// Substitution builds sums of sums (1 - (1 - q/0.01 - ...)); folding them keeps the
// reduction's definitions and equations small.

#include <vector>

#include "ergon/expr/node.h"

namespace ergon::expr {

/// One term of a linear combination: coefficient * term.
struct LinearTerm {
  ExprPtr term;        ///< a leaf, or an operator that is not linear in the sense above
  double coefficient;  ///< never 0 in a collected form
  int recipe = -1;     ///< under a recipe trace (recipe_trace.h): the coefficient's, -1 none
};

/// c0 + sum_k coefficient_k * term_k.
struct LinearForm {
  double constant = 0.0;
  int constantRecipe = -1;        ///< under a recipe trace: the constant's recipe, -1 when none
  std::vector<LinearTerm> terms;  ///< in order of first appearance, each term once
};

/// The linear structure of `e` at its top. Terms are merged when they are the same leaf (the
/// same unknown, derivative, time or external slot) or the very same node; terms whose
/// coefficients cancel are dropped. Walks with an explicit stack (no recursion).
LinearForm linearForm(const ExprPtr& e);

/// `form` as an expression: terms in order (coefficient 1 as the term itself, -1 as a
/// subtraction), the constant last; long sums as shallow trees.
ExprPtr fromLinearForm(const LinearForm& form);

/// `e` with every maximal linear subtree folded (fromLinearForm of its linearForm), the
/// operands of its non-linear terms folded too; shared subtrees are folded once. Returns `e`
/// itself when nothing folds.
ExprPtr foldLinear(const ExprPtr& e);

}  // namespace ergon::expr
