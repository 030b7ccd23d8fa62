// Events that make an algebraic unknown jump, in models where that unknown stays algebraic
// after the reduction: the force of a rigid constraint (a C with compliance 0 joining two
// masses, index 3) when the force that drives them switches. A state event (a condition on a
// position), a relay with hysteresis (model events that reinitialise a memory) and a time
// event (step(t0)), each at the model's default settings and at rtol 1e-10, against the
// piecewise closed form: the pair moves as one mass m1 + m2 under the drive, and the rod
// carries m2 times their acceleration.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "model_run.h"
#include "temp_dir.h"

namespace ergon::sim {
namespace {

using test::ModelRun;

// Masses [kg] of the pair.
constexpr double kM1 = 1.0, kM2 = 3.0, kMass = kM1 + kM2;

// Two masses on a rigid rod (rod.q = x1 - x2 held at 0), mass 1 pushed by the effort `drive`
// of its inputs x (mass 1's position) and h (the memory `relay`, an integrator with no rate),
// with the model's `events` and run settings `run`.
std::string rigidPair(const std::string& drive, const std::string& events, const std::string& run) {
  return R"m({"format": "ergon-bgm", "version": 1, "name": "rigid-pair",
  "parameters": [{"name": "m1", "value": 1.0}, {"name": "m2", "value": 3.0}],
  "elements": [
    {"id": "force", "kind": "Se", "e": ")m" +
         drive + R"m(", "inputs": ["x", "h"], "position": [0.0, 0.0]},
    {"id": "j1", "kind": "1", "position": [1.0, 0.0]},
    {"id": "mass1", "kind": "I", "I": "m1", "position": [2.0, 0.0]},
    {"id": "z", "kind": "0", "position": [3.0, 0.0]},
    {"id": "rod", "kind": "C", "C": 0.0, "q": "x1 - x2", "inputs": ["x1", "x2"],
     "position": [3.0, 1.0]},
    {"id": "j2", "kind": "1", "position": [4.0, 0.0]},
    {"id": "mass2", "kind": "I", "I": "m2", "position": [5.0, 0.0]},
    {"id": "pos1", "kind": "integrator", "x0": 0.0, "position": [2.0, 1.0]},
    {"id": "pos2", "kind": "integrator", "x0": 0.0, "position": [5.0, 1.0]},
    {"id": "none", "kind": "gain", "k": 0.0, "position": [6.0, 0.0]},
    {"id": "relay", "kind": "integrator", "x0": 1.0, "position": [7.0, 0.0]}],
  "bonds": [{"from": "force", "to": "j1"}, {"from": "j1", "to": "mass1"},
            {"from": "j1", "to": "z"}, {"from": "z", "to": "rod"}, {"from": "z", "to": "j2"},
            {"from": "j2", "to": "mass2"}],
  "signals": [{"from": "j1.f", "to": "pos1"}, {"from": "j2.f", "to": "pos2"},
              {"from": "pos1", "to": "force.x"}, {"from": "relay", "to": "force.h"},
              {"from": "pos1", "to": "rod.x1"}, {"from": "pos2", "to": "rod.x2"},
              {"from": "pos1", "to": "none"}, {"from": "none", "to": "relay"}],
  "outputs": [{"name": "x", "expr": "pos1"}, {"name": "v", "expr": "j1.f"},
              {"name": "rod_force", "expr": "rod.e"}],
  "events": )m" +
         events + R"m(,
  "run": )m" +
         run + "}";
}

// Motion under a piecewise-constant drive: phases of constant acceleration, each starting at
// `t` [s] from x [m], v [m/s] with acceleration a [m/s^2].
struct Phase {
  double t, x, v, a;
};

// The exact position, velocity and rod force [N] (m2 a) at time t [s].
struct PiecewiseMotion {
  std::vector<Phase> phases;
  const Phase& at(double t) const {
    size_t k = 0;
    while (k + 1 < phases.size() && phases[k + 1].t <= t)
      ++k;
    return phases[k];
  }
  double x(double t) const {
    const Phase& p = at(t);
    const double s = t - p.t;
    return p.x + p.v * s + p.a * s * s / 2.0;
  }
  double v(double t) const {
    const Phase& p = at(t);
    return p.v + p.a * (t - p.t);
  }
  double rodForce(double t) const { return kM2 * at(t).a; }
  // Appends the phase that starts where the last one reaches `xSwitch` (going the way `up`
  // says), with the acceleration `a`.
  void switchAt(double xSwitch, bool up, double a) {
    const Phase& p = phases.back();
    // p.x + p.v s + p.a s^2/2 = xSwitch: the first root s > 0 in that direction.
    const double A = p.a / 2.0, B = p.v, C = p.x - xSwitch;
    const double root = std::sqrt(B * B - 4.0 * A * C);
    const double s1 = (-B - root) / (2.0 * A), s2 = (-B + root) / (2.0 * A);
    double s = 0.0;
    for (double candidate : {std::min(s1, s2), std::max(s1, s2)})
      if (candidate > 1e-12 && ((p.v + p.a * candidate > 0.0) == up)) {
        s = candidate;
        break;
      }
    phases.push_back({p.t + s, xSwitch, p.v + p.a * s, a});
  }
};

// Writes the model and runs it at its own settings, or at rtol 1e-10 / atol 1e-12 (`tight`);
// with `live`, the relations of the unknowns evaluated live (as before discontinuity locking).
ModelRun runPair(const test::TempDir& dir, const std::string& text, bool tight, bool live = false) {
  const std::string path = dir.file("pair.bgm");
  std::ofstream(path) << text;
  return test::runModelFile(path, {}, [tight, live](RunRequest& request) {
    request.solver.liveRelations = live;
    if (!tight) return;
    request.solver.rtol = 1e-10;
    request.solver.atol = 1e-12;
  });
}

// Largest deviations of x, v and the rod force from `exact` over the samples, skipping the
// samples within `near` [s] of a switch (the rod force there is that of either side).
struct Deviations {
  double x = 0.0, v = 0.0, force = 0.0;
};
Deviations deviations(const ModelRun& run, const PiecewiseMotion& exact) {
  Deviations d;
  const auto t = run.column("t"), x = run.column("x"), v = run.column("v");
  const auto force = run.column("rod_force");
  for (size_t i = 0; i < t.size(); ++i) {
    d.x = std::max(d.x, std::fabs(x[i] - exact.x(t[i])));
    d.v = std::max(d.v, std::fabs(v[i] - exact.v(t[i])));
    bool nearSwitch = false;
    for (const Phase& p : exact.phases)
      nearSwitch = nearSwitch || (p.t > 0.0 && std::fabs(t[i] - p.t) < 1e-6);
    if (!nearSwitch) d.force = std::max(d.force, std::fabs(force[i] - exact.rodForce(t[i])));
  }
  return d;
}

// The bounds of the comparison: the default run (rtol 1e-6) and the tight one (rtol 1e-10).
void expectWithin(const Deviations& d, bool tight) {
  const double motion = tight ? 1e-8 : 1e-5;  // [m], [m/s]
  EXPECT_LT(d.x, motion);
  EXPECT_LT(d.v, motion);
  EXPECT_LT(d.force, tight ? 1e-8 : 1e-5);  // [N]
}

// if(x > 0.5, F2, F1): a state event on mass 1's position; the rod force jumps from m2 F1/M
// to m2 F2/M where x crosses 0.5. Before, no step of IDA across the crossing passed the error
// test (the rod force is algebraic), and the run ended with IDA_ERR_FAIL there.
TEST(AlgebraicJumpEvents, StateEventOnAPositionSwitchesTheRodForce) {
  const test::TempDir dir;
  constexpr double kF1 = 2.0, kF2 = -1.0;
  PiecewiseMotion exact{{{0.0, 0.0, 0.0, kF1 / kMass}}};
  exact.switchAt(0.5, true, kF2 / kMass);
  // Held between events (discontinuity locking) and live (as before); the counters of each
  // are printed for the record.
  for (const bool tight : {false, true})
    for (const bool live : {false, true}) {
      SCOPED_TRACE(std::string(tight ? "rtol 1e-10" : "default settings") +
                   (live ? ", live relations" : ", held relations"));
      const ModelRun run =
          runPair(dir, rigidPair("if(x > 0.5, -1, 2)", "[]", R"({"t_end": 3.0})"), tight, live);
      const solver::SolverStatistics& counted = run.result.run.statistics;
      std::printf(
          "rigid pair, %s, %s relations: %ld state events, %ld steps, %ld error-test "
          "failures, %ld blocked crossings\n",
          tight ? "rtol 1e-10" : "default settings", live ? "live" : "held", counted.stateEvents,
          counted.steps, counted.errorTestFailures, counted.blockedCrossings);
      test::expectCleanRun(run);
      expectWithin(deviations(run, exact), tight);
      EXPECT_EQ(run.result.run.statistics.stateEvents, 1);
      EXPECT_EQ(run.result.run.statistics.timeEvents, 0);
      EXPECT_GE(run.result.run.statistics.eventReinitialisations, 1);
    }
}

// A relay with hysteresis: the memory h (+1 or -1) drives the pair with F0 h; the events set it
// to -1 when x rises past 0.6 and to +1 when x falls below 0.2. The rod force jumps at every
// reinitialisation; the pair oscillates between the thresholds and beyond.
TEST(AlgebraicJumpEvents, RelayWithHysteresisSwitchesTheRodForceAtItsEvents) {
  const test::TempDir dir;
  constexpr double kF0 = 2.0, kHi = 0.6, kLo = 0.2, kEnd = 8.0;
  const double a = kF0 / kMass;
  PiecewiseMotion exact{{{0.0, 0.0, 0.0, a}}};
  while (exact.phases.back().t < kEnd) {
    const bool pushing = exact.phases.back().a > 0.0;
    exact.switchAt(pushing ? kHi : kLo, pushing, pushing ? -a : a);
  }
  const std::string events =
      R"([{"when": "pos1 > 0.6", "reinit": [{"state": "relay", "value": "-1"}]},
          {"when": "pos1 < 0.2", "reinit": [{"state": "relay", "value": "1"}]}])";
  for (const bool tight : {false, true}) {
    SCOPED_TRACE(tight ? "rtol 1e-10" : "default settings");
    const ModelRun run = runPair(dir, rigidPair("2*h", events, R"({"t_end": 8.0})"), tight);
    test::expectCleanRun(run);
    expectWithin(deviations(run, exact), tight);
    const long switches = static_cast<long>(exact.phases.size()) - 2;  // those before t_end
    EXPECT_EQ(run.result.run.statistics.stateEvents, switches);
    EXPECT_GE(run.result.run.statistics.eventReinitialisations, switches);
  }
}

// step(t0): the drive 2 - 3 step(1.3) switches at a time event; the rod force jumps there.
TEST(AlgebraicJumpEvents, TimeEventStepSwitchesTheRodForce) {
  const test::TempDir dir;
  constexpr double kT0 = 1.3;
  PiecewiseMotion exact{{{0.0, 0.0, 0.0, 2.0 / kMass}}};
  const Phase& first = exact.phases.front();
  exact.phases.push_back({kT0, first.a * kT0 * kT0 / 2.0, first.a * kT0, -1.0 / kMass});
  for (const bool tight : {false, true}) {
    SCOPED_TRACE(tight ? "rtol 1e-10" : "default settings");
    const ModelRun run =
        runPair(dir, rigidPair("2 - 3*step(1.3)", "[]", R"({"t_end": 3.0})"), tight);
    test::expectCleanRun(run);
    expectWithin(deviations(run, exact), tight);
    EXPECT_EQ(run.result.run.statistics.timeEvents, 1);
    EXPECT_EQ(run.result.run.statistics.stateEvents, 0);
    EXPECT_EQ(run.result.run.statistics.eventReinitialisations, 1);
  }
}

}  // namespace
}  // namespace ergon::sim
