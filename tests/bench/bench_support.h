#pragma once
// Helpers shared by the Google Benchmark programs: a build's phase times as counters, and
// failures that skip a benchmark and make the program's exit status 1.

#include <benchmark/benchmark.h>

#include <cctype>
#include <exception>
#include <string>

#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"

namespace ergon::bench {

/// Set when a benchmark failed (a run that did not finish, an exception): the program then
/// exits with status 1, so that its smoke test fails.
inline bool gFailed = false;

/// Skips the benchmark with `message` and marks the program failed.
inline void fail(benchmark::State& state, const std::string& message) {
  gFailed = true;
  state.SkipWithError(message.c_str());
}

/// Runs a benchmark's body; an exception (a model that does not load, say) fails it.
template <typename Body>
void guarded(benchmark::State& state, Body&& body) {
  try {
    body();
  } catch (const std::exception& e) {
    fail(state, e.what());
  }
}

/// A build phase's name as a counter name: "index reduction" -> "index_reduction_s".
inline std::string phaseCounterName(const std::string& phase) {
  std::string name;
  for (char c : phase) {
    if (std::isalnum(static_cast<unsigned char>(c)) != 0)
      name += c;
    else if (!name.empty() && name.back() != '_')
      name += '_';
  }
  if (!name.empty() && name.back() == '_') name.pop_back();
  return name + "_s";
}

/// The model's unknowns (full and solved) and each build phase's time [s]
/// (BuiltModel::phaseSeconds) as counters. The console prints small values with SI prefixes
/// (2.5m is 2.5 ms); --benchmark_format=json gives plain numbers.
inline void buildCounters(benchmark::State& state, const dae::BuiltModel& model) {
  state.counters["unknowns_full"] = static_cast<double>(model.flat.system.unknowns.size());
  state.counters["unknowns_solved"] = static_cast<double>(model.solvedSystem.unknowns.size());
  for (const auto& [phase, seconds] : model.phaseSeconds)
    state.counters[phaseCounterName(phase)] = seconds;
}

/// A run's solver statistics as counters (samples, steps, evaluations, failures) and its linear
/// solver as the label.
inline void solverCounters(benchmark::State& state, const sim::SimulationResult& result) {
  const auto& s = result.run.statistics;
  state.counters["samples"] = static_cast<double>(result.table.rows.size());
  state.counters["steps"] = static_cast<double>(s.steps);
  state.counters["residual_evals"] = static_cast<double>(s.residualEvaluations);
  state.counters["jacobian_evals"] = static_cast<double>(s.jacobianEvaluations);
  state.counters["error_test_fails"] = static_cast<double>(s.errorTestFailures);
  state.counters["convergence_fails"] = static_cast<double>(s.convergenceFailures);
  state.SetLabel(s.linearSolver);
}

}  // namespace ergon::bench
