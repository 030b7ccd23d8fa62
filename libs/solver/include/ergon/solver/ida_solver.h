#pragma once
// Integration of a DaeSystem with SUNDIALS IDA (variable-order, variable-step BDF).

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "ergon/solver/dae_system.h"

namespace ergon::solver {

enum class LinearSolverKind {
  Automatic,  ///< dense LU below denseLimit unknowns, KLU from there on
  Dense,
  Klu,
};

struct SolverOptions {
  double tStart = 0.0;                  ///< [s]
  double tEnd = 1.0;                    ///< [s]
  double outputStep = 0.01;             ///< [s] spacing of the samples; tEnd is always sampled
  double rtol = 1e-6;                   ///< relative tolerance
  double atol = 1e-8;                   ///< absolute tolerance, used when atolPerVariable is empty
  std::vector<double> atolPerVariable;  ///< size n when given
  double maxStep = 0.0;                 ///< [s], 0: no limit
  double initialStep = 0.0;             ///< [s], 0: IDA's choice
  int maxSteps = 100000;                ///< internal steps allowed between two samples
  /// Keep algebraic unknowns out of the local error test (needed for index-2 systems).
  bool suppressAlgebraic = false;
  /// Absolute tolerances of the algebraic unknowns from the states' (when atolPerVariable is
  /// empty): each algebraic unknown z is tested against the larger of atol and the error
  /// the states' tolerances induce in it, sum_j |dz/dx_j| (rtol |x_j| + atol), computed at the
  /// consistent start (src/algebraic_unknowns.h).
  bool stateInducedTolerances = true;
  /// Put each sample back onto F = 0: the algebraic y and the differential y' solved by
  /// Newton from the states IDA interpolated (models with position-level constraints).
  bool projectSamples = false;
  /// Let IDACalcIC correct the algebraic y and the differential y' at tStart (index 1 only).
  /// When false, (y0, y'0) must already be consistent.
  bool computeConsistentStart = true;
  LinearSolverKind linearSolver = LinearSolverKind::Automatic;
  int denseLimit = 40;

  /// A time where the model switches: the integration stops there and restarts.
  struct TimeEvent {
    double t = 0.0;    ///< [s]
    bool jump = true;  ///< values may jump (recompute the algebraic y and y'); false: a kink
  };
  /// Time events in any order; those from tStart on and before tEnd are used (one at tStart
  /// that may jump, like a zero of a root function there, restarts the run just past tStart).
  std::vector<TimeEvent> timeEvents;
  /// State events: rootCount switching functions g(t, y, y') written into g[0..rootCount);
  /// each zero crossing stops the integration at the crossing (IDA's root finding) and
  /// restarts it from consistent values.
  int rootCount = 0;
  std::function<void(double t, const double* y, const double* yp, double* g)> roots;
  /// Per root: +1 to stop only where it rises through zero, -1 only where it falls, 0 both
  /// (empty: 0 for all).
  std::vector<int> rootDirections;
  /// Per root: what it is, for warnings ("the condition height < 0"); empty or shorter:
  /// "switching function k".
  std::vector<std::string> rootNames;
  /// Called at a state event, before the restart, with per root +1 (rose through zero), -1
  /// (fell) or 0 (did not cross); it may change y (a reinitialisation of states), from which
  /// the restart makes the algebraic y and y' consistent.
  std::function<void(double t, const int* crossed, double* y, double* yp)> onStateEvent;
  /// Per root: whether its events reinitialise states (a model's own events; empty or
  /// shorter: no). Where such a root's events accumulate toward a time (a Zeno point, as a
  /// bouncing ball's) or chatter, the run stops there with a failure naming it, instead of
  /// turning root finding off: going on without its reinitialisations would be wrong.
  std::vector<bool> reinitialisingRoots;
  /// The system's held relations (DaeSystem::relationCount) evaluated live at every residual
  /// and Jacobian instead of held between events: the behaviour before discontinuity locking,
  /// for comparison (their root functions still find the switches).
  bool liveRelations = false;

  /// Continuing a run (dynamic state selection restarts the integration on another system):
  /// the samples are those of a run from `sampleOrigin` (NaN: tStart), of which tStart must
  /// be one, and the sample at tStart itself is not delivered when `deliverStart` is false.
  double sampleOrigin = std::numeric_limits<double>::quiet_NaN();  ///< [s]
  bool deliverStart = true;
  /// What the integration does after a sample (SolverOptions::afterSample).
  enum class SampleAction {
    Continue,  ///< on, IDA stepping past the next sample as it likes
    Hold,      ///< on, but IDA does not step past the next sample
    Stop,      ///< end the integration at this sample (RunResult::stopped)
  };
  /// Called after each sample is delivered, with what was delivered, so that the caller can
  /// end the integration there and go on with another system (dynamic state selection).
  std::function<SampleAction(double t, const double* y, const double* yp)> afterSample;
};

/// Counters from IDA, reported after a run.
struct SolverStatistics {
  long steps = 0;
  long residualEvaluations = 0;  ///< including those for the Jacobian
  long jacobianEvaluations = 0;
  long errorTestFailures = 0;
  long nonlinearIterations = 0;
  long convergenceFailures = 0;  ///< nonlinear solver convergence failures
  long timeEvents = 0;           ///< restarts at time events
  long stateEvents = 0;          ///< restarts at zero crossings of switching functions
  long stateSelections = 0;      ///< switches of the choice of states (dynamic state selection)
  /// Accuracy at risk (each also a warning of the run, RunResult::warnings):
  /// events closer to the event before than the smallest step the run resolves between
  /// events (the restart offset, 1e-12 of the larger of |t| and the span), so that they were
  /// taken with that event's restart instead of being located on their own;
  long eventsWithinMinimumStep = 0;
  /// conditions that chattered (root finding was given up for the rest of the run: 0 or 1);
  long chatteringConditions = 0;
  /// consistent values (IDACalcIC) that needed the retry with full Newton steps and a looser
  /// convergence test, at the start (no warning: very tight tolerances need it) and at
  /// restarts after events (a warning).
  long consistentValueRetries = 0;
  /// Consistent values computed after events (restarts where values may jump): the algebraic
  /// y and the differential y' solved by Newton's method with a line search from the states,
  /// which the event does not change (src/algebraic_unknowns.h); IDACalcIC only where that
  /// does not converge (counted in consistentValueRetries, with a warning).
  long eventReinitialisations = 0;
  /// State events IDA's steps could not cross (the crossing makes an algebraic unknown jump,
  /// so no step across it passes the error test): found within the step IDA failed on and
  /// taken as events there (src/blocked_crossing.h); also counted in stateEvents.
  long blockedCrossings = 0;
  int lastOrder = 0;
  double lastStep = 0.0;
  std::string linearSolver;  ///< "dense" or "klu"
};

enum class RunStatus { Finished, Failed, Cancelled };

struct RunResult {
  RunStatus status = RunStatus::Finished;
  /// Failure message: names the time, the worst unknown and its element.
  std::string message;
  double failureTime = 0.0;
  int worstVariable = -1;
  SolverStatistics statistics;
  /// Warnings IDA reported (never printed to stderr by the solver).
  std::vector<std::string> warnings;
  /// Ended by SolverOptions::afterSample at `stopTime` (status Finished): `stopY` and
  /// `stopYp` are the sample delivered there.
  bool stopped = false;
  double stopTime = 0.0;  ///< [s]
  std::vector<double> stopY, stopYp;
};

/// Adds the counters of IDA's work in `more` (steps, evaluations, failures, iterations) to
/// `total`; events, order, step and solver name stay those of `total`.
void addCounters(SolverStatistics& total, const SolverStatistics& more);

/// Called at each sample time with the solution there. Samples already delivered stay
/// delivered when the run fails later.
using SampleSink = std::function<void(double t, const double* y, const double* yp)>;
/// Called now and then with the current time; returning false cancels the run.
using ProgressCallback = std::function<bool(double t, double tEnd)>;

/// Integrates from (tStart, y0, yp0) to tEnd, delivering samples at tStart, tStart+h, ...
/// and tEnd. Never throws for numerical trouble: it returns Failed with a message.
/// Throws ergon::InputError for invalid options (non-positive step, tEnd < tStart, ...).
RunResult integrate(const DaeSystem& system, const std::vector<double>& y0,
                    const std::vector<double>& yp0, const SolverOptions& options,
                    const SampleSink& sink, const ProgressCallback& progress = {});

}  // namespace ergon::solver
