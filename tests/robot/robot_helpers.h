#pragma once
// Shared helpers of the robot tests: build and run the RRP models through the C++ API, pick
// result columns by name, compare sampled signals, and record measured errors in the log.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"

namespace ergon::robot_test {

/// Absolute path of a file under models/ ("robot-rrp/robot.bgm").
inline std::string modelPath(const std::string& relative) {
  return std::string(ERGON_MODELS_DIR) + "/" + relative;
}

/// A built model and the result of one run.
struct RobotRun {
  dae::BuiltModel model;
  sim::RunRequest request;
  sim::SimulationResult result;

  /// The samples of one column, by name ("t", an output name, or any variable with --all).
  std::vector<double> column(const std::string& name) const {
    const auto& cols = result.table.columns;
    auto it = std::find(cols.begin(), cols.end(), name);
    if (it == cols.end()) {
      ADD_FAILURE() << "no column \"" << name << "\" in the results";
      return std::vector<double>(result.table.rows.size(), 0.0);
    }
    const auto c = static_cast<size_t>(it - cols.begin());
    std::vector<double> values;
    values.reserve(result.table.rows.size());
    for (const auto& row : result.table.rows) values.push_back(row[c]);
    return values;
  }
};

/// Builds `file` (an absolute path) and runs it with its own run settings, changed by `adjust`.
inline RobotRun runModel(const std::string& file, const dae::BuildOptions& options = {},
                         const std::function<void(sim::RunRequest&)>& adjust = {}) {
  RobotRun run;
  run.model = dae::buildModel(file, options);
  run.request = sim::defaultRequest(run.model);
  if (adjust) adjust(run.request);
  run.result = sim::simulate(run.model, run.request);
  return run;
}

/// Every run must reach t_end without solver warnings, with the 2001 samples of 0..20 s.
inline void expectCleanRun(const RobotRun& run) {
  EXPECT_EQ(run.result.run.status, solver::RunStatus::Finished) << run.result.run.message;
  EXPECT_TRUE(run.result.run.warnings.empty())
      << run.result.run.warnings.size() << " warnings, first: "
      << (run.result.run.warnings.empty() ? "" : run.result.run.warnings.front());
  ASSERT_EQ(run.result.table.rows.size(), 2001u);
  EXPECT_NEAR(run.result.table.rows.back()[0], 20.0, 1e-12);
}

/// Largest |computed_i - exact(t_i)| over the samples.
inline double maxAbsError(const std::vector<double>& t, const std::vector<double>& computed,
                          const std::function<double(double)>& exact) {
  double worst = 0.0;
  for (size_t i = 0; i < t.size(); ++i) worst = std::max(worst, std::abs(computed[i] - exact(t[i])));
  return worst;
}

/// Largest |x| of a sampled signal.
inline double maxAbs(const std::vector<double>& x) {
  double m = 0.0;
  for (double v : x) m = std::max(m, std::abs(v));
  return m;
}

/// Prints and records a measured quantity (so that it appears in the test log and the XML).
inline void report(const std::string& what, double value) {
  std::ostringstream text;
  text.precision(4);
  text << value;
  std::cout << "[measured] " << what << ": " << text.str() << "\n";
  ::testing::Test::RecordProperty(what, text.str());
}

}  // namespace ergon::robot_test
