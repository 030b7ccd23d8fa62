#pragma once
// Shared by the tests that run whole models: build and run a model file through the C++ API
// (as `ergon run` does), pick result columns by name, and check that a run ended cleanly.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"

namespace ergon::test {

/// Absolute path of a file under models/ ("examples/series-rlc.bgm").
inline std::string modelPath(const std::string& relative) {
  return std::string(ERGON_MODELS_DIR) + "/" + relative;
}

/// A built model and the result of running it.
struct ModelRun {
  dae::BuiltModel model;
  sim::RunRequest request;
  sim::SimulationResult result;

  /// The samples of one column, by name ("t", an output name, or any variable with --all);
  /// a missing column fails the test and gives NaNs.
  std::vector<double> column(const std::string& name) const {
    const auto& cols = result.table.columns;
    auto it = std::find(cols.begin(), cols.end(), name);
    if (it == cols.end()) {
      ADD_FAILURE() << "no column \"" << name << "\" in the results";
      return std::vector<double>(result.table.rows.size(), std::nan(""));
    }
    const auto c = static_cast<size_t>(it - cols.begin());
    std::vector<double> values;
    values.reserve(result.table.rows.size());
    for (const auto& row : result.table.rows)
      values.push_back(row[c]);
    return values;
  }
  /// The value of a column in the last sample.
  double final(const std::string& name) const { return column(name).back(); }

  double rtol() const { return request.solver.rtol; }
  double atol() const { return request.solver.atol; }
};

/// Builds `file` (absolute path) with `options` and runs it with its own run settings,
/// changed by `adjust` when given.
inline ModelRun runModelFile(const std::string& file, const dae::BuildOptions& options = {},
                             const std::function<void(sim::RunRequest&)>& adjust = {}) {
  ModelRun run;
  run.model = dae::buildModel(file, options);
  run.request = sim::defaultRequest(run.model);
  if (adjust) adjust(run.request);
  run.result = sim::simulate(run.model, run.request);
  return run;
}

/// The run reached t_end, finished, and the solver warned of nothing.
inline void expectCleanRun(const ModelRun& run) {
  EXPECT_EQ(run.result.run.status, solver::RunStatus::Finished) << run.result.run.message;
  EXPECT_TRUE(run.result.run.warnings.empty())
      << run.result.run.warnings.size() << " warnings, first: "
      << (run.result.run.warnings.empty() ? "" : run.result.run.warnings.front());
  ASSERT_FALSE(run.result.table.rows.empty());
  EXPECT_NEAR(run.result.table.rows.back()[0], run.request.solver.tEnd, 1e-9);
}

/// As expectCleanRun, but the run may have switched its choice of states (dynamic state
/// selection): every warning it has is one of those switches.
inline void expectCleanRunWithStateSwitches(const ModelRun& run) {
  EXPECT_EQ(run.result.run.status, solver::RunStatus::Finished) << run.result.run.message;
  for (const auto& w : run.result.run.warnings)
    EXPECT_EQ(w.rfind("state selection: ", 0), 0u) << w;
  ASSERT_FALSE(run.result.table.rows.empty());
  EXPECT_NEAR(run.result.table.rows.back()[0], run.request.solver.tEnd, 1e-9);
}

}  // namespace ergon::test
