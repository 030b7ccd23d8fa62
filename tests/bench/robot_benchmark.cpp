// Benchmark (Google Benchmark): the RRP robot's 20 s run, against the recursive Newton-Euler
// loop of the tests (tests/robot/rnea.cpp) computing the same 2001 effort samples.
// Usage: robot_benchmark [MODEL.bgm] [--benchmark_* options]
// Benchmarks, run in this order:
//   RobotFirstWholeRun  one iteration: load and build, solve, write the CSV, as `ergon run`
//                       does it, the first in the process (the whole process, with its
//                       start-up, is `ergon run models/robot-rrp/robot.bgm -q -o FILE`);
//   RobotWholeRun       the same, repeated (counters: mean build, solve and CSV times [s]);
//   RobotBuild          load and build (counters: unknowns, per-phase times [s]);
//   RobotSolve          the solve alone, on a model built once (counters: solver statistics);
//   RobotRneaLoop       referenceEfforts() at the 2001 output times.
// Times are wall-clock. A failed run makes the exit status 1.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "bench_support.h"
#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"
#include "rnea.h"

namespace {

using Clock = std::chrono::steady_clock;

/// Where the whole run writes its CSV.
constexpr const char* kCsvFile = "/tmp/ergon-robot-benchmark.csv";

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// The solver's statistics of a run as counters; false (and the benchmark failed) if the run
/// did not finish.
bool solveCounters(benchmark::State& state, const ergon::dae::BuiltModel& model,
                   const ergon::sim::SimulationResult& result) {
  if (result.run.status != ergon::solver::RunStatus::Finished) {
    ergon::bench::fail(state, "run failed: " + result.run.message);
    return false;
  }
  state.counters["unknowns"] = static_cast<double>(model.solvedSystem.unknowns.size());
  ergon::bench::solverCounters(state, result);
  return true;
}

/// Load and build, solve, write the CSV; the three parts' mean times [s] as counters.
void robotWholeRun(benchmark::State& state, const std::string& file) {
  ergon::bench::guarded(state, [&] {
    double buildSeconds = 0.0, solveSeconds = 0.0, csvSeconds = 0.0;  // [s] over the iterations
    for (auto _ : state) {
      const auto t0 = Clock::now();
      const ergon::dae::BuiltModel built = ergon::dae::buildModel(file);
      const auto t1 = Clock::now();
      const ergon::sim::SimulationResult result =
          ergon::sim::simulate(built, ergon::sim::defaultRequest(built));
      const auto t2 = Clock::now();
      ergon::sim::writeCsv(result.table, kCsvFile);
      const auto t3 = Clock::now();
      buildSeconds += seconds(t0, t1);
      solveSeconds += seconds(t1, t2);
      csvSeconds += seconds(t2, t3);
      if (!solveCounters(state, built, result)) break;
    }
    using benchmark::Counter;
    state.counters["build_s"] = Counter(buildSeconds, Counter::kAvgIterations);
    state.counters["solve_s"] = Counter(solveSeconds, Counter::kAvgIterations);
    state.counters["csv_s"] = Counter(csvSeconds, Counter::kAvgIterations);
  });
}

/// Load and build; the structure and the phase times of the last build [s] as counters.
void robotBuild(benchmark::State& state, const std::string& file) {
  ergon::bench::guarded(state, [&] {
    for (auto _ : state) {
      const ergon::dae::BuiltModel built = ergon::dae::buildModel(file);
      state.PauseTiming();
      ergon::bench::buildCounters(state, built);
      state.ResumeTiming();
    }
  });
}

/// The solve alone, on a model built once.
void robotSolve(benchmark::State& state, const std::string& file) {
  ergon::bench::guarded(state, [&] {
    const ergon::dae::BuiltModel built = ergon::dae::buildModel(file);
    const ergon::sim::RunRequest request = ergon::sim::defaultRequest(built);
    for (auto _ : state) {
      const ergon::sim::SimulationResult result = ergon::sim::simulate(built, request);
      if (!solveCounters(state, built, result)) break;
    }
  });
}

/// Recursive Newton-Euler efforts at t = 0, 0.01, ..., 20 s.
void robotRneaLoop(benchmark::State& state) {
  for (auto _ : state) {
    double checksum = 0.0;
    for (int k = 0; k <= 2000; ++k)
      checksum += ergon::robot_test::referenceEfforts(0.01 * k).sum();
    benchmark::DoNotOptimize(checksum);
  }
  state.counters["samples"] = 2001;
}

void usage() {
  std::fprintf(stderr, "usage: robot_benchmark [MODEL.bgm] [--benchmark_* options]\n");
}

}  // namespace

int main(int argc, char** argv) {
  // Google Benchmark's options first (it removes them from argv), then the model file.
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help") usage();
  benchmark::Initialize(&argc, argv);
  std::string model = ERGON_MODELS_DIR "/robot-rrp/robot.bgm";
  if (argc > 2 || (argc == 2 && std::string(argv[1]).rfind("--", 0) == 0)) {
    usage();
    return 2;
  }
  if (argc == 2) model = argv[1];

  // In this order: the first whole run of the process, then the repeated ones.
  using benchmark::RegisterBenchmark;
  RegisterBenchmark("RobotFirstWholeRun", robotWholeRun, model)
      ->Iterations(1)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  RegisterBenchmark("RobotWholeRun", robotWholeRun, model)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  RegisterBenchmark("RobotBuild", robotBuild, model)->UseRealTime()->Unit(benchmark::kMillisecond);
  RegisterBenchmark("RobotSolve", robotSolve, model)->UseRealTime()->Unit(benchmark::kMillisecond);
  RegisterBenchmark("RobotRneaLoop", robotRneaLoop)->UseRealTime()->Unit(benchmark::kMicrosecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return ergon::bench::gFailed ? 1 : 0;
}
