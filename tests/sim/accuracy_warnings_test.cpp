// Warnings where accuracy is at risk, through whole models (libs/sim/src/model_events.cpp names
// each root for the solver's warnings): a bouncing ball whose bounces accumulate stops with a
// failure naming the event's condition and the analytic rest time (not a warning: its events
// cannot be given up); a pulse shorter than the minimum step between events is named with its
// two times.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "bouncing_ball.h"
#include "model_run.h"
#include "temp_dir.h"

namespace ergon::sim {
namespace {

// Writes `text` to `name` in `dir` and returns its path.
std::string writeModel(const test::TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.file(name);
  std::ofstream(path) << text;
  return path;
}

// The first warning that holds `part`, or "".
std::string warningWith(const test::ModelRun& run, const std::string& part) {
  for (const auto& w : run.result.run.warnings)
    if (w.find(part) != std::string::npos) return w;
  return "";
}

// A ball dropped from h0 with restitution e bounces infinitely often before
// t_rest = t1 (1 + e) / (1 - e) with t1 = sqrt(2 h0 / g) (the flights form a geometric series).
// At rtol 1e-9 the bounces come within 1e-8 of the span of each other before t_rest: the run
// stops there with a failure that names the condition "height < 0" and the limit within 1e-6 s
// of t_rest; no state event is turned off and nothing is counted as chattering that went on.
TEST(ModelAccuracyWarnings, BouncingBallStopsNamingItsConditionAtTheZenoPoint) {
  const test::TempDir dir;
  const test::ModelRun run = test::runModelFile(
      writeModel(dir, "ball.bgm",
                 test_models::bouncingBall(
                     R"r({"t_end": 4.2, "step": 0.01, "rtol": 1e-09, "atol": 1e-11})r")));
  test_models::expectStoppedAtTheZenoPoint(run);
  EXPECT_EQ(run.result.run.statistics.chatteringConditions, 0);
  EXPECT_TRUE(warningWith(run, "chattered").empty());
}

// A force pulse of 1e-13 s at t = 1 in a 2 s run: both its edges are time events, closer than
// the minimum step between events (1e-12 of the span, 2e-12 s), so the second is taken with the
// first's restart, with a warning naming both times; without the pulse, no warning.
TEST(ModelAccuracyWarnings, PulseShorterThanTheMinimumStepIsNamed) {
  const test::TempDir dir;
  for (const std::string force : {"pulse(1, 1e-13)", "pulse(1, 0.1)"}) {
    SCOPED_TRACE(force);
    const test::ModelRun run = test::runModelFile(writeModel(dir, "pulse.bgm", R"m({
  "format": "ergon-bgm", "version": 1, "name": "pulse",
  "elements": [
    {"id": "force", "kind": "Se", "e": ")m" + force + R"m(", "position": [0.0, 0.0]},
    {"id": "mass", "kind": "I", "I": 1.0, "position": [1.0, 0.0]}],
  "bonds": [{"from": "force", "to": "mass"}],
  "outputs": [{"name": "v", "expr": "mass.f"}],
  "run": {"t_end": 2.0, "step": 0.5, "rtol": 1e-08, "atol": 1e-10}})m"));
    ASSERT_EQ(run.result.run.status, solver::RunStatus::Finished) << run.result.run.message;
    const std::string warning = warningWith(run, "within the minimum step");
    if (force == "pulse(1, 0.1)") {
      EXPECT_TRUE(run.result.run.warnings.empty());
      EXPECT_NEAR(run.final("v"), 0.1, 1e-9);  // the impulse of the pulse
      continue;
    }
    EXPECT_EQ(run.result.run.statistics.eventsWithinMinimumStep, 1);
    EXPECT_NE(warning.find("a time event at t = 1.0000000000001 s is within the minimum step "
                           "(2e-12 s) after the event at t = 1 s"),
              std::string::npos)
        << warning;
  }
}

}  // namespace
}  // namespace ergon::sim
