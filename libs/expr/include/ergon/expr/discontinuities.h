#pragma once
// Where expressions are not smooth: the switching points of comparisons, if(), min, max, abs,
// sign and table breakpoints. The solver stops at them (events) instead of stepping over.

#include <vector>

#include "ergon/expr/graph.h"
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

/// Discontinuity locking: the relations of unknowns in a list of expressions, each replaced by
/// a Held leaf whose value a run keeps between events (its mode array), so that the
/// expressions are smooth between events. Held are the switches that give root functions of
/// unknowns in findDiscontinuities: comparisons (<, <=, >, >=), sign, and if() conditions that
/// are not themselves logic, whose operands depend on unknowns; those of t alone stay as they
/// are (time events are exact).
struct HeldRelations {
  /// What a held relation's value is on either side of the zero of its switching function g.
  enum class Kind : unsigned char {
    Greater,  ///< a > b, a >= b: 1 where g = a - b > 0, 0 where g < 0
    Less,     ///< a < b, a <= b: 1 where g = a - b < 0, 0 where g > 0
    Sign,     ///< sign(a): the sign of g = a
    NonZero,  ///< an if() condition a that is not logic: 1 where g = a is not 0
  };
  struct Relation {
    Kind kind = Kind::Greater;
    ExprPtr value;      ///< its value as written, over the unknowns (every relation live)
    ExprPtr switching;  ///< g over the unknowns and the other relations' Held leaves
    ExprPtr scale;      ///< |a| + |b| (sign, if: |a|) likewise: its operands' size
  };
  /// The expressions given, each held relation a Held leaf (slot: its index in relations).
  std::vector<ExprPtr> expressions;
  /// The held relations by slot; one that holds another comes after it. The same operator on
  /// the same operand nodes (or constants of the same value) is one relation.
  std::vector<Relation> relations;
};

/// Replaces the relations of unknowns in `expressions` by Held leaves (HeldRelations).
HeldRelations holdRelations(const std::vector<ExprPtr>& expressions);

/// Whether the expressions at `roots` of an arena hold an operator holdRelations may hold (a
/// comparison, sign, if): when not, holdRelations leaves their trees as they are and finds
/// no relation.
bool mayHoldRelations(const Graph& g, const std::vector<NodeId>& roots);

/// Whether they hold an operator findDiscontinuities looks at (comparisons, min, max, abs,
/// sign, if, tables): when not, their trees have no switching points.
bool maySwitch(const Graph& g, const std::vector<NodeId>& roots);

/// The value a relation of `kind` takes on side `side` of its switching function's zero
/// (+1: g > 0, -1: g < 0).
double heldValueOnSide(HeldRelations::Kind kind, int side);

/// The side of g's zero (+1, -1; 0 when neither, a sign or if() condition at 0) on which a
/// relation of `kind` has the value `value`.
int sideOfHeldValue(HeldRelations::Kind kind, double value);

/// Collects the switching points of `expressions`: for a comparison or min/max of a and b
/// the function a - b, for abs and sign their argument, for a table x(s) - x_i at each
/// breakpoint x_i when its argument s is linear in t. Tables whose argument depends on
/// unknowns give no events (their breakpoints are stepped over, as before). Shared
/// subexpressions are visited once; a switch met twice (the same operator on operands of the
/// same structure, by a 64-bit structural hash) is kept once.
/// With `rootsOfUnknowns` false the switches that holdRelations holds give no root functions
/// (the run's held relations have their own).
Discontinuities findDiscontinuities(const std::vector<ExprPtr>& expressions, const Tables& tables,
                                    bool rootsOfUnknowns = true);

}  // namespace ergon::expr
