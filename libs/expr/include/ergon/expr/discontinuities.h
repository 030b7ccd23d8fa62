#pragma once
// Where expressions are not smooth: the switching points of comparisons, if(), min, max, abs,
// sign and table breakpoints. The solver stops at them (events) instead of stepping over.

#include <vector>

#include "ergon/expr/node.h"
#include "ergon/expr/table.h"

namespace ergon::expr {

/// The switching points of a list of expressions (the residuals of a DAE).
struct Discontinuities {
  /// A time [s] where a switching function of t alone (linear in t: a comparison of t with a
  /// constant, step/pulse/ramp, a table in t) changes sign.
  struct Time {
    double t = 0.0;     ///< [s]
    bool jump = false;  ///< values may jump (a condition); false: only slopes do (a kink)
  };
  /// The time events, sorted by time, each time once (a jump when any switch there is one).
  std::vector<Time> times;
  /// Switching functions g(t, y, y') whose zero crossings are events found by root finding:
  /// those that depend on unknowns, and those of t alone that are not linear in t.
  std::vector<ExprPtr> roots;
};

/// Collects the switching points of `expressions`: for a comparison or min/max of a and b
/// the function a - b, for abs and sign their argument, for a table x(s) - x_i at each
/// breakpoint x_i when its argument s is linear in t. Tables whose argument depends on
/// unknowns give no events (their breakpoints are stepped over, as before). Shared
/// subexpressions are visited once; a switch met twice (the same operator on operands of the
/// same structure, by a 64-bit structural hash) is kept once.
Discontinuities findDiscontinuities(const std::vector<ExprPtr>& expressions, const Tables& tables);

}  // namespace ergon::expr
