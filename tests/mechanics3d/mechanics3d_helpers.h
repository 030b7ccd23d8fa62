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

/// Classical fixed-step RK4 for x' = f(x), sampled every `sampleStep` (with `substeps` steps
/// between samples) from 0 to tEnd.
template <size_t N>
std::vector<std::array<double, N>> rk4(
    const std::function<std::array<double, N>(const std::array<double, N>&)>& f,
    std::array<double, N> x, double tEnd, double sampleStep, int substeps) {
  std::vector<std::array<double, N>> samples{x};
  const auto n = static_cast<long>(std::llround(tEnd / sampleStep));
  const double h = sampleStep / substeps;  // [s]
  auto axpy = [](const std::array<double, N>& a, double s, const std::array<double, N>& b) {
    std::array<double, N> r{};
    for (size_t i = 0; i < N; ++i)
      r[i] = a[i] + s * b[i];
    return r;
  };
  for (long k = 0; k < n; ++k) {
    for (int j = 0; j < substeps; ++j) {
      const auto k1 = f(x);
      const auto k2 = f(axpy(x, h / 2, k1));
      const auto k3 = f(axpy(x, h / 2, k2));
      const auto k4 = f(axpy(x, h, k3));
      for (size_t i = 0; i < N; ++i)
        x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    samples.push_back(x);
  }
  return samples;
}

}  // namespace ergon::mechanics3d_test
