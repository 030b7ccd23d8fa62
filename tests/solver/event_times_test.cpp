// Events in solver::integrate (libs/solver/src/event_times.cpp and the event loop of
// ida_solver.cpp): time events stop IDA exactly and restart it with consistent algebraic
// values, kinks are passed without a restart, root functions find state events; each against
// the closed form of a small hand-written DAE.

#include "event_times.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "test_systems.h"

namespace ergon::solver::test {
namespace {

TEST(EventTimes, KeepsTheEventsInsideTheRunInOrderOncePerTime) {
  EventTimes events({{3.0, false}, {-1.0, true}, {1.0, false}, {3.0, true}, {5.0, true}}, 0.0, 5.0);
  EXPECT_EQ(events.next(), 1.0);
  EXPECT_FALSE(events.jumpUntil(1.0));
  EXPECT_TRUE(events.jumpUntil(3.0));
  EXPECT_FALSE(events.skipUntil(events.offsetPast(1.0)));
  EXPECT_EQ(events.next(), 3.0);
  EXPECT_TRUE(events.skipUntil(3.0));  // 3.0 is a jump: one of its two events is
  EXPECT_TRUE(std::isinf(events.next()));
  // The restart offset: 1e-12 of the larger of |t| and the span.
  EXPECT_NEAR(events.offsetPast(2.0) - 2.0, 5e-12, 1e-15);
}

// Options of a run from 0 to tEnd [s], sampled every step [s], at the given tolerances.
SolverOptions runOptions(double tEnd, double step, double rtol, double atol) {
  SolverOptions options;
  options.tEnd = tEnd;
  options.outputStep = step;
  options.rtol = rtol;
  options.atol = atol;
  return options;
}

// x' = z, 0 = z - u(t) with u = 0 before t0 and 1 after (the jump lands in the algebraic z).
LambdaSystem switchedSystem(double t0) {
  return LambdaSystem(
      densePattern(2), {1.0, 0.0},
      [t0](double t, const double* y, const double* yp, double* r) {
        r[0] = yp[0] - y[1];
        r[1] = y[1] - (t > t0 ? 1.0 : 0.0);
      },
      [](double, const double*, const double*, double cj, double* v) {
        v[0] = cj;    // dr0/dx
        v[1] = 0.0;   // dr1/dx
        v[2] = -1.0;  // dr0/dz
        v[3] = 1.0;   // dr1/dz
      });
}

TEST(IdaEvents, TimeEventRestartsWithTheJumpedAlgebraicValue) {
  constexpr double kT0 = 0.73;
  const LambdaSystem system = switchedSystem(kT0);
  SolverOptions options = runOptions(2.0, 0.5, 1e-8, 1e-10);
  options.timeEvents = {{kT0, true}};
  Samples samples;
  const RunResult result = integrate(system, {0.0, 0.0}, {0.0, 0.0}, options, samples.sink(2));
  ASSERT_EQ(result.status, RunStatus::Finished) << result.message;
  EXPECT_TRUE(result.warnings.empty());
  EXPECT_EQ(result.statistics.timeEvents, 1);
  EXPECT_EQ(result.statistics.stateEvents, 0);
  ASSERT_EQ(samples.t.size(), 5u);
  for (size_t k = 0; k < samples.t.size(); ++k) {
    const double t = samples.t[k];
    EXPECT_NEAR(samples.y[k][0], std::max(0.0, t - kT0), 1e-9) << "t = " << t;
    EXPECT_NEAR(samples.y[k][1], t > kT0 ? 1.0 : 0.0, 1e-9) << "t = " << t;
  }
  // Counters span the restart (IDAReInit zeroes IDA's own).
  EXPECT_GT(result.statistics.steps, 4);
}

// A condition that switches at the start itself: z = [t > 0] as a time event at tStart, and
// z = [sin(3t) > 0] through a root function that is zero at tStart (the run ends before the
// sine falls again at pi/3). The first sample keeps the values at t = 0 (z = 0); the run
// restarts just past it with z = 1, and x = t. Before, IDA's first step straddled the switch
// and failed its error test at every step size.
TEST(IdaEvents, SwitchAtTheStartRestartsJustPastIt) {
  for (const bool timeEvent : {true, false}) {
    SCOPED_TRACE(timeEvent ? "time event" : "root function");
    const LambdaSystem system(
        densePattern(2), {1.0, 0.0},
        [timeEvent](double t, const double* y, const double* yp, double* r) {
          r[0] = yp[0] - y[1];
          r[1] = y[1] - ((timeEvent ? t : std::sin(3.0 * t)) > 0.0 ? 1.0 : 0.0);
        },
        [](double, const double*, const double*, double cj, double* v) {
          v[0] = cj;
          v[1] = 0.0;
          v[2] = -1.0;
          v[3] = 1.0;
        });
    SolverOptions options = runOptions(1.0, 0.25, 1e-8, 1e-10);
    if (timeEvent) {
      options.timeEvents = {{0.0, true}};
    } else {
      options.rootCount = 1;
      options.roots = [](double t, const double*, const double*, double* g) {
        g[0] = std::sin(3.0 * t);
      };
    }
    Samples samples;
    const RunResult result = integrate(system, {0.0, 0.0}, {0.0, 0.0}, options, samples.sink(2));
    ASSERT_EQ(result.status, RunStatus::Finished) << result.message;
    EXPECT_TRUE(result.warnings.empty());
    ASSERT_EQ(samples.t.size(), 5u);
    EXPECT_EQ(samples.y[0][1], 0.0);  // at t = 0 the condition is false
    for (size_t k = 1; k < samples.t.size(); ++k) {
      const double t = samples.t[k];
      EXPECT_NEAR(samples.y[k][0], t, 1e-8) << "t = " << t;
      EXPECT_NEAR(samples.y[k][1], 1.0, 1e-8) << "t = " << t;
    }
  }
}

TEST(IdaEvents, ChatteringConditionIsGivenUpWithAWarning) {
  // x' = -x + [x < 0.5] from x = 1: x decays as e^-t to 0.5 at t1 = ln 2; below 0.5 the
  // condition pushes it back up at once (x' = 1 - x > 0), above it pulls it down: it slides
  // along 0.5, and the root function chatters there.
  const LambdaSystem system(
      densePattern(1), {1.0},
      [](double, const double* y, const double* yp, double* r) {
        r[0] = yp[0] + y[0] - (y[0] < 0.5 ? 1.0 : 0.0);
      },
      [](double, const double*, const double*, double cj, double* v) { v[0] = 1.0 + cj; });
  SolverOptions options = runOptions(1.0, 0.1, 1e-8, 1e-10);
  options.rootCount = 1;
  options.roots = [](double, const double* y, const double*, double* g) { g[0] = y[0] - 0.5; };
  Samples samples;
  const RunResult result = integrate(system, {1.0}, {-1.0}, options, samples.sink(1));
  // Sliding along x = 0.5 from ln 2 on: the chattering is noticed and root finding given up
  // with a warning, instead of an endless series of events. (Without events the residual is
  // discontinuous on the sliding line, and IDA may then give up too: a model that slides needs
  // another formulation.)
  ASSERT_FALSE(result.warnings.empty()) << result.message;
  EXPECT_TRUE(std::any_of(result.warnings.begin(), result.warnings.end(),
                          [](const std::string& w) { return w.find("chattered") != w.npos; }));
  EXPECT_GE(result.statistics.stateEvents, 20);
  ASSERT_GE(samples.t.size(), 7u);
  for (size_t k = 0; k < samples.t.size(); ++k)
    EXPECT_NEAR(samples.y[k][0], std::max(0.5, std::exp(-samples.t[k])), 1e-6)
        << "t = " << samples.t[k];
}

TEST(IdaEvents, StateEventAtTheAnalyticCrossing) {
  // x' = v, v' = -1 + 3 [x < 0] (falls, then pushed up below 0): from x = 1 at rest, x = 1 -
  // t^2/2 reaches 0 at t1 = sqrt 2 with v1 = -sqrt 2; then x = v1 s + s^2 (s = t - t1) until it
  // returns to 0 at s = -v1 = sqrt 2.
  const LambdaSystem system(
      densePattern(2), {1.0, 1.0},
      [](double, const double* y, const double* yp, double* r) {
        r[0] = yp[0] - y[1];
        r[1] = yp[1] - (y[0] < 0.0 ? 2.0 : -1.0);
      },
      [](double, const double*, const double*, double cj, double* v) {
        v[0] = cj;
        v[1] = 0.0;
        v[2] = -1.0;
        v[3] = cj;
      });
  SolverOptions options = runOptions(2.5, 0.05, 1e-9, 1e-11);
  options.rootCount = 1;
  options.roots = [](double, const double* y, const double*, double* g) { g[0] = y[0]; };
  Samples samples;
  const RunResult result = integrate(system, {1.0, 0.0}, {0.0, -1.0}, options, samples.sink(2));
  ASSERT_EQ(result.status, RunStatus::Finished) << result.message;
  EXPECT_TRUE(result.warnings.empty());
  EXPECT_EQ(result.statistics.stateEvents, 1);
  const double t1 = std::sqrt(2.0), v1 = -std::sqrt(2.0);
  for (size_t k = 0; k < samples.t.size(); ++k) {
    const double t = samples.t[k], s = t - t1;
    const double x = t < t1 ? 1.0 - t * t / 2.0 : v1 * s + s * s;
    EXPECT_NEAR(samples.y[k][0], x, 1e-7) << "t = " << t;
  }
}

}  // namespace
}  // namespace ergon::solver::test
