#pragma once
// Shared helpers of the mechanics3d example tests: build and run a model through the C++ API
// (the ordinary path of `ergon run`), pick result
// columns by name, report measurements, and a fixed-step RK4 reference integrator.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "ergon/dae/compiled_dae.h"
#include "ergon/solver/ida_solver.h"
#include "model_run.h"
#include "rk4.h"
#include "signal_checks.h"

namespace ergon::mechanics3d_test {

/// Absolute path of a file under models/mechanics3d-examples/.
inline std::string examplePath(const std::string& file) {
  return std::string(ERGON_MODELS_DIR) + "/mechanics3d-examples/" + file;
}

using test::ModelRun;

/// Builds a model of models/mechanics3d-examples/ with parameter overrides and its own run
/// settings (changed by `adjust` when given).
inline ModelRun buildRun(const std::string& file, const std::map<std::string, double>& overrides,
                         const std::function<void(sim::RunRequest&)>& adjust) {
  ModelRun run;
  dae::BuildOptions options;
  options.overrides = overrides;
  run.model = dae::buildModel(examplePath(file), options);
  run.request = sim::defaultRequest(run.model);
  if (adjust) adjust(run.request);
  return run;
}

/// Runs exactly as `ergon run` does (sim::simulate, start values from the compiled DAE).
inline ModelRun runModel(const std::string& file,
                         const std::map<std::string, double>& overrides = {},
                         const std::function<void(sim::RunRequest&)>& adjust = {}) {
  ModelRun run = buildRun(file, overrides, adjust);
  run.result = sim::simulate(run.model, run.request);
  return run;
}

using test::expectCleanRun;
using test::expectCleanRunWithStateSwitches;

using test::expectErrorBelow;
using test::reportError;

using test::rk4;

}  // namespace ergon::mechanics3d_test
