#pragma once
// Consistent values (y, y') for IDA at the start and after events.

#include <sundials/sundials_nvector.h>

#include "run_context.h"

namespace ergon::solver {

/// IDACalcIC (IDA_YA_YDP_INIT) at the time IDA was (re)initialised: the algebraic y and the
/// differential y' from the differential y; `tout1` [s] is the first time IDA will be asked
/// for (it scales the search). When the line search or Newton fails (very small absolute
/// tolerances ask for corrections below rounding), once more from `t`, `y`, `yp` with full
/// Newton steps and IDA's own convergence coefficient (counted in
/// context.consistentValueRetries). On success y and yp hold the
/// consistent values. Returns IDA's flag (< 0: failed; IDA is then left where it failed).
int computeConsistentValues(void* ida, double t, double tout1, N_Vector y, N_Vector yp,
                            RunContext& context);

/// Rethrows an exception the system threw inside a callback.
void rethrowPending(RunContext& context);

}  // namespace ergon::solver
