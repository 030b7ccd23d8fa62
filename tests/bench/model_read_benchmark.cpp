// Reading a .bgm model file: the text of the chain of N mass-spring-damper cells
// (tests/bench/chain_model.h, written by serializeComponent) parsed into a model::Component.
//   model_read_benchmark [--sizes=10,1000,10000] [Google Benchmark options]
//   model_read_benchmark --parse-only FILE.bgm   (loads FILE once with loadComponentFile, as
//                                                  `ergon` does, prints the counts and the
//                                                  load's wall-clock time [s] and exits: the
//                                                  first load in a process, and the process
//                                                  whose peak RSS `/usr/bin/time -v` measures)
// Benchmark ModelRead/N: parseComponent of the N-cell text held in memory (no file I/O).
// Counters: the text's size [bytes] and its throughput [bytes/s]. A failed parse makes the
// exit status 1.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "chain_model.h"
#include "ergon/model/bgm_file.h"

namespace {

using namespace ergon;

// Set when a parse failed: the program then exits with status 1.
bool gFailed = false;

// Times parseComponent on the N-cell chain's canonical text.
void modelRead(benchmark::State& state, int cells) {
  const std::string text = model::serializeComponent(bench::makeChainModel(cells));
  size_t elements = 0;
  for (auto _ : state) {
    try {
      model::Component c = model::parseComponent(text, "chain.bgm");
      elements = c.elements.size();
      benchmark::DoNotOptimize(c);
    } catch (const std::exception& e) {
      gFailed = true;
      state.SkipWithError(e.what());
      return;
    }
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(text.size()));
  state.counters["text_bytes"] = static_cast<double>(text.size());
  state.counters["elements"] = static_cast<double>(elements);
}

// "10,1000" -> {10, 1000}; empty for anything else.
std::vector<int> parseSizes(const std::string& list) {
  std::vector<int> sizes;
  std::istringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      size_t used = 0;
      const int n = std::stoi(item, &used);
      if (used != item.size() || n < 1) return {};
      sizes.push_back(n);
    } catch (const std::exception&) {
      return {};
    }
  }
  return sizes;
}

void usage() {
  std::fprintf(stderr,
               "usage: model_read_benchmark [--sizes=N,...] [benchmark options]\n"
               "       model_read_benchmark --parse-only FILE.bgm\n");
}

}  // namespace

int main(int argc, char** argv) {
  // Parse one file and stop: nothing else in the process (for its peak RSS).
  if (argc == 3 && std::string(argv[1]) == "--parse-only") {
    try {
      const auto start = std::chrono::steady_clock::now();
      const model::Component c = model::loadComponentFile(argv[2]);
      const std::chrono::duration<double> load = std::chrono::steady_clock::now() - start;
      std::printf("%zu elements, %zu bonds, %zu definitions; read and parsed in %.4f s\n",
                  c.elements.size(), c.bonds.size(), c.definitions.size(), load.count());
      return 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "model_read_benchmark: %s\n", e.what());
      return 1;
    }
  }

  // Google Benchmark's options first (it removes them from argv), then ours.
  benchmark::Initialize(&argc, argv);
  std::vector<int> sizes = {10, 1000, 10000};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--sizes=", 0) == 0 && !(sizes = parseSizes(a.substr(8))).empty()) continue;
    usage();
    return 2;
  }
  for (int n : sizes)
    benchmark::RegisterBenchmark(("ModelRead/" + std::to_string(n)).c_str(),
                                 [n](benchmark::State& state) { modelRead(state, n); })
        ->Unit(benchmark::kMillisecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return gFailed ? 1 : 0;
}
