#pragma once
// Choice and attachment of IDA's linear solver: dense LU or sparse KLU.

#include <string>

#include "ergon/solver/dae_system.h"
#include "ergon/solver/ida_solver.h"
#include "sundials_handles.h"

namespace ergon::solver {

/// The matrix and solver attached to IDA; they must outlive the IDA memory.
struct LinearSolverSetup {
  MatrixPtr matrix;
  LinearSolverPtr solver;
  std::string name;  ///< "dense" or "klu"
};

/// Dense below denseLimit unknowns, KLU from there on, unless a kind is forced.
bool useDense(LinearSolverKind kind, int n, int denseLimit);

/// Creates the matrix and linear solver into `setup` (owned there even when a later call
/// throws) and attaches them, with the Jacobian callback, to the IDA memory. y is a template
/// vector of size n.
void attachLinearSolver(LinearSolverSetup& setup, void* ida, const DaeSystem& system,
                        LinearSolverKind kind, int denseLimit, N_Vector y, SUNContext context);

}  // namespace ergon::solver
