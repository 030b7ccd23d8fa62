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
  virtual void jacobian(DaeWorkspace& ws, double t, const double* y, const double* yp,
                        double cj, double* values) const = 0;
  /// 1 for differential unknowns (y' appears), 0 for algebraic ones (IDASetId).
  virtual const std::vector<double>& differentialIds() const = 0;
  /// Name of unknown i (e.g. "link2.body.Irot.p[1]") and the element it belongs to.
  virtual std::string variableName(int i) const = 0;
  virtual std::string variableElement(int i) const = 0;
  /// Name of the element whose equation is residual row i.
  virtual std::string equationElement(int i) const = 0;
};

}  // namespace ergon::solver
