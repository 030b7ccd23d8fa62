#pragma once
// Compiled expressions: a flat instruction list over a register file. Evaluation walks no
// tree and allocates nothing; common subexpressions are computed once. The registers are laid
// out so that the leaves and constants are copied in as blocks and only operations execute.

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
  /// Instructions compiled: one per distinct leaf, constant and operation.
  int instructionCount() const { return registerCount_; }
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

  /// The tape's constant table: the value of each Constant instruction, in compile order.
  std::vector<double> constants() const { return constants_; }
  /// Compiled under a recipe trace (recipe_trace.h): the constant slots whose values have a
  /// recipe, as (slot of constants(), recipe); empty without a trace.
  const std::vector<std::pair<int, int>>& recipeSlots() const { return recipeSlots_; }
  /// A copy whose constant slots with a recipe hold the recipes' values `recipeValues`
  /// (RecipeTrace::evaluate), evaluating with `tables` (which must outlive it): the tape the
  /// same expressions with those values compile to, when the trace's guards hold.
  Tape withRecipeValues(const std::vector<double>& recipeValues, const Tables* tables) const;

  /// An instruction as compiled: it writes register `dst`.
  struct Instruction {
    Op op;
    int dst;
    int a = -1, b = -1,
        c = -1;          ///< operand registers, or leaf index for Variable/Derivative, table id
    double value = 0.0;  ///< Constant
  };
  /// The instructions in register order (evaluate()'s layout: the time, the leaves read from
  /// each array by index, the constants, then the operations in compile order), rebuilt on
  /// each call from the compact form the tape keeps; and the register of each output.
  std::vector<Instruction> instructions() const;
  const std::vector<int>& outputRegisters() const { return outputRegisters_; }

 private:
  friend class TapeCompiler;
  Tape(const std::vector<Instruction>& code, std::vector<int> outputRegisters, const Tables* tables,
       std::vector<std::pair<int, int>> recipeSlots);

  /// The arrays leaves are read from, in register order.
  enum Source { kUnknowns, kDerivatives, kExternals, kModes, kSourceCount };
  /// A run of leaves read from consecutive slots of one array into consecutive registers.
  struct Copy {
    int from;   ///< first slot in the array
    int to;     ///< its register
    int count;  ///< slots (and registers) in the run
  };
  /// An operation: an operator of one to three operand registers, or a table lookup of
  /// register a in table b. Operation k writes register operationBase_ + k.
  struct Operation {
    Op op;
    int a, b, c;
  };

  int timeRegister_ = -1;                   ///< the register of t, -1 when no leaf reads it
  std::vector<Copy> copies_[kSourceCount];  ///< by source: the runs read, by slot
  int constantBase_ = 0;                    ///< the register of constants_[0]
  std::vector<double> constants_;           ///< the constant registers' values, in compile order
  int operationBase_ = 0;                   ///< the register operations_[0] writes
  std::vector<Operation> operations_;       ///< the operations in compile order
  std::vector<int> outputRegisters_;
  int registerCount_ = 0;
  const Tables* tables_ = nullptr;
  std::vector<std::pair<int, int>> recipeSlots_;  ///< (constant slot, recipe) under a trace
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
