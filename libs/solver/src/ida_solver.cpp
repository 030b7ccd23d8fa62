// integrate(): one IDA run from tStart to tEnd, delivering samples to the sink.

#include "ergon/solver/ida_solver.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>

#include <ida/ida.h>
#include <nvector/nvector_serial.h>

#include "accuracy_warnings.h"
#include "algebraic_unknowns.h"
#include "blocked_crossing.h"
#include "consistent_values.h"
#include "event_accumulation.h"
#include "event_times.h"
#include "failure_report.h"
#include "held_relations.h"
#include "ida_callbacks.h"
#include "linear_solver_setup.h"
#include "options_check.h"
#include "run_context.h"
#include "sample_times.h"
#include "serial_vector_ops.h"
#include "stateless_run.h"
#include "sundials_check.h"
#include "sundials_handles.h"

namespace ergon::solver {

namespace {

// State events in a row, each within kNearbyEvents of the run's span after the one before,
// after which root finding is given up (a chattering condition).
constexpr long kMaxEventsNearby = 20;
constexpr double kNearbyEvents = 1e-8;

// Rounds of event iteration at most: the held relations taken again at the consistent values
// of a (re)start, and the values made consistent again with those that switched.
constexpr int kMaxEventIterations = 10;

// Newton's convergence test in each step, relative to the error tolerance (IDA's default
// 0.33): the Newton error left in the unknowns is noise in IDA's error estimate, and with
// IDA's default it held the robot at rtol 1e-8 / atol 1e-12 at order 1 (65 710 steps);
// at a tenth of it, 1 292 steps (docs/performance.md, session 8).
// A system without algebraic unknowns (an ODE in implicit form) keeps IDA's own 0.33: the
// tighter test cost the mass-spring-damper chain 12 % more Newton iterations for the same
// accuracy (docs/performance.md, session 12).
constexpr double kNonlinearConvergence = 0.033;
constexpr double kNonlinearConvergenceOde = 0.33;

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

void addCounters(SolverStatistics& total, const SolverStatistics& more) {
  total.steps += more.steps;
  total.residualEvaluations += more.residualEvaluations;
  total.jacobianEvaluations += more.jacobianEvaluations;
  total.errorTestFailures += more.errorTestFailures;
  total.nonlinearIterations += more.nonlinearIterations;
  total.convergenceFailures += more.convergenceFailures;
}

RunResult integrate(const DaeSystem& system, const std::vector<double>& y0,
                    const std::vector<double>& yp0, const SolverOptions& options,
                    const SampleSink& sink, const ProgressCallback& progress) {
  validateInputs(system, y0, yp0, options);
  // The samples of the run (from sampleOrigin when it continues one), from tStart's on.
  const bool continued = !std::isnan(options.sampleOrigin);
  const SampleTimes times(continued ? options.sampleOrigin : options.tStart, options.tEnd,
                          options.outputStep);
  std::size_t firstSample = 0;
  while (firstSample + 1 < times.size() && times[firstSample] < options.tStart)
    ++firstSample;
  // Nothing to integrate without states: the algebraic system is solved at each sample.
  if (hasNoStates(system)) return solveAtSamples(system, y0, yp0, times, sink, progress);

  // State shared with the callbacks; the workspace is created once for the run.
  RunContext context;
  context.system = &system;
  context.workspace = system.makeWorkspace();
  context.jacobianValues.assign(static_cast<std::size_t>(system.jacobianPattern().nonZeros()), 0.0);
  // Held relations (discontinuity locking): the run's modes, which every evaluation through
  // the run's workspaces reads between events; their values at the start values to begin with.
  HeldModes held(system, options.atol);
  bool holding = held.count() > 0 && !options.liveRelations;
  if (holding) {
    system.holdRelations(*context.workspace, held.modes());
    held.takeValues(*context.workspace, options.tStart, y0.data(), yp0.data());
  }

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
  const auto& roles = system.differentialIds();
  const bool ode = std::all_of(roles.begin(), roles.end(), [](double id) { return id != 0.0; });
  checkIda(IDASetNonlinConvCoef(ida, ode ? kNonlinearConvergenceOde : kNonlinearConvergence),
           "IDASetNonlinConvCoef");
  checkIda(IDASetInitStep(ida, options.initialStep), "IDASetInitStep");
  checkIda(IDASetMaxNumSteps(ida, options.maxSteps), "IDASetMaxNumSteps");
  checkIda(IDASetStopTime(ida, options.tEnd), "IDASetStopTime");
  attachLinearSolver(linear, ida, system, options.linearSolver, options.denseLimit, y.get(),
                     sunContext.get());

  RunResult result;
  AccuracyWarnings risks(context.warnings);  // where accuracy is at risk: warnings, counters
  // IDA's counters up to the last restart (IDAReInit zeroes them).
  SolverStatistics counted;
  // Statistics and warnings are reported on every return path.
  auto finish = [&]() {
    const SolverStatistics events = result.statistics;  // the event counters kept so far
    result.statistics = collectStatistics(ida, linear.name);
    addCounters(result.statistics, counted);
    result.statistics.timeEvents = events.timeEvents;
    result.statistics.stateEvents = events.stateEvents;
    result.statistics.eventReinitialisations = events.eventReinitialisations;
    result.statistics.blockedCrossings = events.blockedCrossings;
    result.statistics.consistentValueRetries = context.consistentValueRetries;
    result.warnings = context.warnings;
    risks.report(result.statistics, result.warnings);
    return result;
  };

  // Consistent start: IDA corrects the algebraic y and the differential y'.
  const double span = options.tEnd - options.tStart;  // [s]
  // The first time IDA is asked for after a (re)start at t: the next sample, within tEnd.
  auto firstOutputAfter = [&](double t) {
    const double step = std::min(options.outputStep, options.tEnd - t);
    return t + (step > 0.0 ? step : options.outputStep);
  };
  if (options.computeConsistentStart) {
    const double tout1 =
        span > 0.0 ? firstOutputAfter(options.tStart) : options.tStart + options.outputStep;
    int flag = computeConsistentValues(ida, options.tStart, tout1, y.get(), yp.get(), context);
    // The held relations take their values at the consistent start, which is made consistent
    // with them again until they agree.
    for (int i = 0; flag >= 0 && holding && i < kMaxEventIterations &&
                    held.takeValues(*context.workspace, options.tStart, N_VGetArrayPointer(y.get()),
                                    N_VGetArrayPointer(yp.get()));
         ++i) {
      addCounters(counted, collectStatistics(ida, linear.name));
      checkIda(IDAReInit(ida, options.tStart, y.get(), yp.get()), "IDAReInit");
      flag = computeConsistentValues(ida, options.tStart, tout1, y.get(), yp.get(), context);
    }
    if (flag < 0) {
      markFailed(result, ida, "IDACalcIC", flag, y.get(), yp.get(), context, sunContext.get());
      return finish();
    }
  }

  // Error weights: the algebraic unknowns' absolute tolerances from the states', at the
  // consistent start.
  if (options.stateInducedTolerances && options.atolPerVariable.empty()) {
    const int n = system.size();
    const double* yStart = N_VGetArrayPointer(y.get());
    const double* ypStart = N_VGetArrayPointer(yp.get());
    const std::vector<double> tolerances = stateInducedTolerances(
        system, options.tStart, std::vector<double>(yStart, yStart + n),
        std::vector<double>(ypStart, ypStart + n), options.rtol, options.atol);
    if (!tolerances.empty()) {
      atolVector = makeVector(sunContext.get(), tolerances);
      checkIda(IDASVtolerances(ida, options.rtol, atolVector.get()), "IDASVtolerances");
      // IDA sets up new tolerances at its next initialisation only (IDACalcIC did that one):
      // re-initialise at the start, from the consistent values, keeping the counters.
      addCounters(counted, collectStatistics(ida, linear.name));
      checkIda(IDAReInit(ida, options.tStart, y.get(), yp.get()), "IDAReInit");
    }
  }

  if (holding)
    held.settle(*context.workspace, options.tStart, N_VGetArrayPointer(y.get()),
                N_VGetArrayPointer(yp.get()));

  // Samples, put back onto F = 0 when asked for (SolverOptions::projectSamples).
  std::unique_ptr<ConsistentSample> projection;
  if (options.projectSamples) projection = std::make_unique<ConsistentSample>(system);
  if (projection && holding) projection->holdRelations(held.modes());
  std::vector<double> ySample, ypSample;
  bool hold = false;  // IDA is not to step past the next sample (SampleAction::Hold)
  // Delivers the sample at t; true when afterSample ends the run there.
  auto deliver = [&](double t) {
    const double* yNow = N_VGetArrayPointer(y.get());
    const double* ypNow = N_VGetArrayPointer(yp.get());
    if (projection) {
      ySample.assign(yNow, yNow + system.size());
      ypSample.assign(ypNow, ypNow + system.size());
      projection->correct(t, ySample, ypSample);
      yNow = ySample.data();
      ypNow = ypSample.data();
    }
    sink(t, yNow, ypNow);
    if (!options.afterSample) return false;
    const SolverOptions::SampleAction action = options.afterSample(t, yNow, ypNow);
    hold = action == SolverOptions::SampleAction::Hold;
    if (action != SolverOptions::SampleAction::Stop) return false;
    result.stopped = true;
    result.stopTime = t;
    result.stopY.assign(yNow, yNow + system.size());
    result.stopYp.assign(ypNow, ypNow + system.size());
    return true;
  };

  // State events: IDA's root finding on the switching functions, those of the options
  // first, then the held relations' (held_relations.h), which cross in either direction.
  const int optionRoots = options.rootCount > 0 && options.roots ? options.rootCount : 0;
  const int rootCount = optionRoots + held.count();
  std::vector<int> rootDirections = options.rootDirections;
  rootDirections.resize(static_cast<std::size_t>(optionRoots), 0);
  rootDirections.resize(static_cast<std::size_t>(rootCount), 0);
  const SwitchingFunctions switching = [&](double t, const double* yAt, const double* ypAt,
                                           double* g) {
    if (optionRoots > 0) options.roots(t, yAt, ypAt, g);
    held.roots(*context.workspace, t, yAt, ypAt, g + optionRoots);
  };
  if (rootCount > 0) {
    context.roots = &switching;
    checkIda(IDARootInit(ida, rootCount, rootCallback), "IDARootInit");
    checkIda(IDASetNoInactiveRootWarn(ida), "IDASetNoInactiveRootWarn");
    checkIda(IDASetRootDirection(ida, rootDirections.data()), "IDASetRootDirection");
  }
  EventTimes events(options.timeEvents, options.tStart, options.tEnd);

  // After an event at tEvent: IDA restarts just after it (so that a condition such as t > t0
  // holds), from the values there, made consistent again when values may jump.
  long eventsNearby = 0;  // consecutive state events close together (see kNearbyEvents)
  EventAccumulation accumulation(rootCount, span);  // Zeno points of each root
  auto reinitialises = [&](std::size_t k) {
    return k < options.reinitialisingRoots.size() && options.reinitialisingRoots[k];
  };
  double lastEvent = options.tStart;     // [s]
  double lastRestart = options.tStart;   // [s] where IDA was last restarted after an event
  double restartEvent = options.tStart;  // [s] the event of that restart
  // Consistent values after events: Newton with a line search on the full system, the states
  // fixed (the one iteration of algebraic_unknowns.h that stateless runs and projected samples
  // use); IDACalcIC (with its own retry) where it does not converge.
  ConsistentSample reinitialisation(system);
  if (holding) reinitialisation.holdRelations(held.modes());
  std::vector<double> yEvent, ypEvent;
  // The algebraic y and the differential y' at a restart at tRestart after the event at
  // tEvent, consistent with the modes: Newton, or IDACalcIC from the values before.
  auto consistentAt = [&](double tEvent, double tRestart) -> bool {
    const int n = system.size();
    double* yNow = N_VGetArrayPointer(y.get());
    double* ypNow = N_VGetArrayPointer(yp.get());
    yEvent.assign(yNow, yNow + n);
    ypEvent.assign(ypNow, ypNow + n);
    if (reinitialisation.correct(tRestart, yEvent, ypEvent)) {
      std::copy(yEvent.begin(), yEvent.end(), yNow);
      std::copy(ypEvent.begin(), ypEvent.end(), ypNow);
      addCounters(counted, collectStatistics(ida, linear.name));
      checkIda(IDAReInit(ida, tRestart, y.get(), yp.get()), "IDAReInit");
      return true;
    }
    // Newton did not converge: IDACalcIC from the values before, counted and warned about as
    // a retry.
    ++context.consistentValueRetries;
    addCounters(counted, collectStatistics(ida, linear.name));
    checkIda(IDAReInit(ida, tRestart, y.get(), yp.get()), "IDAReInit");
    const int flag = computeConsistentValues(ida, tRestart, firstOutputAfter(tRestart), y.get(),
                                             yp.get(), context);
    if (flag < 0) {
      markFailed(result, ida, "IDACalcIC", flag, y.get(), yp.get(), context, sunContext.get());
      return false;
    }
    risks.restartRetried(tEvent);
    return true;
  };
  auto restart = [&](double tEvent, bool jump) -> bool {
    const double tRestart = std::min(events.offsetPast(tEvent), options.tEnd);  // [s]
    lastRestart = tRestart;
    restartEvent = tEvent;
    // IDAReInit zeroes IDA's counters: keep what they counted so far.
    addCounters(counted, collectStatistics(ida, linear.name));
    checkIda(IDAReInit(ida, tRestart, y.get(), yp.get()), "IDAReInit");
    // Time events between the event and the restart are taken with it, not located.
    if (events.nextAfter(tEvent) <= tRestart)
      risks.eventWithinMinimumStep("a time event", events.nextAfter(tEvent), tEvent,
                                   events.offset(tEvent));
    jump = events.skipUntil(tRestart) || jump;
    if (!jump || !options.computeConsistentStart || tRestart >= options.tEnd) return true;
    ++result.statistics.eventReinitialisations;
    if (!consistentAt(tEvent, tRestart)) return false;
    if (!holding) return true;
    // Event iteration: relations that the new values have put clearly on the other side of
    // their zero switch too, and the values are made consistent with them again.
    for (int i = 0;
         i < kMaxEventIterations &&
         held.switchPastHysteresis(*context.workspace, tRestart, N_VGetArrayPointer(y.get()),
                                   N_VGetArrayPointer(yp.get()));
         ++i)
      if (!consistentAt(tEvent, tRestart)) return false;
    held.settle(*context.workspace, tRestart, N_VGetArrayPointer(y.get()),
                N_VGetArrayPointer(yp.get()));
    return true;
  };
  // After IDASolve failed with `flag`: the crossing of a switching function within the step
  // IDA last tried, when there is one (blocked_crossing.h); y and yp then hold IDA's last
  // point, whose derivatives the restart recomputes.
  std::vector<double> yLast, ypLast;
  auto blockedCrossing = [&](int flag) -> std::optional<BlockedCrossing> {
    if (!context.roots || (flag != IDA_ERR_FAIL && flag != IDA_CONV_FAIL)) return std::nullopt;
    double tn = 0.0, tried = 0.0, completed = 0.0;  // [s]
    IDAGetCurrentTime(ida, &tn);
    IDAGetCurrentStep(ida, &tried);
    IDAGetLastStep(ida, &completed);
    // IDASolve left y(tn) in y; the derivatives there from F = 0 (IDA's history may hold
    // too low an order after the failures to give them).
    const int n = system.size();
    yLast.assign(N_VGetArrayPointer(y.get()), N_VGetArrayPointer(y.get()) + n);
    ypLast.assign(N_VGetArrayPointer(yp.get()), N_VGetArrayPointer(yp.get()) + n);
    if (!reinitialisation.correct(tn, yLast, ypLast)) return std::nullopt;
    // The step that failed was up to 4 times (IDA's largest cut) the one it would try next;
    // then the last completed step.
    return findBlockedCrossing(switching, rootCount, rootDirections, tn, yLast, ypLast,
                               {8.0 * std::fabs(tried), std::fabs(completed)});
  };
  // What root k is, for warnings.
  auto rootName = [&](std::size_t k) {
    if (k >= static_cast<std::size_t>(optionRoots))
      return system.relationName(static_cast<int>(k) - optionRoots);
    return k < options.rootNames.size() && !options.rootNames[k].empty()
               ? options.rootNames[k]
               : "switching function " + std::to_string(k + 1);
  };

  // The first sample: the (consistent) start values.
  if (!continued || options.deliverStart) {
    if (deliver(times[firstSample])) return finish();
    if (progress && !progress(times[firstSample], options.tEnd)) {
      result.status = RunStatus::Cancelled;
      return finish();
    }
  }

  // A switch at the start itself (t > 0 at tStart = 0, a switching function that is zero
  // there): the first sample keeps the values at tStart, and the run restarts just past it from
  // values consistent with the switched equations (left as they are, IDA's first step would
  // straddle the switch and fail its error test at any step size).
  double now = options.tStart;  // [s] where IDA's solution is
  const bool timeEventAtStart = events.jumpUntil(events.offsetPast(options.tStart));
  bool switchesAtStart = timeEventAtStart;
  if (!switchesAtStart && optionRoots > 0) {
    std::vector<double> g(static_cast<std::size_t>(optionRoots));
    options.roots(options.tStart, N_VGetArrayPointer(y.get()), N_VGetArrayPointer(yp.get()),
                  g.data());
    switchesAtStart = std::find(g.begin(), g.end(), 0.0) != g.end();
  }
  if (!switchesAtStart && !holding && held.count() > 0) {
    std::vector<double> g(static_cast<std::size_t>(held.count()));
    held.roots(*context.workspace, options.tStart, N_VGetArrayPointer(y.get()),
               N_VGetArrayPointer(yp.get()), g.data());
    switchesAtStart = std::find(g.begin(), g.end(), 0.0) != g.end();
  }
  // Only where the equations do change there (t >= 0 holds on both sides of t = 0, t > 0 does
  // not): the residual of the start values just past tStart against a jump's size, 1e-6 of the
  // values' scale (a smooth residual changes by about 1e-12 of its rate there).
  if (switchesAtStart && span > 0.0) {
    const int n = system.size();
    const double* yStart = N_VGetArrayPointer(y.get());
    const double* ypStart = N_VGetArrayPointer(yp.get());
    std::vector<double> before(static_cast<std::size_t>(n)), after(before.size());
    system.residual(*context.workspace, options.tStart, yStart, ypStart, before.data());
    system.residual(*context.workspace, events.offsetPast(options.tStart), yStart, ypStart,
                    after.data());
    double scale = 1.0;
    for (int i = 0; i < n; ++i)
      scale = std::max({scale, std::fabs(yStart[i]), std::fabs(ypStart[i])});
    switchesAtStart = false;
    for (std::size_t i = 0; i < before.size() && !switchesAtStart; ++i)
      switchesAtStart = std::fabs(after[i] - before[i]) > 1e-6 * scale;
  }
  // A held relation at its zero at the start takes the value it has just past the start
  // (along the tangent of the solution); where that differs, the run restarts there as at a
  // switch.
  if (holding && span > 0.0) {
    const int n = system.size();
    const double* yStart = N_VGetArrayPointer(y.get());
    const double* ypStart = N_VGetArrayPointer(yp.get());
    const double past = events.offsetPast(options.tStart) - options.tStart;  // [s]
    std::vector<double> yPast(yStart, yStart + n);
    for (int i = 0; i < n; ++i)
      yPast[static_cast<std::size_t>(i)] += past * ypStart[i];
    if (held.switchAtStart(*context.workspace, options.tStart, yStart, ypStart,
                           options.tStart + past, yPast.data()))
      switchesAtStart = true;
  }
  if (switchesAtStart) {
    if (timeEventAtStart) ++result.statistics.timeEvents;
    if (!restart(options.tStart, true)) return finish();
    now = std::min(events.offsetPast(options.tStart), options.tEnd);
  } else {
    events.skipUntil(options.tStart);  // kinks at the start change nothing
  }

  // The other samples: IDA in normal mode to each sample time, never past the next time
  // event or tEnd; a sample at an event's time gets the values after it.
  for (std::size_t k = firstSample + 1; k < times.size();) {
    const double tSample = times[k];  // [s]
    if (tSample > now) {
      // Kinks closer together than IDA's current step are stepped over (a table sampled
      // more finely than the solution needs would otherwise cost a step per breakpoint).
      double step = 0.0;  // [s]
      IDAGetCurrentStep(ida, &step);
      events.skipDenseKinks(step);
      const double tStop = std::min(events.next(), options.tEnd);  // [s]
      // Held (SampleAction::Hold), IDA does not step past the sample either: a choice of
      // states about to be switched there must not have been stepped beyond.
      checkIda(IDASetStopTime(ida, hold ? std::min(tStop, tSample) : tStop), "IDASetStopTime");
      const double target = std::min(tSample, tStop);  // [s]
      double reached = target;                         // [s]
      const int flag = IDASolve(ida, target, &reached, y.get(), yp.get(), IDA_NORMAL);
      rethrowPending(context);
      std::vector<int> crossed(static_cast<std::size_t>(rootCount), 0);
      if (flag < 0) {
        // A crossing IDA's steps could not pass (an algebraic unknown jumps there) is a state
        // event; any other failure ends the run.
        const std::optional<BlockedCrossing> blocked = blockedCrossing(flag);
        if (!blocked || blocked->t > target) {
          markFailed(result, ida, "IDASolve", flag, y.get(), yp.get(), context, sunContext.get());
          return finish();
        }
        ++result.statistics.blockedCrossings;
        reached = blocked->t;
        std::copy(blocked->y.begin(), blocked->y.end(), N_VGetArrayPointer(y.get()));
        std::copy(ypLast.begin(), ypLast.end(), N_VGetArrayPointer(yp.get()));
        crossed = blocked->crossed;
      } else if (flag == IDA_ROOT_RETURN) {
        checkIda(IDAGetRootInfo(ida, crossed.data()), "IDAGetRootInfo");
      }
      if (flag == IDA_ROOT_RETURN || flag < 0) {
        // A switching function crossed zero at `reached`: restart there.
        ++result.statistics.stateEvents;
        eventsNearby = reached - lastEvent <= kNearbyEvents * span ? eventsNearby + 1 : 0;
        const auto first = static_cast<std::size_t>(
            std::find_if(crossed.begin(), crossed.end(), [](int c) { return c != 0; }) -
            crossed.begin());
        // A crossing within the minimum step after a restart is not resolved from it.
        if (lastRestart > options.tStart && reached - lastRestart <= events.offset(restartEvent))
          risks.eventWithinMinimumStep("the state event of " + rootName(first), reached,
                                       restartEvent, events.offset(restartEvent));
        lastEvent = reached;
        // Events of a reinitialising root that accumulate (a Zeno point) or chatter end the
        // run there, before their event is taken.
        if (reinitialises(first)) {
          const std::optional<Accumulation> zeno =
              accumulation.record(static_cast<int>(first), reached);
          if (zeno || eventsNearby >= kMaxEventsNearby) {
            result.status = RunStatus::Failed;
            result.failureTime = reached;
            result.message = zeno ? accumulationMessage(rootName(first), reached, *zeno)
                                  : chatteringMessage(rootName(first), reached, eventsNearby,
                                                      kNearbyEvents * span);
            return finish();
          }
        }
        // The model's actions (reinitialised states) before the restart.
        const std::vector<double> yBefore(N_VGetArrayPointer(y.get()),
                                          N_VGetArrayPointer(y.get()) + system.size());
        if (options.onStateEvent)
          options.onStateEvent(reached, crossed.data(), N_VGetArrayPointer(y.get()),
                               N_VGetArrayPointer(yp.get()));
        // The held relations that crossed switch to the side they crossed to.
        if (holding) held.switchCrossed(crossed.data() + optionRoots);
        if (eventsNearby >= kMaxEventsNearby) {
          // A condition that switches back and forth at one point (chattering): root finding
          // is given up for the rest of the run, with a warning, and the relations are
          // evaluated live from there on.
          risks.chattered(rootName(first), reached, eventsNearby, kNearbyEvents * span);
          checkIda(IDARootInit(ida, 0, nullptr), "IDARootInit");
          context.roots = nullptr;
          if (holding) {
            holding = false;
            system.holdRelations(*context.workspace, nullptr);
            reinitialisation.holdRelations(nullptr);
            if (projection) projection->holdRelations(nullptr);
          }
        }
        // The states move on to the restart (they are continuous), so that a condition on
        // them has switched there as a condition on t has: IDA's root lies on the zero of the
        // switching function, where `x > 0.5` is still false. Those the event reinitialised
        // start from their new values at the restart.
        {
          const std::vector<double>& differential = system.differentialIds();
          double* yNow = N_VGetArrayPointer(y.get());
          const double* ypNow = N_VGetArrayPointer(yp.get());
          const double past = std::min(events.offsetPast(reached), options.tEnd) - reached;
          for (std::size_t i = 0; i < differential.size(); ++i)
            if (differential[i] != 0.0 && yNow[i] == yBefore[i]) yNow[i] += past * ypNow[i];
        }
        if (!restart(reached, true)) return finish();
        now = std::max(reached, events.offsetPast(reached));
        continue;
      }
      now = reached;
      if (target == tStop && tStop < options.tEnd) {
        ++result.statistics.timeEvents;
        if (events.jumpUntil(events.offsetPast(tStop))) {
          // Values may jump: restart past the event from consistent values.
          if (!restart(tStop, true)) return finish();
          now = std::min(events.offsetPast(tStop), options.tEnd);
        } else {
          // Only slopes change (a kink): IDA goes on from the event without a restart, so
          // that no step straddles it and the step size it has found is kept.
          events.skipUntil(tStop);
        }
      }
      if (target < tSample) continue;
    }
    // A new sample interval: the NaN retries start again.
    context.nanRetries = 0;
    // IDA interpolates to the sample time exactly; deliver the computed time itself.
    if (deliver(tSample)) {
      result.status = RunStatus::Finished;
      return finish();
    }
    if (progress && !progress(tSample, options.tEnd)) {
      result.status = RunStatus::Cancelled;
      return finish();
    }
    ++k;
  }
  result.status = RunStatus::Finished;
  return finish();
}

}  // namespace ergon::solver
