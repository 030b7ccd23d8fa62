#pragma once
// Structural index reduction: Pantelides' differentiations followed by the dummy-derivative
// method (Mattsson and Soederlind), turning a DAE of index 2 or more into an index-1 DAE
// that IDA integrates and IDACalcIC initialises.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ergon/dae/equation_system.h"
#include "ergon/dae/structure.h"

namespace ergon::dae {

/// The differentiated equations and what choosing dummy derivatives needs (index_reduction.cpp):
/// shared, read only, by the reductions of one system at different choices.
struct DerivativeLevels;

struct IndexReduction {
  /// The index-1 system: the original equations, their time derivatives, and chain
  /// equations der(x^(k)) = x^(k+1) for states of higher order. In the time derivatives, the
  /// derivative x' of a state that an undifferentiated equation or a chain gives explicitly
  /// (c x' + g(t, y) = 0) is replaced by -g/c, so that the dummy derivatives are functions of
  /// t and y, not of the solver's difference quotient x'.
  EquationSystem system;
  /// For each unknown of the input system: its value (order 0) and its time derivative
  /// (order 1), as expressions of the new system's unknowns.
  std::vector<expr::ExprPtr> valueOf;
  std::vector<expr::ExprPtr> derivativeOf;
  /// Derivatives turned into algebraic unknowns, by name ("der(mass.p)").
  std::vector<std::string> dummyDerivatives;
  /// States of the input whose start value is now computed from the constraints.
  std::vector<std::string> statesMadeAlgebraic;

  /// Where the values of the input's unknowns and their derivatives are in a solution
  /// (y, y') of `system`: per input unknown, per order k = 0.. (up to the highest the
  /// differentiated equations use), y[unknown] or, for `derivative`, y'[unknown]. `state`
  /// marks a state of `system` (its y' is then the next order's value).
  struct Slot {
    int unknown = -1;
    bool derivative = false;
    bool state = false;
  };
  std::vector<std::vector<Slot>> slots;
  /// The dummy derivatives chosen (codes of the input's x_j^(k), internal to the reduction).
  std::vector<int> dummies;
  std::shared_ptr<const DerivativeLevels> levels;
};

/// The values of every input unknown and its derivatives at one instant t (internal layout).
struct SelectionPoint {
  double t = 0.0;  ///< [s]
  std::vector<double> values;
};

/// How well a choice of dummy derivatives is determined at a point: for each level of the
/// selection, an estimate of the smallest singular value of its dummy derivatives' columns of
/// the level's Jacobian with each row scaled to unit length (0: singular; the smallest |R_kk|
/// of their QR factorisation with column pivoting); the smallest over the levels.
/// `best` is that of the choice the selection makes at the point (`bestDummies`; empty, and
/// best 0, when the constraints are dependent there).
struct SelectionCheck {
  double current = 0.0;
  double best = 0.0;
  std::vector<int> bestDummies;
};

/// Differentiates the equations `structure` lists and selects dummy derivatives.
/// Throws InputError when the differentiated constraints are dependent (naming elements).
/// The choice is made at the start point (start values, derivatives 0).
IndexReduction reduceIndex(const EquationSystem& system, const StructureReport& structure);

/// An expression over the input system's unknowns (values and derivatives), rewritten over
/// the unknowns of `reduction.system`.
expr::ExprPtr overIndexReduction(const IndexReduction& reduction, const expr::ExprPtr& e);

/// What a run's state selection reads of `reduction` (the slots, the dummies and the
/// differentiated levels), for other parameter values under a recipe trace (a sweep's served
/// run): every tree rewritten by `rewrite` (a RecipeRewriter), the levels' compiled partials
/// with the recipes' values `recipeValues`. Needs `reduction.levels`.
IndexReduction withRecipeValues(const IndexReduction& reduction,
                                const std::function<expr::ExprPtr(const expr::ExprPtr&)>& rewrite,
                                const std::vector<double>& recipeValues);

/// Whether a run may need another choice of dummy derivatives (dynamic state selection):
/// another choice exists (some level has more candidates than equations) and the build's
/// choice is not regular at every point. A choice whose columns are, at every level, after
/// permutations triangular with non-zero constants on the diagonal (each dummy derivative
/// defined explicitly from the states and the dummies before it: a tree of joints, a
/// rotation made from a quaternion) never becomes singular, and is kept without being rated.
bool hasStateChoice(const IndexReduction& reduction);

/// The values of the input's unknowns and derivatives at a solution (y, y') of
/// `reduction.system`.
SelectionPoint selectionPoint(const IndexReduction& reduction, double t, const double* y,
                              const double* yp);

/// Writes the values at `point` into a solution (y, y') of `reduction.system` (the algebraic
/// unknowns' y' are left as they are).
void fillFromPoint(const IndexReduction& reduction, const SelectionPoint& point, double* y,
                   double* yp);

/// The quality of `reduction`'s choice at `point` (SelectionCheck::current alone).
double selectionQuality(const IndexReduction& reduction, const SelectionPoint& point);

/// The quality of `reduction`'s choice at `point`, and the choice the selection would make
/// there with its quality.
SelectionCheck checkSelection(const IndexReduction& reduction, const SelectionPoint& point);

/// The same differentiated equations with the dummy derivatives `dummies` (from
/// SelectionCheck::bestDummies).
IndexReduction reselect(const IndexReduction& reduction, const std::vector<int>& dummies);

}  // namespace ergon::dae
