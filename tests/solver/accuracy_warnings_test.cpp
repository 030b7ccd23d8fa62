// Warnings where accuracy is at risk (libs/solver/src/accuracy_warnings.cpp and the event loop
// of ida_solver.cpp): an event within the minimum step of the one before, a condition that
// chattered, a restart whose consistent values needed a retry. Each is one line of
// the run's warnings, naming what and when, and a counter of its statistics; the runs' values
// are checked against their closed forms as well.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_systems.h"

namespace ergon::solver::test {
namespace {

// Options of a run from 0 to tEnd [s], sampled every step [s], at the given tolerances.
SolverOptions runOptions(double tEnd, double step, double rtol, double atol) {
  SolverOptions options;
  options.tEnd = tEnd;
  options.outputStep = step;
  options.rtol = rtol;
  options.atol = atol;
  return options;
}

// x' = z, 0 = z - [t > t1] - [t > t2]: two jumps of the algebraic z, at t1 and t2 [s].
LambdaSystem twoJumps(double t1, double t2) {
  return LambdaSystem(
      densePattern(2), {1.0, 0.0},
      [t1, t2](double t, const double* y, const double* yp, double* r) {
        r[0] = yp[0] - y[1];
        r[1] = y[1] - (t > t1 ? 1.0 : 0.0) - (t > t2 ? 1.0 : 0.0);
      },
      [](double, const double*, const double*, double cj, double* v) {
        v[0] = cj;    // dr0/dx
        v[1] = 0.0;   // dr1/dx
        v[2] = -1.0;  // dr0/dz
        v[3] = 1.0;   // dr1/dz
      });
}

// Whether one of `warnings` holds every one of `parts`.
bool hasWarning(const std::vector<std::string>& warnings, const std::vector<std::string>& parts) {
  for (const auto& w : warnings) {
    bool all = true;
    for (const auto& part : parts)
      all = all && w.find(part) != std::string::npos;
    if (all) return true;
  }
  return false;
}

// Two time events 1e-13 s apart, closer than the restart offset (1e-12 of the span 2 s): the
// second is taken with the first's restart, with a warning naming both times. Events 1e-3 s
// apart are located one by one, without a warning. Either way x = (t - t1)+ + (t - t2)+.
TEST(AccuracyWarnings, EventWithinTheMinimumStepOfTheOneBefore) {
  for (const double gap : {1e-13, 1e-3}) {
    SCOPED_TRACE(gap);
    const double t1 = 0.73, t2 = 0.73 + gap;
    const LambdaSystem system = twoJumps(t1, t2);
    SolverOptions options = runOptions(2.0, 0.25, 1e-8, 1e-10);
    options.timeEvents = {{t1, true}, {t2, true}};
    Samples samples;
    const RunResult result = integrate(system, {0.0, 0.0}, {0.0, 0.0}, options, samples.sink(2));
    ASSERT_EQ(result.status, RunStatus::Finished) << result.message;
    for (size_t k = 0; k < samples.t.size(); ++k) {
      const double t = samples.t[k];
      EXPECT_NEAR(samples.y[k][0], std::max(0.0, t - t1) + std::max(0.0, t - t2), 1e-8);
    }
    if (gap < 1e-12) {
      EXPECT_EQ(result.statistics.eventsWithinMinimumStep, 1);
      EXPECT_EQ(result.warnings.size(), 1u);
      EXPECT_TRUE(hasWarning(result.warnings, {"a time event at t = 0.7300000000001 s",
                                               "within the minimum step (2e-12 s)", "t = 0.73 s"}))
          << (result.warnings.empty() ? "no warning" : result.warnings.front());
    } else {
      EXPECT_EQ(result.statistics.eventsWithinMinimumStep, 0);
      EXPECT_TRUE(result.warnings.empty()) << result.warnings.front();
      EXPECT_EQ(result.statistics.timeEvents, 2);
    }
    for (const auto& w : result.warnings)
      EXPECT_EQ(w.find('\n'), std::string::npos) << "one line each: " << w;
  }
}

// x' = -x + [x < 0.5] from x = 1 slides along x = 0.5 from ln 2 on: the condition chatters,
// root finding is given up, and the warning names the condition (SolverOptions::rootNames)
// and the time; x stays max(0.5, e^-t).
TEST(AccuracyWarnings, ChatteringConditionIsNamedAndCounted) {
  const LambdaSystem system(
      densePattern(1), {1.0},
      [](double, const double* y, const double* yp, double* r) {
        r[0] = yp[0] + y[0] - (y[0] < 0.5 ? 1.0 : 0.0);
      },
      [](double, const double*, const double*, double cj, double* v) { v[0] = 1.0 + cj; });
  SolverOptions options = runOptions(1.0, 0.1, 1e-8, 1e-10);
  options.rootCount = 1;
  options.roots = [](double, const double* y, const double*, double* g) { g[0] = y[0] - 0.5; };
  options.rootNames = {"the condition x < 0.5"};
  Samples samples;
  const RunResult result = integrate(system, {1.0}, {-1.0}, options, samples.sink(1));
  // (Without events the residual is discontinuous on the sliding line and IDA may give up
  // later: the status is not checked, the samples delivered are.)
  EXPECT_EQ(result.statistics.chatteringConditions, 1);
  ASSERT_FALSE(result.warnings.empty()) << result.message;
  EXPECT_TRUE(hasWarning(result.warnings, {"the condition x < 0.5 chattered near t = 0.69"}))
      << result.warnings.front();
  ASSERT_GE(samples.t.size(), 7u);
  for (size_t k = 0; k < samples.t.size(); ++k)
    EXPECT_NEAR(samples.y[k][0], std::max(0.5, std::exp(-samples.t[k])), 1e-6);
}

// x' = z, 0 = z - 1 - [t > t0] + A sin(K (z - 1)): the algebraic z jumps from 1 to 2 at t0,
// and its residual carries deterministic noise of about 3e-3 of the error level at z = 2 (as
// cancellation does in a large residual), exactly zero at the start value z = 1. At the restart
// Newton's method (converged to rounding) cannot get below the noise, nor can IDACalcIC's
// tight test (1e-4 of the error level, with its line search); its retry (full Newton steps,
// 0.0033) can: a warning names the event's time.
TEST(AccuracyWarnings, RestartThatNeededTheConsistentValueRetry) {
  constexpr double kT0 = 0.73, kRtol = 1e-8, kAtol = 1e-10;
  constexpr double kNoise = 3e-3 * (2.0 * kRtol + kAtol);  // 3e-3 of z = 2's error level
  const LambdaSystem system(
      densePattern(2), {1.0, 0.0},
      [kT0](double t, const double* y, const double* yp, double* r) {
        r[0] = yp[0] - y[1];
        r[1] = y[1] - 1.0 - (t > kT0 ? 1.0 : 0.0) + kNoise * std::sin(1e14 * (y[1] - 1.0));
      },
      [](double, const double*, const double*, double cj, double* v) {
        v[0] = cj;
        v[1] = 0.0;
        v[2] = -1.0;
        v[3] = 1.0;
      });
  SolverOptions options = runOptions(2.0, 0.25, kRtol, kAtol);
  options.timeEvents = {{kT0, true}};
  Samples samples;
  const RunResult result = integrate(system, {0.0, 1.0}, {1.0, 0.0}, options, samples.sink(2));
  ASSERT_EQ(result.status, RunStatus::Finished) << result.message;
  // Newton's failure and IDACalcIC's own retry.
  EXPECT_EQ(result.statistics.consistentValueRetries, 2);
  EXPECT_EQ(result.statistics.eventReinitialisations, 1);
  EXPECT_TRUE(
      hasWarning(result.warnings, {"the restart after the event at t = 0.73 s", "needed a retry"}))
      << (result.warnings.empty() ? "no warning" : result.warnings.front());
  for (size_t k = 0; k < samples.t.size(); ++k) {
    const double t = samples.t[k];
    EXPECT_NEAR(samples.y[k][0], t + std::max(0.0, t - kT0), 1e-7) << "t = " << t;
  }
}

}  // namespace
}  // namespace ergon::solver::test
