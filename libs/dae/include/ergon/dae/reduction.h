#pragma once
// Reduction before solving: alias elimination (junction equalities), constant folding and
// substitution of trivially solvable equations.

#include <memory>
#include <string>
#include <vector>

#include "ergon/dae/equation_system.h"
#include "ergon/expr/builders.h"
#include "ergon/expr/graph.h"

namespace ergon::dae {

struct ReductionOptions {
  /// Largest definition (in expression nodes) that is substituted into other equations.
  int maxDefinitionSize = 24;
  /// Largest equation (in nodes) that substitution may grow to.
  int maxEquationSize = 400;
  /// Whether the remaining equations are exported as trees (ReducedSystem::system's
  /// equations, what listings, index reduction and the editor read); false for a model built
  /// only to run, which compiles them from the arena (ReducedSystem::remaining).
  bool treeResiduals = true;
};

struct ReducedSystem {
  /// The remaining unknowns and equations (indices renumbered 0..n-1), the residuals as
  /// trees (no equations when built without ReductionOptions::treeResiduals).
  EquationSystem system;
  /// The same unknowns and equations with the residuals as nodes of `graph` (sharing its
  /// arena): what the tapes compile from (CompiledDae(const FlatSystem&)).
  FlatSystem remaining;
  /// For every original unknown: its index in `system`, or -1 when eliminated.
  std::vector<int> reducedIndex;
  /// The arena of the reduction: every definition below is a node of it. Immutable once
  /// reduce() returns (shared by copies of the system).
  std::shared_ptr<const expr::Graph> graph;
  /// For every eliminated original unknown: its definition over original unknowns (which may
  /// be eliminated too), a node of `graph`; expr::kNoNode for kept unknowns.
  std::vector<expr::NodeId> definition;

  /// The value of original unknown `v` as an expression of the remaining unknowns
  /// (Variable/Derivative leaves in reduced numbering); kept unknowns map to themselves.
  /// Resolved on request (nothing is cached: the system stays immutable and shareable), so
  /// building a model costs nothing for the thousands of eliminated unknowns nobody asks about.
  expr::ExprPtr valueOf(int v) const;
  /// valueOf for many unknowns at once, resolving shared definitions once.
  std::vector<expr::ExprPtr> valuesOf(const std::vector<int>& unknowns) const;
  int aliasCount = 0;        ///< unknowns eliminated as +-another unknown or a constant
  int substitutedCount = 0;  ///< unknowns eliminated by substituting their definition
  int removedEquations = 0;
};

/// Reduces `full`. Throws InputError when an equation reduces to a contradiction (0 = c,
/// c != 0), naming its element.
/// The reduction's nodes are made in full's arena (see FlatSystem).
ReducedSystem reduce(const FlatSystem& full, const ReductionOptions& options = {});
/// The same for a system of trees (flatSystemOf(full), reduced).
ReducedSystem reduce(const EquationSystem& full, const ReductionOptions& options = {});

}  // namespace ergon::dae
