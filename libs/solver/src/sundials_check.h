#pragma once
// The one place that turns SUNDIALS return codes into Ergon messages and SolverErrors.

#include <string>

namespace ergon::solver {

/// IDA's name of a return flag, e.g. "IDA_CONV_FAIL".
std::string idaFlagName(int flag);

/// What an IDA return flag means, in plain words.
std::string idaFlagMeaning(int flag);

/// "IDA_CONV_FAIL (the nonlinear solver failed to converge repeatedly)".
std::string describeIdaFlag(int flag);

/// Throws ergon::SolverError naming the function and the flag when flag < 0.
void checkIda(int flag, const char* function);

/// Same for the IDA linear-solver interface (IDASetLinearSolver, IDASetJacFn), whose flags
/// are the IDALS_* codes.
void checkIdaLs(int flag, const char* function);

/// Throws ergon::SolverError naming the constructor when a SUNDIALS object is null.
void checkCreated(const void* object, const char* function);

/// Throws ergon::SolverError when a SUNDIALS (non-IDA) call returned nonzero.
void checkSundials(int flag, const char* function);

}  // namespace ergon::solver
