#pragma once
// The compiled DAE: residual and sparse Jacobian as flat tapes, ready for the solver.
// Immutable once built; all mutable data lives in a workspace per evaluating thread.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ergon/dae/equation_system.h"
#include "ergon/expr/differentiate.h"
#include "ergon/expr/discontinuities.h"
#include "ergon/expr/tape.h"
#include "ergon/solver/dae_system.h"

namespace ergon::dae {

class CompiledDae : public solver::DaeSystem {
 public:
  /// Compiles `system` (square, Variable/Derivative leaves in 0..n-1).
  explicit CompiledDae(const EquationSystem& system);
  /// Compiles `system` from its arena: the tapes compiling treesOf(system) gives, instruction
  /// for instruction, without making the residuals' trees (only rows with a nonlinear
  /// Jacobian entry are exported, for expr::partials). A system with relations to hold
  /// (expr::holdRelations), or one compiled under a recipe trace, goes through its trees.
  explicit CompiledDae(const FlatSystem& system);

  int size() const override { return n_; }
  std::unique_ptr<solver::DaeWorkspace> makeWorkspace() const override;
  void residual(solver::DaeWorkspace& ws, double t, const double* y, const double* yp,
                double* r) const override;
  const solver::SparsePattern& jacobianPattern() const override { return pattern_; }
  void jacobian(solver::DaeWorkspace& ws, double t, const double* y, const double* yp, double cj,
                double* values) const override;
  const std::vector<double>& differentialIds() const override { return ids_; }
  std::string variableName(int i) const override;
  std::string variableElement(int i) const override;
  std::string equationElement(int i) const override;
  int relationCount() const override { return static_cast<int>(relationKinds_.size()); }
  void holdRelations(solver::DaeWorkspace& ws, const double* modes) const override;
  void evaluateRelations(solver::DaeWorkspace& ws, double t, const double* y, const double* yp,
                         double* values, double* g, double* scales) const override;
  double relationValueOnSide(int k, int side) const override;
  int relationSide(int k, double value) const override;
  std::string relationName(int k) const override;

  /// Start values: states from the model, guesses (0) for the rest; y'0 = 0.
  const std::vector<double>& startValues() const { return y0_; }
  int residualInstructions() const { return residualTape_->instructionCount(); }
  int jacobianInstructions() const { return jacobianTape_->instructionCount(); }
  const expr::Tape& residualTape() const { return *residualTape_; }
  const expr::Tape& jacobianTape() const { return *jacobianTape_; }
  /// The held relations' tape (their live values, switching functions and operand sizes).
  const expr::Tape& relationTape() const { return *relationTape_; }

  /// Compiled under a recipe trace (expr/recipe_trace.h): this DAE with the recipes' values
  /// `recipeValues` in the tapes' constant slots and the unknowns `unknowns` (the same ones,
  /// with their start values for those values): what compiling the system the trace's
  /// recipes make for them gives, when its guards hold, without compiling it again.
  std::shared_ptr<const CompiledDae> withRecipeValues(const std::vector<double>& recipeValues,
                                                      const std::vector<Unknown>& unknowns) const;

 private:
  /// The tapes of a system of trees (the first constructor; the second's fallback).
  void compileTrees(const EquationSystem& system);
  /// The pattern, the differential unknowns and the Jacobian's tape from each row's
  /// dependences; `residual(i)` gives row i as a tree, asked only for a row with a nonlinear
  /// entry.
  void compileJacobian(const std::vector<std::vector<expr::LeafDependence>>& dependences,
                       const std::function<const expr::ExprPtr&(int)>& residual);
  /// withRecipeValues(): everything of `other` but the tapes, with `unknowns`.
  CompiledDae(const CompiledDae& other, const std::vector<Unknown>& unknowns);
  /// The modes an evaluation through `ws` reads: those held in it, or the relations' live
  /// values at (t, y, y') when it holds none.
  const double* modesFor(solver::DaeWorkspace& ws, double t, const double* y,
                         const double* yp) const;

  int n_ = 0;
  std::vector<Unknown> unknowns_;
  std::shared_ptr<const UnknownNames> names_;  ///< what the unknowns' names are made from
  std::vector<std::string> equationElements_;
  expr::Tables tables_;
  std::unique_ptr<expr::Tape> residualTape_;
  /// Outputs 2k and 2k+1: dF/dy and dF/dy' of the k-th pattern entry.
  std::unique_ptr<expr::Tape> jacobianTape_;
  /// The held relations (expr::holdRelations): outputs k, m + k and 2m + k are relation k's
  /// live value, switching function and operand size.
  std::unique_ptr<expr::Tape> relationTape_;
  std::vector<expr::HeldRelations::Kind> relationKinds_;
  std::vector<std::string> relationNames_;
  solver::SparsePattern pattern_;
  std::vector<double> ids_;
  std::vector<double> y0_;
};

/// Evaluates a list of expressions over the unknowns (outputs, eliminated variables)
/// from a solution point, with its own compiled tape.
class OutputEvaluator {
 public:
  OutputEvaluator(const std::vector<expr::ExprPtr>& expressions, const expr::Tables& tables);
  OutputEvaluator(const OutputEvaluator&) = delete;
  OutputEvaluator& operator=(const OutputEvaluator&) = delete;
  int size() const { return tape_->outputCount(); }
  /// out has size(); scratch is internal, so one evaluator per thread.
  void evaluate(double t, const double* y, const double* yp, double* out);
  /// The same with the values of External leaves (IPC returns), indexed by slot.
  void evaluate(double t, const double* y, const double* yp, const double* externals, double* out);

 private:
  expr::Tables tables_;
  std::unique_ptr<expr::Tape> tape_;
  std::vector<double> scratch_;
};

}  // namespace ergon::dae
