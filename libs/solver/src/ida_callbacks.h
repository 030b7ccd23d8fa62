#pragma once
// The C callbacks IDA calls: residual, Jacobians (dense and sparse), error handler.
// user_data is always a RunContext*.

#include <ida/ida.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

namespace ergon::solver {

/// r = F(t, y, y'); returns 1 (recoverable) for a non-finite r, -1 when the system threw or
/// the residual stayed non-finite for too many retries.
int residualCallback(double t, N_Vector y, N_Vector yp, N_Vector r, void* userData);

/// Fills a dense SUNMatrix from the system's sparse Jacobian values.
int denseJacobianCallback(double t, double cj, N_Vector y, N_Vector yp, N_Vector r, SUNMatrix jac,
                          void* userData, N_Vector tmp1, N_Vector tmp2, N_Vector tmp3);

/// Fills a CSC SUNMatrix (pattern copied in, values written in place).
int sparseJacobianCallback(double t, double cj, N_Vector y, N_Vector yp, N_Vector r, SUNMatrix jac,
                           void* userData, N_Vector tmp1, N_Vector tmp2, N_Vector tmp3);

/// The switching functions of the run's state events: g = roots(t, y, y'); -1 when they threw.
int rootCallback(double t, N_Vector y, N_Vector yp, double* g, void* userData);

/// Collects IDA's warnings and error messages into the RunContext instead of stderr.
void errorHandlerCallback(int errorCode, const char* module, const char* function, char* msg,
                          void* userData);

}  // namespace ergon::solver
