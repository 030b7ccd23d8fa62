// One built model, several runs at once: a BuiltModel is immutable, so two runs of it on two
// threads must give, bit for bit, what one run gives alone. (Run under ThreadSanitizer with
// ERGON_SANITIZE=thread, test.sh does, this is also the data-race check of the shared model.)

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"

namespace ergon::sim {
namespace {

// The table of a run of `model` with every variable recorded (which resolves the eliminated
// unknowns' values from the shared model) over [0, tEnd].
ResultTable runAll(const dae::BuiltModel& model, double tEnd) {
  RunRequest request = defaultRequest(model);
  request.solver.tEnd = tEnd;
  request.outputsAndVariables = true;
  SimulationResult r = simulate(model, request);
  EXPECT_EQ(r.run.status, solver::RunStatus::Finished) << r.run.message;
  EXPECT_TRUE(r.run.warnings.empty());
  return r.table;
}

// Same columns and the same bits in every cell (NaN payloads included).
void expectIdentical(const ResultTable& a, const ResultTable& b, const std::string& what) {
  ASSERT_EQ(a.columns, b.columns) << what;
  ASSERT_EQ(a.rows.size(), b.rows.size()) << what;
  for (size_t i = 0; i < a.rows.size(); ++i) {
    ASSERT_EQ(a.rows[i].size(), b.rows[i].size()) << what << ", row " << i;
    ASSERT_EQ(std::memcmp(a.rows[i].data(), b.rows[i].data(), a.rows[i].size() * sizeof(double)), 0)
        << what << ": row " << i << " differs";
  }
}

// A run alone, then two at once on two threads, of the same built model.
void checkConcurrentRuns(const std::string& file, double tEnd) {
  const dae::BuiltModel model = dae::buildModel(file);
  const ResultTable alone = runAll(model, tEnd);
  ASSERT_GT(alone.rows.size(), 1u);
  ResultTable first, second;
  std::thread a([&] { first = runAll(model, tEnd); });
  std::thread b([&] { second = runAll(model, tEnd); });
  a.join();
  b.join();
  expectIdentical(alone, first, file + " (first thread)");
  expectIdentical(alone, second, file + " (second thread)");
}

// The robot: index reduction, start values carried over to new states, KLU.
TEST(ConcurrentRuns, TheRobotRunsTwiceAtOnceBitForBit) {
  checkConcurrentRuns(std::string(ERGON_MODELS_DIR) + "/robot-rrp/robot.bgm", 2.0);
}

// A hierarchical chain (components, many eliminated unknowns) and signal blocks with a table.
TEST(ConcurrentRuns, ExamplesRunTwiceAtOnceBitForBit) {
  checkConcurrentRuns(std::string(ERGON_MODELS_DIR) + "/examples/hierarchical-chain.bgm", 2.0);
  checkConcurrentRuns(std::string(ERGON_MODELS_DIR) + "/examples/signal-blocks.bgm", 2.0);
}

}  // namespace
}  // namespace ergon::sim
