#pragma once
// RAII owners of the SUNDIALS objects of one run, so that every path (normal return,
// failure, exception from the system or the sink) frees them.

#include <memory>
#include <type_traits>

#include <ida/ida.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

namespace ergon::solver {

// Deleters calling the matching SUNDIALS destructor.
struct ContextDeleter {
  void operator()(SUNContext context) const { SUNContext_Free(&context); }
};
struct VectorDeleter {
  void operator()(N_Vector vector) const { N_VDestroy(vector); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix matrix) const { SUNMatDestroy(matrix); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver solver) const { SUNLinSolFree(solver); }
};
struct IdaDeleter {
  void operator()(void* ida) const { IDAFree(&ida); }
};

// Owning handles; declare them in this order (context first, IDA last) so that they are
// destroyed IDA first and context last.
using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinearSolverPtr =
    std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;
using IdaPtr = std::unique_ptr<void, IdaDeleter>;

}  // namespace ergon::solver
