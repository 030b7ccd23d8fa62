#pragma once
// The pipeline from a model file to a compiled DAE: load, flatten, reduce, analyse, compile.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ergon/dae/causality.h"
#include "ergon/dae/compiled_dae.h"
#include "ergon/dae/flatten.h"
#include "ergon/dae/index_reduction.h"
#include "ergon/dae/reduction.h"
#include "ergon/dae/structure.h"
#include "ergon/expr/discontinuities.h"
#include "ergon/model/document.h"

namespace ergon::dae {

struct BuildOptions {
  std::map<std::string, double> overrides;  ///< --set NAME=VALUE
  /// --set NAME=[a, b, c] or [[a, b], [c, d]], shaped as the value it replaces.
  std::map<std::string, ArrayParameter> arrayOverrides;
  std::vector<std::string> libraryDirs;  ///< empty: the default search (see ComponentLibrary)
  /// False for a program that only runs the model (`ergon run` without --all): the build
  /// frees what only listings need (the flat system and bond graph, the expression arena,
  /// the reduction, the structure reports; the causality report is not made at all) before
  /// it compiles, and the solved system's equations after, so that compiling and running
  /// reuse that memory. The model then runs as any other, but `listable` is false:
  /// allVariableNames, allVariableExpressions and solvedExpression refuse, and listings have
  /// nothing to list.
  bool keepForListings = true;
};

/// Everything the front ends show or run. Immutable after buildModel returns; several runs
/// may share one.
struct BuiltModel {
  std::string file;
  /// What is kept of the document: its name, run settings and declared outputs (as written,
  /// with their units). The document itself is not kept: nothing of a run needs it, and a
  /// large model's document is tens of megabytes.
  std::string name;
  model::RunSettings run;
  std::vector<model::Output> declaredOutputs;
  FlatModel flat;
  ReducedSystem reduced;
  /// Structure of the model's full acausal system (its structural index is the model's).
  StructureReport structure;
  /// Structure of the reduced system; its differentiations drive the index reduction.
  StructureReport reducedStructure;
  /// SCAP on the flat bond graph (diagnostic; empty when built without keepForListings).
  CausalityReport causality;
  /// Index reduction, done when the reduced system has constraints to differentiate.
  bool indexReduced = false;
  IndexReduction indexReduction;
  /// The index-1 system the solver integrates: `reduced.system`, or the index-reduced one.
  EquationSystem solvedSystem;
  std::shared_ptr<const CompiledDae> dae;
  std::vector<std::string> outputNames;
  std::vector<expr::ExprPtr> outputExpressions;  ///< over the unknowns of solvedSystem
  /// IPC blocks, their inputs over the unknowns of solvedSystem (flat.ipcBlocks has them
  /// over the flat unknowns); outputs read their returns as External slots.
  std::vector<IpcBlock> ipcBlocks;
  /// A state whose start value the constraints fix after index reduction: the value the
  /// model gave, and its value over the solved system's unknowns (a run compares the two).
  struct ConstrainedStart {
    std::string name;
    double given = 0.0;
    std::int32_t givenRecipe = -1;  ///< under a recipe trace: the recipe of `given` (-1: none)
    expr::ExprPtr value;
  };
  std::vector<ConstrainedStart> constrainedStarts;
  /// A position-level constraint (a rigid C, "q" of its inputs = 0): the element and the
  /// residual q over the solved system's unknowns [the unit of q]. A run assembles the start
  /// positions onto it and refuses to start where it cannot be met.
  struct PositionConstraint {
    std::string element;
    expr::ExprPtr residual;
  };
  std::vector<PositionConstraint> positionConstraints;
  /// The switching points of the solved equations (time events, and switching functions
  /// whose zero crossings are state events), over the solved system's unknowns; found by the
  /// build, so that a model built only to run keeps them.
  expr::Discontinuities switching;
  /// One of the model's own events over the solved system's unknowns: it happens where
  /// `rise` rises through zero (its condition becomes true), and sets each state (a solved
  /// unknown the solver integrates) to its new value, computed from the values before it.
  struct SolvedEvent {
    std::string when;  ///< the condition as written
    expr::ExprPtr rise;
    std::vector<std::pair<int, expr::ExprPtr>> reinit;
  };
  std::vector<SolvedEvent> events;
  /// What a run needs to change the choice of states (dynamic state selection, when index
  /// reduction had a choice): the outputs, the ipc blocks' inputs and the position
  /// constraints' residuals over the unknowns of the reduced system, before index reduction.
  struct BeforeIndexReduction {
    std::vector<expr::ExprPtr> outputs;
    std::vector<std::vector<expr::ExprPtr>> ipcInputs;
    std::vector<expr::ExprPtr> positionConstraints;
  };
  std::shared_ptr<const BeforeIndexReduction> beforeIndexReduction;
  /// False when built with BuildOptions::keepForListings false: the flat system, the
  /// reduction and the solved system's equations are gone (listings and every-variable runs
  /// need them).
  bool listable = true;
  double buildSeconds = 0.0;  ///< load to compiled DAE [s]
  /// Wall time of each step of the build [s], in order ("flatten", "reduce", ...).
  std::vector<std::pair<std::string, double>> phaseSeconds;
};

/// An expression over the flat system's unknowns (as outputs are written), rewritten over
/// the unknowns of `model.solvedSystem`.
expr::ExprPtr solvedExpression(const BuiltModel& model, const expr::ExprPtr& e);
/// solvedExpression for many expressions at once (the eliminated unknowns they share are
/// resolved once).
std::vector<expr::ExprPtr> solvedExpressions(const BuiltModel& model,
                                             const std::vector<expr::ExprPtr>& exprs);

/// The first half of solvedExpressions: over the unknowns of `model.reduced.system`.
std::vector<expr::ExprPtr> reducedExpressions(const BuiltModel& model,
                                              const std::vector<expr::ExprPtr>& exprs);

/// The model a run continues with when its states are chosen anew (dynamic state selection):
/// the same equations with the dummy derivatives `dummies` (SelectionCheck::bestDummies),
/// compiled, its outputs, ipc inputs, position constraints and switching points over the
/// new unknowns. Needs `model.beforeIndexReduction`; the result is not listable and has no
/// events of its own.
BuiltModel withStateChoice(const BuiltModel& model, const std::vector<int>& dummies);

/// Every original unknown's name, in the flat system's order (made on request: large models
/// have many).
std::vector<std::string> allVariableNames(const BuiltModel& model);

/// Every original unknown's value over the solved system's unknowns, in allVariableNames order
/// (computed on request: large models have many).
std::vector<expr::ExprPtr> allVariableExpressions(const BuiltModel& model);

/// Start guesses for the algebraic unknowns of `system` without a given start value, from
/// the equations linear in them (as the build makes them, after index reduction). A build
/// made once for many runs (libs/sweep) makes them again for each run's equations.
void guessStartValues(EquationSystem& system);
/// The same for a system in an arena (the same guesses as for its trees, treesOf(system)).
void guessStartValues(FlatSystem& system);

/// Builds from a file. Throws InputError (file, component, element, position) for bad
/// models, including structurally singular ones.
BuiltModel buildModel(const std::string& file, const BuildOptions& options = {});

/// Builds from a document already in memory (the editor); `file` locates references. The
/// document is freed once flattened (pass an rvalue to hand it over instead of copying it).
BuiltModel buildModel(model::Component document, const std::string& file,
                      const BuildOptions& options = {});

}  // namespace ergon::dae
