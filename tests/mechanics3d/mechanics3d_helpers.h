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
#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"
#include "ergon/solver/ida_solver.h"

namespace ergon::mechanics3d_test {

/// Absolute path of a file under models/mechanics3d-examples/.
inline std::string examplePath(const std::string& file) {
  return std::string(ERGON_MODELS_DIR) + "/mechanics3d-examples/" + file;
}

/// A built model and the result of one run.
struct ModelRun {
  dae::BuiltModel model;
  sim::RunRequest request;
  sim::SimulationResult result;

  /// The samples of one column, by name ("t" or an output name).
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
    for (const auto& row : result.table.rows) values.push_back(row[c]);
    return values;
  }
  double rtol() const { return request.solver.rtol; }
};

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
inline ModelRun runModel(const std::string& file, const std::map<std::string, double>& overrides = {},
                         const std::function<void(sim::RunRequest&)>& adjust = {}) {
  ModelRun run = buildRun(file, overrides, adjust);
  run.result = sim::simulate(run.model, run.request);
  return run;
}

/// Every run must reach t_end without solver warnings.
inline void expectCleanRun(const ModelRun& run) {
  EXPECT_EQ(run.result.run.status, solver::RunStatus::Finished) << run.result.run.message;
  EXPECT_TRUE(run.result.run.warnings.empty())
      << run.result.run.warnings.size() << " warnings, first: "
      << (run.result.run.warnings.empty() ? "" : run.result.run.warnings.front());
  ASSERT_FALSE(run.result.table.rows.empty());
  EXPECT_NEAR(run.result.table.rows.back()[0], run.request.solver.tEnd, 1e-9);
}

/// Prints and records a measured quantity beside its bound.
inline void reportError(const std::string& what, double error, double bound) {
  std::cout << "[measured] " << what << ": " << error << " (bound " << bound << ")\n";
  ::testing::Test::RecordProperty(what, std::to_string(error));
}

/// Classical fixed-step RK4 for x' = f(x), sampled every `sampleStep` (with `substeps` steps
/// between samples) from 0 to tEnd.
template <size_t N>
std::vector<std::array<double, N>> rk4(const std::function<std::array<double, N>(const std::array<double, N>&)>& f,
                                       std::array<double, N> x, double tEnd, double sampleStep, int substeps) {
  std::vector<std::array<double, N>> samples{x};
  const auto n = static_cast<long>(std::llround(tEnd / sampleStep));
  const double h = sampleStep / substeps;  // [s]
  auto axpy = [](const std::array<double, N>& a, double s, const std::array<double, N>& b) {
    std::array<double, N> r{};
    for (size_t i = 0; i < N; ++i) r[i] = a[i] + s * b[i];
    return r;
  };
  for (long k = 0; k < n; ++k) {
    for (int j = 0; j < substeps; ++j) {
      const auto k1 = f(x);
      const auto k2 = f(axpy(x, h / 2, k1));
      const auto k3 = f(axpy(x, h / 2, k2));
      const auto k4 = f(axpy(x, h, k3));
      for (size_t i = 0; i < N; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    samples.push_back(x);
  }
  return samples;
}

}  // namespace ergon::mechanics3d_test
