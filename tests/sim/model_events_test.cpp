// Events of whole runs (libs/sim/src/model_events.cpp with the solver's event handling):
// pulses shorter than IDA's step, a force step whose jump lands in an algebraic unknown in
// both bond orders, and state events of a bang-bang force, each against a closed form.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "bouncing_ball.h"
#include "ergon/base/error.h"
#include "event_models.h"
#include "model_run.h"
#include "temp_dir.h"

namespace ergon::sim {
namespace {

using test::ModelRun;

// Writes `text` to `name` in `dir` and returns its path.
std::string writeModel(const test::TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.file(name);
  std::ofstream(path) << text;
  return path;
}

// Unit-step response x(s) of m x'' + b x' + k x = 1 from rest (s < 0: 0), and its velocity.
struct StepResponse {
  double m, k, b;
  double w0() const { return std::sqrt(k / m); }
  double zeta() const { return b / (2.0 * std::sqrt(k * m)); }
  double wd() const { return w0() * std::sqrt(1.0 - zeta() * zeta()); }
  double x(double s) const {
    if (s <= 0.0) return 0.0;
    const double z = zeta();
    return 1.0 / k *
           (1.0 - std::exp(-z * w0() * s) *
                      (std::cos(wd() * s) + z / std::sqrt(1.0 - z * z) * std::sin(wd() * s)));
  }
  double v(double s) const {
    if (s <= 0.0) return 0.0;
    return 1.0 / k * w0() / std::sqrt(1.0 - zeta() * zeta()) * std::exp(-zeta() * w0() * s) *
           std::sin(wd() * s);
  }
};

// Largest |column - exact(t)| over the samples.
double maxError(const ModelRun& run, const std::string& column,
                const std::function<double(double)>& exact) {
  const auto t = run.column("t");
  const auto values = run.column(column);
  double worst = 0.0;
  for (size_t i = 0; i < t.size(); ++i)
    worst = std::max(worst, std::fabs(values[i] - exact(t[i])));
  return worst;
}

// A 0.2 s force bump in a 3 s run sampled every 0.5 s: IDA's steps are longer than the bump,
// yet the run stops at both of its edges and matches the superposed step responses.
TEST(ModelEvents, ShortPulseIsNotSteppedOver) {
  const test::TempDir dir;
  constexpr double kF = 5.0, kT1 = 1.1, kT = 0.2;
  for (const std::string force : {"5*if(t >= 1.1 && t <= 1.1 + 0.2, 1, 0)", "5*pulse(1.1, 0.2)"}) {
    SCOPED_TRACE(force);
    const ModelRun run = test::runModelFile(
        writeModel(dir, "pulse.bgm",
                   test_models::massSpringDamper(
                       force, R"({"t_end": 3.0, "step": 0.5, "rtol": 1e-08, "atol": 1e-10})")));
    test::expectCleanRun(run);
    const StepResponse unit{1.0, 4.0, 0.4};
    auto x = [&](double t) { return kF * (unit.x(t - kT1) - unit.x(t - kT1 - kT)); };
    auto v = [&](double t) { return kF * (unit.v(t - kT1) - unit.v(t - kT1 - kT)); };
    EXPECT_GT(std::fabs(run.final("x")), 0.05);  // the bump moved the mass
    EXPECT_LT(maxError(run, "x", x), 1e-6);
    EXPECT_LT(maxError(run, "v", v), 1e-6);
    EXPECT_EQ(run.result.run.statistics.timeEvents, 2);
  }
}

// step(t0) and ramp(t0): a force F0 step(2) + r ramp(4) against the superposed responses
// (the ramp's response is the integral of the step response).
TEST(ModelEvents, StepAndRampAreTimeEvents) {
  const test::TempDir dir;
  const ModelRun run = test::runModelFile(
      writeModel(dir, "ramp.bgm",
                 test_models::massSpringDamper(
                     "2*step(2) + 0.5*ramp(4)",
                     R"({"t_end": 6.0, "step": 1.5, "rtol": 1e-09, "atol": 1e-11})")));
  test::expectCleanRun(run);
  const StepResponse unit{1.0, 4.0, 0.4};
  // The response to a unit ramp is the integral of the step response (the system is linear
  // and time-invariant): Simpson's rule on the closed form.
  auto rampResponse = [&](double s) {
    if (s <= 0.0) return 0.0;
    const int n = 2000;
    const double h = s / n;
    double sum = unit.x(0.0) + unit.x(s);
    for (int i = 1; i < n; ++i)
      sum += (i % 2 ? 4.0 : 2.0) * unit.x(i * h);
    return sum * h / 3.0;
  };
  auto x = [&](double t) { return 2.0 * unit.x(t - 2.0) + 0.5 * rampResponse(t - 4.0); };
  EXPECT_LT(maxError(run, "x", x), 1e-7);
  EXPECT_EQ(run.result.run.statistics.timeEvents, 2);
}

// Two masses on one 1-junction (index 2: the second mass's momentum follows from the first,
// and the first's effort is an algebraic unknown) pushed by a force step at t = 5 s. The jump
// lands in that algebraic effort; with the disturbance bond listed first or last the run
// gives the same, closed-form, result.
TEST(ModelEvents, ForceStepIntoAlgebraicUnknownInBothBondOrders) {
  const test::TempDir dir;
  const std::string head = R"m({"format": "ergon-bgm", "version": 1, "name": "two-masses",
  "parameters": [{"name": "m1", "value": 1.0}, {"name": "m2", "value": 3.0},
                 {"name": "k", "value": 16.0}, {"name": "b", "value": 2.0},
                 {"name": "F0", "value": 3.0}, {"name": "t0", "value": 5.0}],
  "elements": [
    {"id": "dist", "kind": "Se", "e": "if(t >= t0, F0, 0)", "position": [0.0, 0.0]},
    {"id": "v", "kind": "1", "position": [1.0, 0.0]},
    {"id": "mass1", "kind": "I", "I": "m1", "position": [2.0, 0.0]},
    {"id": "mass2", "kind": "I", "I": "m2", "position": [2.0, 1.0]},
    {"id": "spring", "kind": "C", "C": "1/k", "position": [3.0, 0.0]},
    {"id": "damper", "kind": "R", "R": "b", "position": [4.0, 0.0]}],
  "outputs": [{"name": "x", "expr": "spring.q"}, {"name": "v", "expr": "mass1.f"},
              {"name": "e1", "expr": "mass1.e"}],
  "run": {"t_end": 10.0, "step": 0.01, "rtol": 1e-08, "atol": 1e-10},
  "bonds": )m";
  const std::string disturbance = R"({"from": "dist", "to": "v"})";
  const std::string others =
      R"({"from": "v", "to": "mass1"}, {"from": "v", "to": "mass2"},
         {"from": "v", "to": "spring"}, {"from": "v", "to": "damper"})";
  const StepResponse unit{4.0, 16.0, 2.0};
  constexpr double kF0 = 3.0, kT0 = 5.0, kM1 = 1.0;
  auto x = [&](double t) { return kF0 * unit.x(t - kT0); };
  auto v = [&](double t) { return kF0 * unit.v(t - kT0); };
  // The effort of mass 1: m1 times the acceleration (F - k x - b v)/(m1 + m2); after the step.
  auto e1 = [&](double t) {
    const double force = t >= kT0 ? kF0 : 0.0;
    return kM1 * (force - 16.0 * x(t) - 2.0 * v(t)) / 4.0;
  };
  std::vector<std::vector<double>> finals;
  for (const std::string& bonds :
       {"[" + disturbance + ", " + others + "]", "[" + others + ", " + disturbance + "]"}) {
    SCOPED_TRACE(bonds);
    const ModelRun run = test::runModelFile(writeModel(dir, "two.bgm", head + bonds + "}"));
    test::expectCleanRun(run);
    ASSERT_TRUE(run.model.indexReduced);
    EXPECT_LT(maxError(run, "x", x), 1e-7);
    EXPECT_LT(maxError(run, "v", v), 1e-7);
    // The sample at t0 itself carries the values after the step.
    EXPECT_LT(maxError(run, "e1", e1), 1e-6);
    EXPECT_EQ(run.result.run.statistics.timeEvents, 1);
    finals.push_back({run.final("x"), run.final("v"), run.final("e1")});
  }
  for (size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(finals[0][i], finals[1][i], 1e-8);
}

// A bang-bang force F = -F0 sign(x) on a free mass (state events: the condition depends on the
// position, an integrator of the velocity). From x = A at rest, x falls as a parabola and
// crosses zero at t1 = sqrt(2 m A / F0), then every 2 t1: the run stops at each crossing.
// Run with the relation held between events (discontinuity locking) and live (as before);
// both must follow the closed form, and the counters of each are printed for the record.
TEST(ModelEvents, BangBangForceSwitchesAtZeroCrossings) {
  const test::TempDir dir;
  constexpr double kMass = 2.0, kF0 = 1.0, kA = 0.5;
  for (const bool live : {false, true}) {
    SCOPED_TRACE(live ? "live relations" : "held relations");
    const ModelRun run = test::runModelFile(
        writeModel(dir, "bang.bgm", R"m({
  "format": "ergon-bgm", "version": 1, "name": "bang-bang",
  "parameters": [{"name": "m", "value": 2.0}, {"name": "F0", "value": 1.0}],
  "elements": [
    {"id": "force", "kind": "Se", "e": "if(x > 0, -F0, F0)", "inputs": ["x"],
     "position": [0.0, 0.0]},
    {"id": "mass", "kind": "I", "I": "m", "position": [1.0, 0.0]},
    {"id": "pos", "kind": "integrator", "x0": 0.5, "position": [2.0, 0.0]}],
  "bonds": [{"from": "force", "to": "mass"}],
  "signals": [{"from": "mass.f", "to": "pos"}, {"from": "pos", "to": "force.x"}],
  "outputs": [{"name": "x", "expr": "pos.out"}, {"name": "v", "expr": "mass.f"}],
  "run": {"t_end": 10.0, "step": 0.05, "rtol": 1e-09, "atol": 1e-11}})m"),
        {}, [live](RunRequest& request) { request.solver.liveRelations = live; });
    const solver::SolverStatistics& counted = run.result.run.statistics;
    std::printf("bang-bang, %s relations: %ld state events, %ld steps, %ld error-test failures\n",
                live ? "live" : "held", counted.stateEvents, counted.steps,
                counted.errorTestFailures);
    test::expectCleanRun(run);
    const double t1 = std::sqrt(2.0 * kMass * kA / kF0);  // [s]
    const double a = kF0 / kMass;                         // [m/s^2]
    // Period 4 t1: with s = t shifted into [-t1, 3 t1), x = A - a s^2/2 for s < t1, then the
    // mirrored parabola -A + a (s - 2 t1)^2/2.
    auto x = [&](double t) {
      const double s = std::fmod(t + t1, 4.0 * t1) - t1;
      if (s < t1) return kA - a * s * s / 2.0;
      return -kA + a * (s - 2.0 * t1) * (s - 2.0 * t1) / 2.0;
    };
    EXPECT_LT(maxError(run, "x", x), 1e-6);
    // Crossings at t1, 3 t1, 5 t1, ... below 10 s.
    const long crossings = static_cast<long>(std::floor((10.0 / t1 + 1.0) / 2.0));
    EXPECT_EQ(run.result.run.statistics.stateEvents, crossings);
    EXPECT_EQ(run.result.run.statistics.timeEvents, 0);
  }
}

}  // namespace
}  // namespace ergon::sim

namespace ergon::sim {
namespace {

// A ball dropped from h0 onto the floor (restitution e): the event "when x < 0" reinitialises
// its momentum to -e p. Free flight between bounces; the bounce times and heights in closed
// form: falls to the floor at t1 = sqrt(2 h0/g) with speed v0 = g t1, then flights of 2 e^k
// v0 / g.
TEST(ModelEvents, BouncingBallReinitialisesItsMomentum) {
  const test::TempDir dir;
  constexpr double kG = test_models::kBallGravity, kH0 = test_models::kBallDrop,
                   kE = test_models::kBallRestitution;
  const ModelRun run = test::runModelFile(
      writeModel(dir, "ball.bgm",
                 test_models::bouncingBall(
                     R"r({"t_end": 3.0, "step": 0.01, "rtol": 1e-09, "atol": 1e-11})r")));
  test::expectCleanRun(run);
  // Bounce times and the speed leaving each bounce.
  const double t1 = std::sqrt(2.0 * kH0 / kG), v0 = kG * t1;
  std::vector<double> bounces{t1}, speeds{v0 * kE};
  while (bounces.back() < 3.0) {
    bounces.push_back(bounces.back() + 2.0 * speeds.back() / kG);
    speeds.push_back(speeds.back() * kE);
  }
  auto x = [&](double t) {
    if (t < t1) return kH0 - kG * t * t / 2.0;
    size_t k = 0;
    while (k + 1 < bounces.size() && bounces[k + 1] <= t)
      ++k;
    const double s = t - bounces[k];
    return speeds[k] * s - kG * s * s / 2.0;
  };
  EXPECT_LT(maxError(run, "x", x), 1e-6);
  const long expected = static_cast<long>(bounces.size()) - 1;  // those before 3 s
  EXPECT_EQ(run.result.run.statistics.stateEvents, expected);
}

// The same ball, at the default settings, to 10 s: its bounces accumulate toward
// t_rest = t1 (1 + e) / (1 - e) (infinitely many, shorter and shorter), which no run can pass.
// The run stops before t_rest with a failure naming the condition and a limit within 1e-6 s of
// t_rest; every sample it wrote is above the floor (none fell through it).
TEST(ModelEvents, BouncingBallStopsAtItsZenoPoint) {
  const test::TempDir dir;
  const ModelRun run = test::runModelFile(
      writeModel(dir, "ball.bgm", test_models::bouncingBall(R"r({"t_end": 10.0, "step": 0.01})r")));
  test_models::expectStoppedAtTheZenoPoint(run);
  const double tRest = test_models::ballRestTime();
  EXPECT_LT(run.result.run.failureTime, tRest);
  const std::vector<double> t = run.column("t"), x = run.column("x");
  ASSERT_FALSE(t.empty());
  EXPECT_LT(t.back(), tRest);
  EXPECT_GT(t.back(), tRest - 0.02);
  for (double height : x)
    EXPECT_GT(height, -1e-9);
}

// A ball that comes to rest, written as docs/file-format.md says: a memory `flight` (an
// integrator with no rate) that the bounce sets to 0 when the rebound would be slower than
// v_rest, gravity times `flight`, and the height set to 0 at each bounce. At the default
// settings, to 10 s: the parabolas of the closed form, bounce by bounce, then at rest on the
// floor from the last bounce on.
TEST(ModelEvents, BouncingBallComesToRestWhereTheModelSaysSo) {
  const test::TempDir dir;
  constexpr double kG = 9.81, kH0 = 1.0, kE = 0.8, kRest = 0.01;
  const ModelRun run = test::runModelFile(writeModel(dir, "ball.bgm", R"m({
  "format": "ergon-bgm", "version": 1, "name": "resting-ball",
  "parameters": [{"name": "m", "value": 0.5}, {"name": "g", "value": 9.81},
                 {"name": "e_r", "value": 0.8}, {"name": "v_rest", "value": 0.01}],
  "elements": [
    {"id": "gravity", "kind": "Se", "inputs": ["flying"], "e": "-m*g*flying",
     "position": [0.0, 0.0]},
    {"id": "ball", "kind": "I", "I": "m", "position": [1.0, 0.0]},
    {"id": "height", "kind": "integrator", "x0": 1.0, "position": [2.0, 0.0]},
    {"id": "none", "kind": "gain", "k": 0.0, "position": [3.0, 0.0]},
    {"id": "flight", "kind": "integrator", "x0": 1.0, "position": [4.0, 0.0]}],
  "bonds": [{"from": "gravity", "to": "ball"}],
  "signals": [{"from": "ball.f", "to": "height"}, {"from": "height", "to": "none"},
              {"from": "none", "to": "flight"}, {"from": "flight", "to": "gravity.flying"}],
  "outputs": [{"name": "x", "expr": "height"}, {"name": "flying", "expr": "flight"}],
  "events": [{"when": "height < 0", "reinit": [
    {"state": "ball.p", "value": "if(-ball.p < m*v_rest/e_r, 0, -e_r*ball.p)"},
    {"state": "flight", "value": "if(-ball.p < m*v_rest/e_r, 0, 1)"},
    {"state": "height", "value": "0"}]}],
  "run": {"t_end": 10.0, "step": 0.01}})m"));
  test::expectCleanRun(run);
  // Bounce k at bounces[k] with the speed arriving there; rest at the first bounce whose
  // rebound would be slower than v_rest.
  const double t1 = std::sqrt(2.0 * kH0 / kG);
  std::vector<double> bounces{t1}, arriving{kG * t1};
  while (kE * arriving.back() >= kRest) {
    arriving.push_back(kE * arriving.back());
    bounces.push_back(bounces.back() + 2.0 * arriving.back() / kG);
  }
  const double tRest = bounces.back();
  auto x = [&](double t) {
    if (t < t1) return kH0 - kG * t * t / 2.0;
    if (t >= tRest) return 0.0;
    size_t k = 0;
    while (k + 1 < bounces.size() && bounces[k + 1] <= t)
      ++k;
    const double s = t - bounces[k];
    return kE * arriving[k] * s - kG * s * s / 2.0;
  };
  EXPECT_LT(maxError(run, "x", x), 1e-8);
  EXPECT_EQ(run.result.run.statistics.stateEvents, static_cast<long>(bounces.size()));
  EXPECT_EQ(run.column("x").back(), 0.0);
  EXPECT_EQ(run.column("flying").back(), 0.0);
}

// A thermostat with hysteresis: the heater (an integrator with no rate, i.e. a memory that
// only events change) goes off when the room passes Thi and on when it falls below Tlo. The
// room follows T' = (P h - (T - Ta)/R)/C: exponentials between switches, at analytic times.
TEST(ModelEvents, ThermostatWithHysteresisSwitchesAtAnalyticTimes) {
  const test::TempDir dir;
  const ModelRun run =
      test::runModelFile(writeModel(dir, "thermostat.bgm", test_models::thermostat()));
  test::expectCleanRun(run);
  constexpr double kTa = 10.0, kPR = 15.0, kTau = 100.0, kLo = 19.0, kHi = 21.0;
  // Switching times: heat 18 -> 21, then cool 21 -> 19 and heat 19 -> 21 in turn.
  const double heatFirst = kTau * std::log((kTa + kPR - 18.0) / (kTa + kPR - kHi));
  const double cool = kTau * std::log((kHi - kTa) / (kLo - kTa));
  const double heat = kTau * std::log((kTa + kPR - kLo) / (kTa + kPR - kHi));
  std::vector<double> switches{heatFirst};
  while (switches.back() < 400.0)
    switches.push_back(switches.back() + (switches.size() % 2 ? cool : heat));
  auto temperature = [&](double t) {
    if (t < heatFirst) return kTa + kPR + (18.0 - kTa - kPR) * std::exp(-t / kTau);
    size_t k = 0;
    while (k + 1 < switches.size() && switches[k + 1] <= t)
      ++k;
    const double s = t - switches[k];
    const bool heating = k % 2 == 1;  // after the first switch (off), then on, off, ...
    const double from = heating ? kLo : kHi, to = heating ? kTa + kPR : kTa;
    return to + (from - to) * std::exp(-s / kTau);
  };
  EXPECT_LT(maxError(run, "T", temperature), 1e-6);
  EXPECT_EQ(run.result.run.statistics.stateEvents, static_cast<long>(switches.size()) - 1);
}

// An event whose condition is not one comparison, or that reinitialises a variable the
// solver does not integrate as a state, is refused when the run starts, naming it.
TEST(ModelEvents, BadEventsAreRefusedNamingThem) {
  const test::TempDir dir;
  const std::string head = R"m({"format": "ergon-bgm", "version": 1, "name": "bad",
  "elements": [{"id": "gravity", "kind": "Se", "e": "-1", "position": [0.0, 0.0]},
               {"id": "ball", "kind": "I", "I": "1", "position": [1.0, 0.0]}],
  "bonds": [{"from": "gravity", "to": "ball"}],
  "run": {"t_end": 1.0, "step": 0.5, "rtol": 1e-08, "atol": 1e-10},
  "events": )m";
  auto message = [&](const std::string& events) {
    try {
      test::runModelFile(writeModel(dir, "bad.bgm", head + events + "}"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(R"([{"when": "ball.p < 0 && t > 1", "reinit": [{"state": "ball.p",
                          "value": "0"}]}])")
                .find("the condition must be one comparison"),
            std::string::npos);
  EXPECT_NE(message(R"([{"when": "ball.p < -0.5", "reinit": [{"state": "gravity.e",
                          "value": "0"}]}])")
                .find("'gravity.e' is not a state the solver integrates"),
            std::string::npos);
}

}  // namespace
}  // namespace ergon::sim
