// integrate(): one IDA run from tStart to tEnd, delivering samples to the sink.

#include "ergon/solver/ida_solver.h"

#include <algorithm>
#include <exception>

#include <ida/ida.h>
#include <nvector/nvector_serial.h>

#include "failure_report.h"
#include "ida_callbacks.h"
#include "linear_solver_setup.h"
#include "options_check.h"
#include "run_context.h"
#include "sample_times.h"
#include "serial_vector_ops.h"
#include "sundials_check.h"
#include "sundials_handles.h"

namespace ergon::solver {

namespace {

// A serial vector of size n holding `values`.
VectorPtr makeVector(SUNContext context, const std::vector<double>& values) {
  VectorPtr vector(N_VNew_Serial(static_cast<sunindextype>(values.size()), context));
  checkCreated(vector.get(), "N_VNew_Serial");
  useOptimisedSerialOperations(vector.get());
  std::copy(values.begin(), values.end(), N_VGetArrayPointer(vector.get()));
  return vector;
}

// Counters of the run so far.
SolverStatistics collectStatistics(void* ida, const std::string& linearSolver) {
  SolverStatistics stats;
  long residuals = 0;
  long linearResiduals = 0;
  IDAGetNumSteps(ida, &stats.steps);
  IDAGetNumResEvals(ida, &residuals);
  IDAGetNumLinResEvals(ida, &linearResiduals);
  stats.residualEvaluations = residuals + linearResiduals;
  IDAGetNumJacEvals(ida, &stats.jacobianEvaluations);
  IDAGetNumErrTestFails(ida, &stats.errorTestFailures);
  IDAGetNumNonlinSolvIters(ida, &stats.nonlinearIterations);
  IDAGetNumNonlinSolvConvFails(ida, &stats.convergenceFailures);
  IDAGetLastOrder(ida, &stats.lastOrder);
  IDAGetLastStep(ida, &stats.lastStep);
  stats.linearSolver = linearSolver;
  return stats;
}

// Rethrows an exception the system threw inside a callback.
void rethrowPending(RunContext& context) {
  if (context.pendingException) {
    std::exception_ptr pending = context.pendingException;
    context.pendingException = nullptr;
    std::rethrow_exception(pending);
  }
}

// Fills the result of a failed IDASolve / IDACalcIC.
void markFailed(RunResult& result, void* ida, const char* function, int flag, N_Vector y,
                N_Vector yp, RunContext& context, SUNContext sunContext) {
  const FailureReport report = reportFailure(ida, function, flag, y, yp, context, sunContext);
  result.status = RunStatus::Failed;
  result.message = report.message;
  result.failureTime = report.time;
  result.worstVariable = report.worstVariable;
}

}  // namespace

RunResult integrate(const DaeSystem& system, const std::vector<double>& y0,
                    const std::vector<double>& yp0, const SolverOptions& options,
                    const SampleSink& sink, const ProgressCallback& progress) {
  validateInputs(system, y0, yp0, options);
  const SampleTimes times(options.tStart, options.tEnd, options.outputStep);

  // State shared with the callbacks; the workspace is created once for the run.
  RunContext context;
  context.system = &system;
  context.workspace = system.makeWorkspace();
  context.jacobianValues.assign(static_cast<std::size_t>(system.jacobianPattern().nonZeros()), 0.0);

  // SUNDIALS objects, destroyed in reverse order (IDA first, context last).
  SUNContext rawContext = nullptr;
  checkSundials(SUNContext_Create(nullptr, &rawContext), "SUNContext_Create");
  ContextPtr sunContext(rawContext);
  VectorPtr y = makeVector(sunContext.get(), y0);
  VectorPtr yp = makeVector(sunContext.get(), yp0);
  VectorPtr ids = makeVector(sunContext.get(), system.differentialIds());
  VectorPtr atolVector;
  LinearSolverSetup linear;
  IdaPtr idaOwner(IDACreate(sunContext.get()));
  checkCreated(idaOwner.get(), "IDACreate");
  void* ida = idaOwner.get();

  // Problem, error handler, tolerances and step control.
  checkIda(IDASetErrHandlerFn(ida, errorHandlerCallback, &context), "IDASetErrHandlerFn");
  checkIda(IDAInit(ida, residualCallback, options.tStart, y.get(), yp.get()), "IDAInit");
  checkIda(IDASetUserData(ida, &context), "IDASetUserData");
  if (options.atolPerVariable.empty()) {
    checkIda(IDASStolerances(ida, options.rtol, options.atol), "IDASStolerances");
  } else {
    atolVector = makeVector(sunContext.get(), options.atolPerVariable);
    checkIda(IDASVtolerances(ida, options.rtol, atolVector.get()), "IDASVtolerances");
  }
  checkIda(IDASetId(ida, ids.get()), "IDASetId");
  checkIda(IDASetSuppressAlg(ida, options.suppressAlgebraic ? SUNTRUE : SUNFALSE),
           "IDASetSuppressAlg");
  checkIda(IDASetMaxStep(ida, options.maxStep), "IDASetMaxStep");
  checkIda(IDASetInitStep(ida, options.initialStep), "IDASetInitStep");
  checkIda(IDASetMaxNumSteps(ida, options.maxSteps), "IDASetMaxNumSteps");
  checkIda(IDASetStopTime(ida, options.tEnd), "IDASetStopTime");
  attachLinearSolver(linear, ida, system, options.linearSolver, options.denseLimit, y.get(),
                     sunContext.get());

  RunResult result;
  // Statistics and warnings are reported on every return path.
  auto finish = [&]() {
    result.statistics = collectStatistics(ida, linear.name);
    result.warnings = context.warnings;
    return result;
  };

  // Consistent start: IDA corrects the algebraic y and the differential y'.
  if (options.computeConsistentStart) {
    const double span = options.tEnd - options.tStart;  // [s]
    const double firstOutput =
        span > 0.0 ? std::min(options.outputStep, span) : options.outputStep;  // [s]
    // Converge the start well below the integration's own error level (IDA's default
    // 0.033 of it leaves visible start-up errors in algebraic outputs such as efforts).
    checkIda(IDASetNonlinConvCoefIC(ida, 1e-4), "IDASetNonlinConvCoefIC");
    checkIda(IDASetMaxNumItersIC(ida, 50), "IDASetMaxNumItersIC");
    int flag = IDACalcIC(ida, IDA_YA_YDP_INIT, options.tStart + firstOutput);
    rethrowPending(context);
    // Tight absolute tolerances can ask for corrections below rounding: the line search then
    // finds no decrease, or Newton no convergence. Once more from the same start, with full
    // Newton steps and IDA's own convergence coefficient (which at such tolerances is still
    // far below the integration's error level).
    if (flag == IDA_LINESEARCH_FAIL || flag == IDA_CONV_FAIL) {
      checkIda(IDAReInit(ida, options.tStart, y.get(), yp.get()), "IDAReInit");
      checkIda(IDASetLineSearchOffIC(ida, SUNTRUE), "IDASetLineSearchOffIC");
      checkIda(IDASetNonlinConvCoefIC(ida, 0.0033), "IDASetNonlinConvCoefIC");
      flag = IDACalcIC(ida, IDA_YA_YDP_INIT, options.tStart + firstOutput);
      rethrowPending(context);
    }
    if (flag < 0) {
      markFailed(result, ida, "IDACalcIC", flag, y.get(), yp.get(), context, sunContext.get());
      return finish();
    }
    checkIda(IDAGetConsistentIC(ida, y.get(), yp.get()), "IDAGetConsistentIC");
  }

  // The first sample: the (consistent) start values.
  sink(times[0], N_VGetArrayPointer(y.get()), N_VGetArrayPointer(yp.get()));
  if (progress && !progress(times[0], options.tEnd)) {
    result.status = RunStatus::Cancelled;
    return finish();
  }

  // The other samples: IDA in normal mode to each sample time (never past tEnd).
  for (std::size_t k = 1; k < times.size(); ++k) {
    double reached = times[k];  // [s]
    const int flag = IDASolve(ida, times[k], &reached, y.get(), yp.get(), IDA_NORMAL);
    rethrowPending(context);
    if (flag < 0) {
      markFailed(result, ida, "IDASolve", flag, y.get(), yp.get(), context, sunContext.get());
      return finish();
    }
    // A new sample interval: the NaN retries start again.
    context.nanRetries = 0;
    // IDA interpolates to the sample time exactly; deliver the computed time itself.
    sink(times[k], N_VGetArrayPointer(y.get()), N_VGetArrayPointer(yp.get()));
    if (progress && !progress(times[k], options.tEnd)) {
      result.status = RunStatus::Cancelled;
      return finish();
    }
  }
  result.status = RunStatus::Finished;
  return finish();
}

}  // namespace ergon::solver
