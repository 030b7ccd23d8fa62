// A model built only to run (BuildOptions::keepForListings false, as `ergon run` builds it)
// frees the flat system and the reduction before it compiles: its runs must give, bit for
// bit, what a fully kept model's runs give (outputs, the notes on constrained starts), and
// what needs the freed parts refuses instead of reading freed data.

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "ergon/base/error.h"
#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"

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

}  // namespace
}  // namespace ergon::sim
