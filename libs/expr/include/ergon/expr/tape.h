#pragma once
// Compiled expressions: a flat instruction list over a register file. Evaluation walks no
// tree and allocates nothing; common subexpressions are computed once.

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
  /// True when some output depends on an External leaf.
  bool usesExternals() const;

  struct Instruction {
    Op op;
    int dst;
    int a = -1, b = -1, c = -1;  ///< operand registers, or leaf index for Variable/Derivative, table id
    double value = 0.0;          ///< Constant
  };

 private:
  std::vector<Instruction> code_;
  std::vector<int> outputRegisters_;
  int registerCount_ = 0;
  const Tables* tables_ = nullptr;
};

}  // namespace ergon::expr
