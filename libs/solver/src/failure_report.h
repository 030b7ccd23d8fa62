#pragma once
// The message of a failed run: time reached, IDA flag and meaning, and the unknown (or
// equation) most likely responsible.

#include <string>

#include "ergon/solver/dae_system.h"
#include "run_context.h"
#include "sundials_handles.h"

namespace ergon::solver {

struct FailureReport {
  std::string message;
  double time = 0.0;       ///< [s] time IDA reached
  int worstVariable = -1;  ///< unknown with the largest weighted local error, -1: unknown
};

/// Builds the report after `function` (IDASolve or IDACalcIC) returned `flag` < 0; y, yp
/// hold the state IDA returned (the values at the time reached).
FailureReport reportFailure(void* ida, const char* function, int flag, N_Vector y, N_Vector yp,
                            RunContext& context, SUNContext sunContext);

}  // namespace ergon::solver
