// Benchmark (Google Benchmark): build time (text to compiled DAE) and 10 s simulation time of
// a chain of N mass-spring-damper cells (chain_model.h), N = 10, 100, 1000, 10000 by default.
// Usage: chain_benchmark [--sizes=N,N,...] [--benchmark_* options]
//        chain_benchmark --write-model N FILE.bgm   (writes the chain's model file and exits)
// Benchmarks, run in this order:
//   ChainFirstBuild/N  one iteration: the first build of each N in the process (the first
//                      one listed is what a fresh `ergon run` does; for N = 10000 alone:
//                      --sizes=10000 --benchmark_filter=FirstBuild);
//   ChainBuild/N       parse the .bgm text, flatten, reduce, analyse, compile (repeated: these
//                      reuse the memory the first build touched);
//   ChainSimulate/N    IDA from 0 to 10 s with the model's settings, on a model built once.
// Counters: unknowns full and solved, parse and per-phase build times [s]
// (BuiltModel::phaseSeconds, last iteration), solver statistics. Times are wall-clock (the
// build uses a second thread). A failed run makes the exit status 1.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bench_support.h"
#include "chain_model.h"
#include "ergon/dae/model_build.h"
#include "ergon/model/bgm_file.h"
#include "ergon/sim/simulation.h"

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// Parse and build of the chain's text, timed per iteration; the model's destruction is not.
void chainBuild(benchmark::State& state, const std::string& text) {
  ergon::bench::guarded(state, [&] {
    std::optional<ergon::dae::BuiltModel> model;
    for (auto _ : state) {
      // Parse, then flatten, reduce, analyse, compile.
      const auto t0 = Clock::now();
      ergon::model::Component doc = ergon::model::parseComponent(text, "chain.bgm");
      const double parseSeconds = seconds(t0, Clock::now());  // [s]
      model.emplace(ergon::dae::buildModel(std::move(doc), "chain.bgm"));
      // Counters of this build (the last one's remain), then the model's teardown, untimed.
      state.PauseTiming();
      ergon::bench::buildCounters(state, *model);
      state.counters["parse_s"] = parseSeconds;
      model.reset();
      state.ResumeTiming();
    }
  });
}

/// Simulation of a model built once (not timed); the solver's statistics as counters.
void chainSimulate(benchmark::State& state, const std::string& text) {
  ergon::bench::guarded(state, [&] {
    const ergon::dae::BuiltModel model =
        ergon::dae::buildModel(ergon::model::parseComponent(text, "chain.bgm"), "chain.bgm");
    const ergon::sim::RunRequest request = ergon::sim::defaultRequest(model);
    ergon::sim::SimulationResult last;
    for (auto _ : state) {
      last = ergon::sim::simulate(model, request);
      if (last.run.status != ergon::solver::RunStatus::Finished) {
        ergon::bench::fail(state, "run failed: " + last.run.message);
        break;
      }
    }
    state.counters["unknowns_solved"] = static_cast<double>(model.solvedSystem.unknowns.size());
    ergon::bench::solverCounters(state, last);
  });
}

/// "10,100,1000" -> {10, 100, 1000}; empty on anything but positive integers.
std::vector<int> parseSizes(const std::string& list) {
  std::vector<int> sizes;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty() || item.find_first_not_of("0123456789") != std::string::npos ||
        std::atoi(item.c_str()) < 1)
      return {};
    sizes.push_back(std::atoi(item.c_str()));
  }
  return sizes;
}

void usage() {
  std::fprintf(stderr,
               "usage: chain_benchmark [--sizes=N,N,...] [--benchmark_* options]\n"
               "       chain_benchmark --write-model N FILE.bgm\n");
}

}  // namespace

int main(int argc, char** argv) {
  // Google Benchmark's options first (it removes them from argv), then ours.
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help") usage();
  benchmark::Initialize(&argc, argv);
  std::vector<int> sizes = {10, 100, 1000, 10000};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--sizes=", 0) == 0) {
      sizes = parseSizes(a.substr(8));
      if (sizes.empty()) {
        usage();
        return 2;
      }
    } else if (a == "--write-model" && i + 2 < argc) {
      // The chain's model file, for `ergon run` and `ergon check`.
      const std::vector<int> n = parseSizes(argv[i + 1]);
      if (n.size() != 1) {
        usage();
        return 2;
      }
      std::ofstream out(argv[i + 2], std::ios::binary);
      out << ergon::model::serializeComponent(ergon::bench::makeChainModel(n.front()));
      out.close();
      if (!out) {
        std::fprintf(stderr, "chain_benchmark: cannot write %s\n", argv[i + 2]);
        return 1;
      }
      return 0;
    } else {
      usage();
      return 2;
    }
  }

  // The documents as text, as if read from files.
  std::vector<std::pair<int, std::string>> texts;
  for (int n : sizes)
    texts.emplace_back(n, ergon::model::serializeComponent(ergon::bench::makeChainModel(n)));

  // First builds of each N, then repeated builds, then simulations (the texts outlive them).
  for (const auto& [n, text] : texts)
    benchmark::RegisterBenchmark(("ChainFirstBuild/" + std::to_string(n)).c_str(), chainBuild,
                                 std::cref(text))
        ->Iterations(1)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  for (const auto& [n, text] : texts)
    benchmark::RegisterBenchmark(("ChainBuild/" + std::to_string(n)).c_str(), chainBuild,
                                 std::cref(text))
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  for (const auto& [n, text] : texts)
    benchmark::RegisterBenchmark(("ChainSimulate/" + std::to_string(n)).c_str(), chainSimulate,
                                 std::cref(text))
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return ergon::bench::gFailed ? 1 : 0;
}
