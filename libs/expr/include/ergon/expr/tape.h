#pragma once
// Compiled expressions: a flat instruction list over a register file. Evaluation walks no
// tree and allocates nothing; common subexpressions are computed once.

#include <utility>
#include <vector>

#include "ergon/expr/evaluate.h"
#include "ergon/expr/node.h"

namespace ergon::expr {

class Tape {
 public:
  /// Compiles the expressions; output k of evaluate() is outputs[k].
  /// `tables` must outlive the tape (it is referenced, not copied).
  explicit Tape(const std::vector<ExprPtr>& outputs, const Tables* tables = nullptr);

  int outputCount() const { return static_cast<int>(outputRegisters_.size()); }
  int instructionCount() const { return static_cast<int>(code_.size()); }
  /// Size of the scratch buffer evaluate() needs.
  int registerCount() const { return registerCount_; }

  /// Evaluates all outputs into out[0..outputCount). `scratch` holds registerCount() doubles
  /// owned by the caller (one per thread), so the tape itself stays immutable.
  void evaluate(double t, const double* y, const double* yp, double* scratch, double* out) const;
  /// The same with values for External leaves, indexed by slot.
  void evaluate(double t, const double* y, const double* yp, const double* externals,
                double* scratch, double* out) const;
  /// The same with the values of Held relations, indexed by slot (the run's mode array,
  /// discontinuities.h: holdRelations); either array may be null when no leaf reads it.
  void evaluate(double t, const double* y, const double* yp, const double* externals,
                const double* modes, double* scratch, double* out) const;
  /// True when some output depends on an External leaf.
  bool usesExternals() const;

  /// The tape's constant table: the value of each Constant instruction, in tape order.
  std::vector<double> constants() const;
  /// Compiled under a recipe trace (recipe_trace.h): the constant slots whose values have a
  /// recipe, as (instruction, recipe); empty without a trace.
  const std::vector<std::pair<int, int>>& recipeSlots() const { return recipeSlots_; }
  /// A copy whose constant slots with a recipe hold the recipes' values `recipeValues`
  /// (RecipeTrace::evaluate), evaluating with `tables` (which must outlive it): the tape the
  /// same expressions with those values compile to, when the trace's guards hold.
  Tape withRecipeValues(const std::vector<double>& recipeValues, const Tables* tables) const;

  struct Instruction {
    Op op;
    int dst;
    int a = -1, b = -1,
        c = -1;          ///< operand registers, or leaf index for Variable/Derivative, table id
    double value = 0.0;  ///< Constant
  };

 private:
  std::vector<Instruction> code_;
  std::vector<int> outputRegisters_;
  int registerCount_ = 0;
  const Tables* tables_ = nullptr;
  std::vector<std::pair<int, int>> recipeSlots_;  ///< (instruction, recipe) under a trace
};

}  // namespace ergon::expr
