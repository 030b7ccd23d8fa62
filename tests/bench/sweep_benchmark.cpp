// Benchmark (Google Benchmark): the cost of one run of a sweep against one solve of the same
// model with the same values (issue 16's target: a sweep's run at most 1.1 x a solve).
// Usage: sweep_benchmark [MODEL.bgm NAME=A:B:N] [--benchmark_* options]
// Benchmarks, each cycling through the runs of the grid NAME=A:B:N:
//   Solve      the solve alone (sim::simulate with the run request, rows kept), on the runs'
//              models built beforehand, one per run;
//   SolveCsv   the same solve with its rows streamed into CSV text in memory, as a sweep's run
//              makes them (sim::appendCsvRow, rows not kept): what a run of a model compiled
//              once would cost at the least;
//   SweepRun   one run as `ergon sweep` makes it (sweep::Sweep::run: the run's model from the
//              sweep's one build, or a build of its own where that cannot serve it, the
//              solve, its CSV text and per-column statistics, in memory: no file is written);
//              on 2 threads it is two runs at once, as `--jobs 2`;
//   SweepRunAlone  the same with every run built on its own (SweepSetup::shareBuild false:
//              what a sweep's run cost before one build served them).
// Counters: cpu_ms, the thread CPU time of one run [ms], averaged over runs and threads
// (on a shared machine the steadier figure); times are wall-clock. Default: the robot with
// g = 9.7:9.9:24. A failed run makes the exit status 1.

#include <benchmark/benchmark.h>

#include <time.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench_support.h"
#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"
#include "ergon/sweep/sweep.h"

namespace {

/// The model and the grid the benchmarks sweep.
struct Subject {
  std::string model;
  std::string variation;
};

/// The calling thread's CPU time [s].
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// The sweep of `subject` with the run request of a plain run, built as `ergon run` builds
/// (keeping nothing for listings); `share`: one build serves the runs it can.
ergon::sweep::SweepSetup sweepSetup(const Subject& subject, bool share = true) {
  ergon::sweep::SweepSetup setup;
  setup.modelFile = subject.model;
  setup.plan = ergon::sweep::gridPlan({ergon::sweep::parseVariation(subject.variation)});
  setup.request = [](const ergon::dae::BuiltModel& m) { return ergon::sim::defaultRequest(m); };
  setup.keepForListings = false;
  setup.shareBuild = share;
  return setup;
}

/// The per-run CPU time [ms] as a counter averaged over every run of every thread.
void cpuCounter(benchmark::State& state, double cpuSeconds) {
  state.counters["cpu_ms"] =
      benchmark::Counter(1e3 * cpuSeconds, benchmark::Counter::kAvgIterations);
}

/// Each run's model, built as a sweep's run builds it.
std::vector<ergon::dae::BuiltModel> runModels(const Subject& subject) {
  const ergon::sweep::SweepSetup setup = sweepSetup(subject);
  std::vector<ergon::dae::BuiltModel> models;
  for (const auto& values : setup.plan.values) {
    ergon::dae::BuildOptions options;
    options.keepForListings = false;
    options.overrides[setup.plan.names[0]] = values[0];
    models.push_back(ergon::dae::buildModel(setup.modelFile, options));
  }
  return models;
}

/// The solve alone on each run's model built beforehand; with `csv`, its rows streamed into
/// CSV text instead of kept.
void solve(benchmark::State& state, const Subject& subject, bool csv) {
  ergon::bench::guarded(state, [&] {
    const std::vector<ergon::dae::BuiltModel> models = runModels(subject);
    double cpu = 0.0;
    size_t next = 0;
    std::string text;
    for (auto _ : state) {
      const ergon::dae::BuiltModel& model = models[next++ % models.size()];
      const double c0 = threadCpuSeconds();
      ergon::sim::RunRequest request = ergon::sim::defaultRequest(model);
      if (csv) {
        text.clear();
        request.stream.columns = [&](const std::vector<std::string>& columns) {
          ergon::sim::appendCsvHeader(text, columns);
        };
        request.stream.row = [&](const std::vector<double>& row) {
          ergon::sim::appendCsvRow(text, row);
        };
        request.keepRows = false;
      }
      const ergon::sim::SimulationResult result = ergon::sim::simulate(model, request);
      cpu += threadCpuSeconds() - c0;
      if (result.run.status != ergon::solver::RunStatus::Finished) {
        ergon::bench::fail(state, "run failed: " + result.run.message);
        break;
      }
    }
    cpuCounter(state, cpu);
  });
}

/// One run of the sweep as ergon sweep makes it; on several threads, runs at once.
void sweepRun(benchmark::State& state, const std::shared_ptr<const ergon::sweep::Sweep>& sweep) {
  double cpu = 0.0;
  int next = state.thread_index();
  for (auto _ : state) {
    const double c0 = threadCpuSeconds();
    const ergon::sweep::RunRecord record = sweep->run(next % sweep->runCount());
    cpu += threadCpuSeconds() - c0;
    next += state.threads();
    if (record.status != "ok") {
      ergon::bench::fail(state, "run " + std::to_string(record.index + 1) + " " + record.status +
                                    ": " + record.message);
      break;
    }
  }
  cpuCounter(state, cpu);
}

void usage() {
  std::fprintf(stderr, "usage: sweep_benchmark [MODEL.bgm NAME=A:B:N] [--benchmark_* options]\n");
}

}  // namespace

int main(int argc, char** argv) {
  // Google Benchmark's options first (it removes them from argv), then the model and grid.
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help") usage();
  benchmark::Initialize(&argc, argv);
  Subject subject{ERGON_MODELS_DIR "/robot-rrp/robot.bgm", "g=9.7:9.9:24"};
  if (argc == 3) {
    subject = {argv[1], argv[2]};
  } else if (argc != 1) {
    usage();
    return 2;
  }

  // The sweep is set up once (its constructor builds the model once to fix the columns), as
  // ergon sweep does before its runs.
  std::shared_ptr<const ergon::sweep::Sweep> sweep, alone;
  try {
    sweep = std::make_shared<const ergon::sweep::Sweep>(sweepSetup(subject));
    alone = std::make_shared<const ergon::sweep::Sweep>(sweepSetup(subject, false));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sweep_benchmark: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "sweep_benchmark: %s\n", sweep->buildNote().c_str());
  using benchmark::RegisterBenchmark;
  RegisterBenchmark("Solve", solve, subject, false)->UseRealTime()->Unit(benchmark::kMillisecond);
  RegisterBenchmark("SolveCsv", solve, subject, true)->UseRealTime()->Unit(benchmark::kMillisecond);
  RegisterBenchmark("SweepRun", sweepRun, sweep)->UseRealTime()->Unit(benchmark::kMillisecond);
  RegisterBenchmark("SweepRun", sweepRun, sweep)
      ->Threads(2)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  RegisterBenchmark("SweepRunAlone", sweepRun, alone)->UseRealTime()->Unit(benchmark::kMillisecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return ergon::bench::gFailed ? 1 : 0;
}
