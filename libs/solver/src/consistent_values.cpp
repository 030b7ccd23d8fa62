// IDACalcIC with the retry that very small absolute tolerances need.

#include "consistent_values.h"

#include <exception>

#include <ida/ida.h>

#include "sundials_check.h"

namespace ergon::solver {

void rethrowPending(RunContext& context) {
  if (context.pendingException) {
    std::exception_ptr pending = context.pendingException;
    context.pendingException = nullptr;
    std::rethrow_exception(pending);
  }
}

int computeConsistentValues(void* ida, double t, double tout1, N_Vector y, N_Vector yp,
                            RunContext& context) {
  // Converge well below the integration's own error level (IDA's default 0.033 of it leaves
  // visible start-up errors in algebraic outputs such as efforts).
  checkIda(IDASetLineSearchOffIC(ida, SUNFALSE), "IDASetLineSearchOffIC");
  checkIda(IDASetNonlinConvCoefIC(ida, 1e-4), "IDASetNonlinConvCoefIC");
  checkIda(IDASetMaxNumItersIC(ida, 50), "IDASetMaxNumItersIC");
  int flag = IDACalcIC(ida, IDA_YA_YDP_INIT, tout1);
  rethrowPending(context);
  // Tight absolute tolerances can ask for corrections below rounding: the line search then
  // finds no decrease, or Newton no convergence. Once more from the same point, with full
  // Newton steps and IDA's own convergence coefficient (which at such tolerances is still
  // far below the integration's error level).
  if (flag == IDA_LINESEARCH_FAIL || flag == IDA_CONV_FAIL) {
    ++context.consistentValueRetries;
    checkIda(IDAReInit(ida, t, y, yp), "IDAReInit");
    checkIda(IDASetLineSearchOffIC(ida, SUNTRUE), "IDASetLineSearchOffIC");
    checkIda(IDASetNonlinConvCoefIC(ida, 0.0033), "IDASetNonlinConvCoefIC");
    flag = IDACalcIC(ida, IDA_YA_YDP_INIT, tout1);
    rethrowPending(context);
  }
  if (flag >= 0) checkIda(IDAGetConsistentIC(ida, y, yp), "IDAGetConsistentIC");
  return flag;
}

}  // namespace ergon::solver
