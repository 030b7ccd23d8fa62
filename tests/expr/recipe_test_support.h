#pragma once
// Helpers of the recipe-trace tests (recipe_trace_test.cpp, tape_recipe_test.cpp): a bitwise
// comparison of doubles and the traced parameter k as a tagged constant.

#include <cstring>

#include "ergon/expr/builders.h"
#include "ergon/expr/recipe_trace.h"

namespace ergon::expr::recipe_test {

// The same bits.
inline bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// The traced parameter k's value as a constant with its leaf recipe.
inline ExprPtr parameter(RecipeTrace& trace, double value) {
  ExprPtr c = constant(value);
  trace.tag(c, trace.leaf(0));
  return c;
}

}  // namespace ergon::expr::recipe_test
