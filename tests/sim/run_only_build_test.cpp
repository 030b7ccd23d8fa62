// A model built only to run (BuildOptions::keepForListings false, as `ergon run` builds it)
// frees the flat system and the reduction before it compiles: its runs must give, bit for
// bit, what a fully kept model's runs give (outputs, the notes on constrained starts), and
// what needs the freed parts refuses instead of reading freed data.

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <string>

#include "ergon/base/error.h"
#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"
#include "temp_dir.h"

namespace ergon::sim {
namespace {

// A run of the declared outputs over [0, tEnd].
SimulationResult runOutputs(const dae::BuiltModel& model, double tEnd) {
  RunRequest request = defaultRequest(model);
  request.solver.tEnd = tEnd;
  SimulationResult r = simulate(model, request);
  EXPECT_EQ(r.run.status, solver::RunStatus::Finished) << r.run.message;
  EXPECT_TRUE(r.run.warnings.empty());
  return r;
}

void checkRunOnlyBuild(const std::string& file, double tEnd) {
  const dae::BuiltModel kept = dae::buildModel(file);
  dae::BuildOptions options;
  options.keepForListings = false;
  const dae::BuiltModel runOnly = dae::buildModel(file, options);
  EXPECT_TRUE(kept.listable);
  EXPECT_FALSE(runOnly.listable);
  EXPECT_TRUE(runOnly.flat.system.unknowns.empty());
  EXPECT_TRUE(runOnly.solvedSystem.equations.empty());

  const SimulationResult a = runOutputs(kept, tEnd);
  const SimulationResult b = runOutputs(runOnly, tEnd);
  ASSERT_EQ(a.table.columns, b.table.columns) << file;
  ASSERT_EQ(a.table.rows.size(), b.table.rows.size()) << file;
  ASSERT_GT(a.table.rows.size(), 1u) << file;
  for (size_t i = 0; i < a.table.rows.size(); ++i)
    ASSERT_EQ(std::memcmp(a.table.rows[i].data(), b.table.rows[i].data(),
                          a.table.rows[i].size() * sizeof(double)),
              0)
        << file << ": row " << i << " differs";
  EXPECT_EQ(a.notes, b.notes) << file;
  EXPECT_EQ(a.run.statistics.steps, b.run.statistics.steps) << file;

  // Every variable needs the reduction: refused as a bug of the caller, not read freed.
  EXPECT_THROW(dae::allVariableNames(runOnly), InternalError);
  RunRequest all = defaultRequest(runOnly);
  all.allVariables = true;
  EXPECT_THROW(simulate(runOnly, all), InternalError);
}

// The robot: index reduction, constrained starts (a note compares them), KLU.
TEST(RunOnlyBuild, TheRobotRunsAsAKeptModelDoes) {
  checkRunOnlyBuild(std::string(ERGON_MODELS_DIR) + "/robot-rrp/robot.bgm", 2.0);
}

// Components with many eliminated unknowns, and signal blocks with a table.
TEST(RunOnlyBuild, ExamplesRunAsKeptModelsDo) {
  checkRunOnlyBuild(std::string(ERGON_MODELS_DIR) + "/examples/hierarchical-chain.bgm", 2.0);
  checkRunOnlyBuild(std::string(ERGON_MODELS_DIR) + "/examples/signal-blocks.bgm", 2.0);
}

// Switching points and the model's own events are found by the build: a model built only to
// run keeps them (it once lost both: a pulse 0.01 s long in a run of 1 s steps was stepped
// over, and an event never fired). The integral of the pulse is its length; the ball's momentum
// is reset to 0 when it first falls below -0.5 (p = -t under a unit force: at t = 0.5).
TEST(RunOnlyBuild, EventsAndSwitchingPointsAreKept) {
  const test::TempDir dir;
  const std::string file = dir.file("events.bgm");
  std::ofstream(file) << R"m({"format": "ergon-bgm", "version": 1, "name": "events",
  "elements": [{"id": "u", "kind": "expr", "expr": "pulse(1, 0.01)", "position": [0.0, 0.0]},
               {"id": "x", "kind": "integrator", "x0": 0.0, "position": [1.0, 0.0]},
               {"id": "gravity", "kind": "Se", "e": "-1", "position": [0.0, 1.0]},
               {"id": "ball", "kind": "I", "I": "1", "position": [1.0, 1.0]}],
  "bonds": [{"from": "gravity", "to": "ball"}],
  "signals": [{"from": "u", "to": "x"}],
  "events": [{"when": "ball.p < -0.5", "reinit": [{"state": "ball.p", "value": "0"}]}],
  "outputs": [{"name": "x", "expr": "x"}, {"name": "p", "expr": "ball.p"}],
  "run": {"t_end": 3.0, "step": 1.0, "rtol": 1e-08, "atol": 1e-10}})m";
  checkRunOnlyBuild(file, 3.0);
  dae::BuildOptions options;
  options.keepForListings = false;
  const dae::BuiltModel model = dae::buildModel(file, options);
  const SimulationResult r = runOutputs(model, 3.0);
  EXPECT_GE(r.run.statistics.timeEvents, 2);
  EXPECT_GE(r.run.statistics.stateEvents, 1);
  ASSERT_EQ(r.table.rows.size(), 4u);
  EXPECT_NEAR(r.table.rows.back()[1], 0.01, 1e-9);  // x(3) = the pulse's length [s]
  // p(3): reset to 0 at 0.5 s, falls again, reset at 1.0, 1.5, ..., 3.0: between 0 and -0.5.
  EXPECT_LE(r.table.rows.back()[2], 1e-9);
  EXPECT_GE(r.table.rows.back()[2], -0.5 - 1e-9);
}

}  // namespace
}  // namespace ergon::sim
