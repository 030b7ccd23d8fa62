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

#include "model_run.h"
#include "signal_checks.h"

namespace ergon::robot_test {

using test::maxAbs;
using test::maxAbsError;
using test::modelPath;
using RobotRun = test::ModelRun;

/// Builds `file` (an absolute path) and runs it with its own run settings, changed by `adjust`.
inline RobotRun runModel(const std::string& file, const dae::BuildOptions& options = {},
                         const std::function<void(sim::RunRequest&)>& adjust = {}) {
  return test::runModelFile(file, options, adjust);
}

/// Every run must reach t_end without solver warnings, with the 2001 samples of 0..20 s.
inline void expectFullRobotRun(const RobotRun& run) {
  test::expectCleanRun(run);
  ASSERT_EQ(run.result.table.rows.size(), 2001u);
  EXPECT_NEAR(run.result.table.rows.back()[0], 20.0, 1e-12);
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
