#pragma once
// Structural index reduction: Pantelides' differentiations followed by the dummy-derivative
// method (Mattsson and Soederlind), turning a DAE of index 2 or more into an index-1 DAE
// that IDA integrates and IDACalcIC initialises.

#include <string>
#include <vector>

#include "ergon/dae/equation_system.h"
#include "ergon/dae/structure.h"

namespace ergon::dae {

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
};

/// Differentiates the equations `structure` lists and selects dummy derivatives.
/// Throws InputError when the differentiated constraints are dependent (naming elements).
IndexReduction reduceIndex(const EquationSystem& system, const StructureReport& structure);

}  // namespace ergon::dae
