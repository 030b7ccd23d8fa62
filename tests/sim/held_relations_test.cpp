// Discontinuity locking: relations of the unknowns held between events (the residual is
// smooth within a mode), switched at the zero crossings of their switching functions with a
// small hysteresis. Each case against its closed form, and against the same model with the
// relations evaluated live (SolverOptions::liveRelations, the behaviour before):
// - a thermostat whose hysteresis band is one relation of the equations that reads the
//   heater it drives (no memory integrator, no model event): h = if(T < Tlo + (Thi - Tlo) h,
//   1, 0); its switching times are those of the exponentials between the thresholds;
// - a mass sliding into a stiff contact if(x > 0, -k x, 0): the contact time, its duration
//   (half a period of the contact's oscillation) and the exit velocity.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "model_run.h"
#include "temp_dir.h"

namespace ergon::sim {
namespace {

using test::ModelRun;

// Runs the model text at its own settings, the relations held or live.
ModelRun runText(const test::TempDir& dir, const std::string& text, bool live) {
  const std::string path = dir.file("model.bgm");
  std::ofstream(path) << text;
  return test::runModelFile(path, {},
                            [live](RunRequest& request) { request.solver.liveRelations = live; });
}

// The times [s] where a column's samples change from below `level` to above it or back,
// each interpolated linearly between the two samples.
std::vector<double> crossings(const ModelRun& run, const std::string& column, double level) {
  const auto t = run.column("t"), v = run.column(column);
  std::vector<double> out;
  for (size_t i = 1; i < t.size(); ++i)
    if ((v[i - 1] < level) != (v[i] < level))
      out.push_back(t[i - 1] + (level - v[i - 1]) / (v[i] - v[i - 1]) * (t[i] - t[i - 1]));
  return out;
}

// Prints the counters of a run, for the record of the comparison.
void record(const char* what, const ModelRun& run) {
  const solver::SolverStatistics& s = run.result.run.statistics;
  std::printf(
      "%s: %s at t = %g s, %ld state events, %ld steps, %ld error-test failures, %ld "
      "blocked crossings, %zu warnings %s\n",
      what, run.result.run.status == solver::RunStatus::Finished ? "finished" : "failed",
      run.result.table.rows.empty() ? 0.0 : run.result.table.rows.back()[0], s.stateEvents, s.steps,
      s.errorTestFailures, s.blockedCrossings, run.result.run.warnings.size(),
      run.result.run.message.c_str());
}

// The thermostat: the room T' = (Ta + PR h - T)/tau (Ta 10, PR 15, tau 100 s) from 18, the
// heater h the relation h = (T < Tlo + (Thi - Tlo) h): on, it stays on until T passes Thi;
// off, it stays off until T falls below Tlo. The heater is an expr block that reads its own
// output through a unit gain.
std::string schmittThermostat() {
  return R"m({
  "format": "ergon-bgm", "version": 1, "name": "schmitt-thermostat",
  "parameters": [{"name": "Ta", "value": 10.0}, {"name": "PR", "value": 15.0},
                 {"name": "tau", "value": 100.0}, {"name": "Tlo", "value": 19.0},
                 {"name": "Thi", "value": 21.0}],
  "elements": [
    {"id": "rate", "kind": "expr", "expr": "(Ta + PR*h - T)/tau", "inputs": ["T", "h"],
     "position": [0.0, 0.0]},
    {"id": "room", "kind": "integrator", "x0": 18.0, "position": [1.0, 0.0]},
    {"id": "heater", "kind": "expr", "expr": "if(T < Tlo + (Thi - Tlo)*h, 1, 0)",
     "inputs": ["T", "h"], "position": [2.0, 0.0]},
    {"id": "loop", "kind": "gain", "k": 1.0, "position": [3.0, 0.0]}],
  "signals": [{"from": "rate", "to": "room"}, {"from": "room", "to": "rate.T"},
              {"from": "heater", "to": "rate.h"}, {"from": "room", "to": "heater.T"},
              {"from": "heater", "to": "loop"}, {"from": "loop", "to": "heater.h"}],
  "outputs": [{"name": "T", "expr": "room"}, {"name": "h", "expr": "heater"}],
  "run": {"t_end": 400.0, "step": 0.5, "rtol": 1e-09, "atol": 1e-11}})m";
}

// The thermostat's switching times over 400 s: heating from 18 towards 25 until 21
// (tau ln(7/4)), then cooling towards 10 until 19 (tau ln(11/9)), heating from 19 until 21
// (tau ln(3/2)), and so on.
std::vector<double> thermostatSwitches() {
  constexpr double kTau = 100.0, kEnd = 400.0;
  std::vector<double> out{kTau * std::log(7.0 / 4.0)};
  for (bool heating = false; out.back() < kEnd; heating = !heating)
    out.push_back(out.back() + kTau * (heating ? std::log(3.0 / 2.0) : std::log(11.0 / 9.0)));
  out.pop_back();
  return out;
}

TEST(HeldRelations, ThermostatWithItsBandInOneRelationSwitchesAtTheClosedFormTimes) {
  const test::TempDir dir;
  const std::vector<double> exact = thermostatSwitches();
  const ModelRun held = runText(dir, schmittThermostat(), false);
  record("thermostat, held relations", held);
  test::expectCleanRun(held);
  // Every switch is one state event, at the closed form's time: the heater's samples change
  // between the two samples around it, and the room's temperature at the samples follows the
  // exponentials to the integration's accuracy.
  EXPECT_EQ(held.result.run.statistics.stateEvents, static_cast<long>(exact.size()));
  const std::vector<double> switches = crossings(held, "h", 0.5);
  ASSERT_EQ(switches.size(), exact.size());
  for (size_t k = 0; k < exact.size(); ++k)
    EXPECT_NEAR(switches[k], exact[k], 0.5) << "switch " << k;  // the samples' spacing
  // The room between the switches: the exponential from the last switch.
  const auto t = held.column("t"), room = held.column("T");
  double worst = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    size_t k = 0;
    while (k < exact.size() && exact[k] <= t[i])
      ++k;
    const bool heating = k % 2 == 0;
    const double from = k == 0 ? 18.0 : heating ? 19.0 : 21.0;
    const double since = k == 0 ? 0.0 : exact[k - 1];
    const double target = heating ? 25.0 : 10.0;
    bool nearSwitch = false;
    for (double s : exact)
      nearSwitch = nearSwitch || std::fabs(t[i] - s) < 1e-6;
    if (nearSwitch) continue;
    const double expected = target + (from - target) * std::exp(-(t[i] - since) / 100.0);
    worst = std::max(worst, std::fabs(room[i] - expected));
  }
  // [K] at rtol 1e-9 on values of 20; a switch dt late would leave |T'| dt, 0.04 K/s dt.
  EXPECT_LT(worst, 1e-6);
  // The heater never switches between the thresholds' events: no chattering, no warning.
  EXPECT_EQ(held.result.run.statistics.chatteringConditions, 0);

  // Live (as before): the heater's relation is evaluated inside IDA's steps, where at the
  // threshold it takes the other value and back as Newton's iterates cross it; the run never
  // gets past the first threshold (IDA_TOO_MUCH_WORK there, with no state event).
  const ModelRun live = runText(dir, schmittThermostat(), true);
  record("thermostat, live relations", live);
  EXPECT_EQ(live.result.run.status, solver::RunStatus::Failed);
  EXPECT_LT(live.result.run.failureTime, exact.front() + 1.0);
  EXPECT_GT(live.result.run.statistics.errorTestFailures,
            100 * held.result.run.statistics.errorTestFailures);
}

// The contact: a mass m = 1 kg at x0 = -0.1 m moving at v0 = 1 m/s into a wall of stiffness
// k = 1e6 N/m at x = 0 (force if(x > 0, -k x, 0) on it). Exact: contact at t = 0.1 s, half a
// period pi sqrt(m/k) in contact, exit at -v0, then x = -v0 (t - t_exit).
std::string contact() {
  return R"m({
  "format": "ergon-bgm", "version": 1, "name": "contact",
  "parameters": [{"name": "m", "value": 1.0}, {"name": "k", "value": 1e6}],
  "elements": [
    {"id": "wall", "kind": "Se", "e": "if(x > 0, -k*x, 0)", "inputs": ["x"],
     "position": [0.0, 0.0]},
    {"id": "mass", "kind": "I", "I": "m", "p0": 1.0, "position": [1.0, 0.0]},
    {"id": "position", "kind": "integrator", "x0": -0.1, "position": [2.0, 0.0]}],
  "bonds": [{"from": "wall", "to": "mass"}],
  "signals": [{"from": "mass.f", "to": "position"}, {"from": "position", "to": "wall.x"}],
  "outputs": [{"name": "x", "expr": "position"}, {"name": "v", "expr": "mass.f"}],
  "run": {"t_end": 0.3, "step": 0.001}})m";
}

TEST(HeldRelations, StiffContactEntersAndLeavesAtTheClosedFormTimes) {
  const test::TempDir dir;
  constexpr double kContact = 0.1, kDuration = 3.14159265358979323846 / 1000.0;  // [s]
  const ModelRun held = runText(dir, contact(), false);
  record("contact, held relations", held);
  test::expectCleanRun(held);
  // Two state events: in at 0.1 s, out half a period later.
  EXPECT_EQ(held.result.run.statistics.stateEvents, 2);
  // After the contact: x = -v0 (t - t_exit) exactly; the samples give t_exit and v.
  const auto t = held.column("t"), x = held.column("x"), v = held.column("v");
  double worstX = 0.0, worstV = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < kContact - 1e-9) {
      worstX = std::max(worstX, std::fabs(x[i] - (-0.1 + t[i])));
      worstV = std::max(worstV, std::fabs(v[i] - 1.0));
    } else if (t[i] > kContact + kDuration + 1e-9) {
      worstX = std::max(worstX, std::fabs(x[i] + (t[i] - kContact - kDuration)));
      worstV = std::max(worstV, std::fabs(v[i] + 1.0));
    } else {
      const double s = t[i] - kContact;
      worstX = std::max(worstX, std::fabs(x[i] - std::sin(1000.0 * s) / 1000.0));
      worstV = std::max(worstV, std::fabs(v[i] - std::cos(1000.0 * s)));
    }
  }
  EXPECT_LT(worstX, 1e-6);  // [m]: rtol 1e-6 of the 0.1 m travelled, and the contact time
  EXPECT_LT(worstV, 1e-4);  // [m/s]: the exit velocity -v0
  EXPECT_NEAR(held.final("v"), -1.0, 1e-4);

  // Live: IDA's error test sees the switch of the force inside its steps.
  const ModelRun live = runText(dir, contact(), true);
  record("contact, live relations", live);
  test::expectCleanRun(live);
  EXPECT_LT(held.result.run.statistics.errorTestFailures,
            live.result.run.statistics.errorTestFailures);
}

}  // namespace
}  // namespace ergon::sim
