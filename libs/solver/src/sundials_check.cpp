// Translation of SUNDIALS return codes into Ergon messages and SolverErrors.

#include "sundials_check.h"

#include <cstdlib>

#include <ida/ida.h>
#include <ida/ida_ls.h>

#include "ergon/base/error.h"

namespace ergon::solver {

namespace {

// Copies a name IDA allocated with malloc and frees it.
std::string takeMallocedName(char* name) {
  if (name == nullptr) return "unknown flag";
  std::string copy(name);
  std::free(name);
  return copy;
}

}  // namespace

std::string idaFlagName(int flag) {
  return takeMallocedName(IDAGetReturnFlagName(flag));
}

// Plain-words meaning of each IDA return flag that a run can meet.
std::string idaFlagMeaning(int flag) {
  switch (flag) {
    case IDA_SUCCESS:
      return "success";
    case IDA_TSTOP_RETURN:
      return "the stop time was reached";
    case IDA_ROOT_RETURN:
      return "a root was found";
    case IDA_WARNING:
      return "IDA issued a warning";
    case IDA_TOO_MUCH_WORK:
      return "too many internal steps before the next output time";
    case IDA_TOO_MUCH_ACC:
      return "the requested accuracy cannot be reached";
    case IDA_ERR_FAIL:
      return "the error test failed repeatedly";
    case IDA_CONV_FAIL:
      return "the nonlinear solver failed to converge repeatedly";
    case IDA_LINIT_FAIL:
      return "the linear solver could not be initialised";
    case IDA_LSETUP_FAIL:
      return "singular iteration matrix (linear solver setup failed)";
    case IDA_LSOLVE_FAIL:
      return "the linear solve failed";
    case IDA_RES_FAIL:
      return "the residual function failed unrecoverably";
    case IDA_REP_RES_ERR:
      return "the residual function failed repeatedly (e.g. NaN)";
    case IDA_RTFUNC_FAIL:
      return "the root function failed";
    case IDA_CONSTR_FAIL:
      return "the inequality constraints could not be met";
    case IDA_FIRST_RES_FAIL:
      return "the residual function failed at the first call";
    case IDA_LINESEARCH_FAIL:
      return "the line search of the consistent-start computation failed";
    case IDA_NO_RECOVERY:
      return "the residual or linear solver failed recoverably but could not recover";
    case IDA_NLS_INIT_FAIL:
      return "the nonlinear solver could not be initialised";
    case IDA_NLS_SETUP_FAIL:
      return "the nonlinear solver setup failed";
    case IDA_NLS_FAIL:
      return "the nonlinear solver failed";
    case IDA_MEM_NULL:
      return "no IDA memory";
    case IDA_MEM_FAIL:
      return "out of memory";
    case IDA_ILL_INPUT:
      return "an input to IDA was illegal";
    case IDA_NO_MALLOC:
      return "IDA was not initialised";
    case IDA_BAD_EWT:
      return "an error weight became non-positive";
    case IDA_BAD_K:
      return "illegal derivative order";
    case IDA_BAD_T:
      return "time out of the last step's interval";
    case IDA_BAD_DKY:
      return "null output vector";
    case IDA_VECTOROP_ERR:
      return "a vector operation failed";
    case IDA_CONTEXT_ERR:
      return "the SUNDIALS context is invalid";
    default:
      return "unrecognised IDA error";
  }
}

std::string describeIdaFlag(int flag) {
  return idaFlagName(flag) + " (" + idaFlagMeaning(flag) + ")";
}

// Failures of setup calls are defects of the run's setup, reported as SolverError.
void checkIda(int flag, const char* function) {
  if (flag < 0) throw SolverError(std::string(function) + " failed: " + describeIdaFlag(flag));
}

void checkIdaLs(int flag, const char* function) {
  if (flag < 0)
    throw SolverError(std::string(function) +
                      " failed: " + takeMallocedName(IDAGetLinReturnFlagName(flag)));
}

void checkCreated(const void* object, const char* function) {
  if (object == nullptr)
    throw SolverError(std::string(function) + " failed: could not create the object");
}

void checkSundials(int flag, const char* function) {
  if (flag != 0)
    throw SolverError(std::string(function) + " failed with code " + std::to_string(flag));
}

}  // namespace ergon::solver
