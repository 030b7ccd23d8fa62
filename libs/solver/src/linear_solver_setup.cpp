// Creation of the dense or KLU linear solver and its Jacobian callback.

#include "linear_solver_setup.h"

#include <algorithm>

#include <ida/ida_ls.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "ida_callbacks.h"
#include "sundials_check.h"

namespace ergon::solver {

bool useDense(LinearSolverKind kind, int n, int denseLimit) {
  switch (kind) {
    case LinearSolverKind::Dense:
      return true;
    case LinearSolverKind::Klu:
      return false;
    case LinearSolverKind::Automatic:
      break;
  }
  return n < denseLimit;
}

void attachLinearSolver(LinearSolverSetup& setup, void* ida, const DaeSystem& system,
                        LinearSolverKind kind, int denseLimit, N_Vector y, SUNContext context) {
  const sunindextype n = system.size();
  // Dense: n x n column-major matrix filled from the sparse values.
  if (useDense(kind, system.size(), denseLimit)) {
    setup.name = "dense";
    setup.matrix.reset(SUNDenseMatrix(n, n, context));
    checkCreated(setup.matrix.get(), "SUNDenseMatrix");
    setup.solver.reset(SUNLinSol_Dense(y, setup.matrix.get(), context));
    checkCreated(setup.solver.get(), "SUNLinSol_Dense");
    checkIdaLs(IDASetLinearSolver(ida, setup.solver.get(), setup.matrix.get()),
               "IDASetLinearSolver");
    checkIdaLs(IDASetJacFn(ida, denseJacobianCallback), "IDASetJacFn");
    return;
  }
  // KLU: compressed-sparse-column matrix with the pattern's number of non-zeros.
  setup.name = "klu";
  const sunindextype nnz = std::max(1, system.jacobianPattern().nonZeros());
  setup.matrix.reset(SUNSparseMatrix(n, n, nnz, CSC_MAT, context));
  checkCreated(setup.matrix.get(), "SUNSparseMatrix");
  setup.solver.reset(SUNLinSol_KLU(y, setup.matrix.get(), context));
  checkCreated(setup.solver.get(), "SUNLinSol_KLU");
  checkIdaLs(IDASetLinearSolver(ida, setup.solver.get(), setup.matrix.get()), "IDASetLinearSolver");
  checkIdaLs(IDASetJacFn(ida, sparseJacobianCallback), "IDASetJacFn");
}

}  // namespace ergon::solver
