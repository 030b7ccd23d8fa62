// The C callbacks IDA calls. They never let an exception cross into C: a throw from the
// system is stored in the RunContext and rethrown by integrate() once IDA has returned.

#include "ida_callbacks.h"

#include <cmath>
#include <string>

#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "run_context.h"

namespace ergon::solver {

namespace {

RunContext& contextOf(void* userData) {
  return *static_cast<RunContext*>(userData);
}

// Return codes of IDA callbacks.
constexpr int kSuccess = 0;
constexpr int kRecoverable = 1;
constexpr int kUnrecoverable = -1;

}  // namespace

// Residual: evaluate, then look for a non-finite row and remember where it was.
int residualCallback(double t, N_Vector y, N_Vector yp, N_Vector r, void* userData) {
  RunContext& context = contextOf(userData);
  const double* yData = N_VGetArrayPointer(y);
  const double* ypData = N_VGetArrayPointer(yp);
  double* rData = N_VGetArrayPointer(r);
  try {
    context.system->residual(*context.workspace, t, yData, ypData, rData);
  } catch (...) {
    context.pendingException = std::current_exception();
    return kUnrecoverable;
  }
  const int n = context.system->size();
  for (int i = 0; i < n; ++i) {
    if (std::isfinite(rData[i])) continue;
    context.nanRow = i;
    context.nanTime = t;
    context.nanVariable = -1;
    for (int j = 0; j < n; ++j) {
      if (!std::isfinite(yData[j]) || !std::isfinite(ypData[j])) {
        context.nanVariable = j;
        break;
      }
    }
    ++context.nanRetries;
    return context.nanRetries > RunContext::kMaxNanRetries ? kUnrecoverable : kRecoverable;
  }
  return kSuccess;
}

// The system's Jacobian values in pattern order; an exception is kept for after IDA returns.
static bool evaluateJacobian(RunContext& context, double t, N_Vector y, N_Vector yp, double cj,
                             double* values) {
  try {
    context.system->jacobian(*context.workspace, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp),
                             cj, values);
    return true;
  } catch (...) {
    context.pendingException = std::current_exception();
    return false;
  }
}

// Dense Jacobian: values in pattern order scattered into the zeroed column-major matrix.
int denseJacobianCallback(double t, double cj, N_Vector y, N_Vector yp, N_Vector /*r*/,
                          SUNMatrix jac, void* userData, N_Vector /*tmp1*/, N_Vector /*tmp2*/,
                          N_Vector /*tmp3*/) {
  RunContext& context = contextOf(userData);
  double* values = context.jacobianValues.data();
  if (!evaluateJacobian(context, t, y, yp, cj, values)) return kUnrecoverable;
  const SparsePattern& pattern = context.system->jacobianPattern();
  SUNMatZero(jac);
  bool finite = true;
  for (int column = 0; column < pattern.n; ++column) {
    double* columnData = SUNDenseMatrix_Column(jac, column);
    for (int k = pattern.columnStart[column]; k < pattern.columnStart[column + 1]; ++k) {
      columnData[pattern.rowIndex[k]] = values[k];
      finite = finite && std::isfinite(values[k]);
    }
  }
  return finite ? kSuccess : kRecoverable;
}

// Sparse Jacobian: the pattern's index arrays copied into the CSC matrix, values in place.
int sparseJacobianCallback(double t, double cj, N_Vector y, N_Vector yp, N_Vector /*r*/,
                           SUNMatrix jac, void* userData, N_Vector /*tmp1*/, N_Vector /*tmp2*/,
                           N_Vector /*tmp3*/) {
  RunContext& context = contextOf(userData);
  const SparsePattern& pattern = context.system->jacobianPattern();
  sunindextype* columnStart = SUNSparseMatrix_IndexPointers(jac);
  sunindextype* rowIndex = SUNSparseMatrix_IndexValues(jac);
  double* values = SUNSparseMatrix_Data(jac);
  for (int column = 0; column <= pattern.n; ++column)
    columnStart[column] = pattern.columnStart[column];
  const int nnz = pattern.nonZeros();
  for (int k = 0; k < nnz; ++k)
    rowIndex[k] = pattern.rowIndex[k];
  if (!evaluateJacobian(context, t, y, yp, cj, values)) return kUnrecoverable;
  for (int k = 0; k < nnz; ++k)
    if (!std::isfinite(values[k])) return kRecoverable;
  return kSuccess;
}

// Switching functions; an exception is kept for after IDA returns.
int rootCallback(double t, N_Vector y, N_Vector yp, double* g, void* userData) {
  RunContext& context = contextOf(userData);
  try {
    (*context.roots)(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), g);
  } catch (...) {
    context.pendingException = std::current_exception();
    return kUnrecoverable;
  }
  return kSuccess;
}

// Error handler: IDA_WARNING messages become run warnings, the rest are kept for the
// failure message.
void errorHandlerCallback(int errorCode, const char* /*module*/, const char* function, char* msg,
                          void* userData) {
  RunContext& context = contextOf(userData);
  std::string text = std::string(function ? function : "IDA") + ": " + (msg ? msg : "");
  if (errorCode == IDA_WARNING)
    context.warnings.push_back(std::move(text));
  else
    context.errors.push_back(std::move(text));
}

}  // namespace ergon::solver
