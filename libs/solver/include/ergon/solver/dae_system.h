#pragma once
// What the solver needs of a DAE  F(t, y, y') = 0  (dim n): residual, sparse Jacobian,
// which unknowns are differential, and names for messages. The compiled DAE of libs/dae
// implements it; tests implement it by hand.

#include <memory>
#include <string>
#include <vector>

namespace ergon::solver {

/// Compressed-sparse-column pattern of the n x n iteration matrix dF/dy + cj dF/dy'.
struct SparsePattern {
  int n = 0;
  std::vector<int> columnStart;  ///< size n+1
  std::vector<int> rowIndex;     ///< size nnz, rows ascending within each column
  int nonZeros() const { return static_cast<int>(rowIndex.size()); }
};

/// Mutable scratch for one thread evaluating a DaeSystem (the system itself is immutable).
class DaeWorkspace {
 public:
  virtual ~DaeWorkspace() = default;
};

class DaeSystem {
 public:
  virtual ~DaeSystem() = default;

  /// Number of unknowns n.
  virtual int size() const = 0;
  /// One workspace per concurrent evaluator; evaluations allocate nothing.
  virtual std::unique_ptr<DaeWorkspace> makeWorkspace() const = 0;
  /// r = F(t, y, y'), arrays of size n.
  virtual void residual(DaeWorkspace& ws, double t, const double* y, const double* yp,
                        double* r) const = 0;
  /// Pattern of the iteration matrix (fixed for the life of the system).
  virtual const SparsePattern& jacobianPattern() const = 0;
  /// values[k] = (dF/dy + cj dF/dy')[rowIndex[k], column of k], in pattern order.
  virtual void jacobian(DaeWorkspace& ws, double t, const double* y, const double* yp, double cj,
                        double* values) const = 0;
  /// 1 for differential unknowns (y' appears), 0 for algebraic ones (IDASetId).
  virtual const std::vector<double>& differentialIds() const = 0;
  /// Name of unknown i (e.g. "link2.body.Irot.p[1]") and the element it belongs to.
  virtual std::string variableName(int i) const = 0;
  virtual std::string variableElement(int i) const = 0;
  /// Name of the element whose equation is residual row i.
  virtual std::string equationElement(int i) const = 0;

  // Held relations (discontinuity locking): relations of the unknowns (x > 0.5, sign(v), an
  // if() condition) whose values the residual and the Jacobian read from a mode array that the
  // run keeps between events, so that the equations are smooth between events. A system
  // without them has none (the defaults).
  /// Number of held relations m.
  virtual int relationCount() const { return 0; }
  /// Evaluations through `ws` read the relations from `modes` (m values owned by the caller,
  /// alive while ws is used); null: live, each evaluation takes every relation's value at its
  /// own point (the behaviour of a new workspace).
  virtual void holdRelations(DaeWorkspace& /*ws*/, const double* /*modes*/) const {}
  /// At (t, y, y'), each of size m (any may be null): each relation's value there (live),
  /// its switching function g (zero where it switches; other relations as ws holds them) and
  /// the size of its operands (|a| + |b| for a comparison of a and b, |a| for sign(a)), in the
  /// unit of g.
  virtual void evaluateRelations(DaeWorkspace& /*ws*/, double /*t*/, const double* /*y*/,
                                 const double* /*yp*/, double* /*values*/, double* /*g*/,
                                 double* /*scales*/) const {}
  /// The value relation k takes on side `side` of its switching function's zero (+1: g > 0,
  /// -1: g < 0).
  virtual double relationValueOnSide(int /*k*/, int /*side*/) const { return 0.0; }
  /// The side (+1, -1, or 0 when neither) of g's zero where relation k has `value`.
  virtual int relationSide(int /*k*/, double /*value*/) const { return 0; }
  /// What relation k is, for warnings ("the switching function mass.f - 0.3").
  virtual std::string relationName(int k) const { return "relation " + std::to_string(k + 1); }
};

}  // namespace ergon::solver
