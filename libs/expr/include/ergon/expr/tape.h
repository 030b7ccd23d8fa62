#pragma once
// Compiled expressions: a flat instruction list over a register file. Evaluation walks no
// tree and allocates nothing; common subexpressions are computed once.

#include <memory>
#include <utility>
#include <vector>

#include "ergon/expr/evaluate.h"
#include "ergon/expr/graph.h"
#include "ergon/expr/node.h"

namespace ergon::expr {

class TapeCompiler;

class Tape {
 public:
  /// Compiles the expressions; output k of evaluate() is outputs[k].
  /// `tables` must outlive the tape (it is referenced, not copied).
  explicit Tape(const std::vector<ExprPtr>& outputs, const Tables* tables = nullptr);
  /// Compiles nodes of an expression arena: output k is the node outputs[k]. The same
  /// instructions, in the same order, as compiling the trees TreeExporter makes of them.
  Tape(const Graph& graph, const std::vector<NodeId>& outputs, const Tables* tables = nullptr);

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
  /// The instructions in evaluation order, and the register of each output.
  const std::vector<Instruction>& instructions() const { return code_; }
  const std::vector<int>& outputRegisters() const { return outputRegisters_; }

 private:
  friend class TapeCompiler;
  Tape(std::vector<Instruction> code, std::vector<int> outputRegisters, const Tables* tables,
       std::vector<std::pair<int, int>> recipeSlots);
  std::vector<Instruction> code_;
  std::vector<int> outputRegisters_;
  int registerCount_ = 0;
  const Tables* tables_ = nullptr;
  std::vector<std::pair<int, int>> recipeSlots_;  ///< (instruction, recipe) under a trace
};

/// A tape compiled output by output from trees, arena nodes and constants in any mix (the
/// Jacobian: arena residuals' linear coefficients beside partial derivatives). Each output
/// compiles to what the same expression as a tree would: an instruction per distinct
/// subexpression, in the order of a post-order walk, equal instructions merged.
class TapeCompiler {
 public:
  /// `tables` must outlive the tape.
  explicit TapeCompiler(const Tables* tables = nullptr);
  ~TapeCompiler();
  TapeCompiler(const TapeCompiler&) = delete;
  TapeCompiler& operator=(const TapeCompiler&) = delete;

  /// The next output: a tree.
  void add(const ExprPtr& e);
  /// The next output: node `id` of `graph` (every node added comes from one graph, which
  /// must outlive the compiler).
  void add(const Graph& graph, NodeId id);
  /// The next output: the constant `value`, with its recipe under a recipe trace (-1: none),
  /// as a tree constant tagged with that recipe compiles.
  void addConstant(double value, int recipe = -1);
  /// The tape of the outputs added (the compiler is spent).
  Tape finish();

 private:
  class Walk;
  const Tables* tables_;
  std::vector<Tape::Instruction> code_;
  std::vector<int> outputRegisters_;
  std::vector<std::pair<int, int>> recipeSlots_;
  std::unique_ptr<Walk> walk_;
};

}  // namespace ergon::expr
