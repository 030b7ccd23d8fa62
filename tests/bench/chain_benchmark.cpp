// Benchmark: build time (text to compiled DAE) and 10 s simulation time of a chain of N
// mass-spring-damper cells, N = 10, 100, 1000, 10000. Prints a Markdown table.
// Usage: chain_benchmark [N ...] [--repeat R] [--phases] [--build-only] [--plain-heap]
// --phases also prints the parse time and each build step's time of the last repeat;
// --build-only skips the simulation (for profiling the build); --plain-heap leaves the heap
// as glibc sets it up (like ergon and ergon-editor, the benchmark otherwise reserves a
// huge-page heap that the build populates ahead of use, see large_page_heap.h).
// The first repeat of each N is the build a fresh `ergon run` makes; later repeats reuse
// the memory the first one touched.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "chain_model.h"
#include "ergon/base/large_page_heap.h"
#include "ergon/dae/model_build.h"
#include "ergon/model/bgm_file.h"
#include "ergon/sim/simulation.h"

using Clock = std::chrono::steady_clock;

static double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

int main(int argc, char** argv) {
  std::vector<int> sizes;
  int repeat = 3;
  bool phases = false;
  bool buildOnly = false;
  bool plainHeap = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--phases") phases = true;
    else if (a == "--build-only") buildOnly = true;
    else if (a == "--plain-heap") plainHeap = true;
    else if (a == "--repeat" && i + 1 < argc) repeat = std::atoi(argv[++i]);
    else if (!a.empty() && a.find_first_not_of("0123456789") == std::string::npos) sizes.push_back(std::atoi(a.c_str()));
    else {
      std::fprintf(stderr, "usage: chain_benchmark [N ...] [--repeat R] [--phases] [--build-only] [--plain-heap]\n");
      return a == "--help" ? 0 : 2;
    }
  }
  if (sizes.empty()) sizes = {10, 100, 1000, 10000};
  if (repeat < 1) repeat = 1;
  for (int n : sizes)
    if (n < 1) {
      std::fprintf(stderr, "chain_benchmark: N must be at least 1\n");
      return 2;
    }
  if (!plainHeap) ergon::reserveLargePageHeap();

  std::printf("| N | unknowns (full) | unknowns (reduced) | first build [s] | best build [s] | "
              "simulate 10 s [s] | steps | Jacobian evals | linear solver |\n"
              "|---|---|---|---|---|---|---|---|---|\n");
  for (int n : sizes) {
    // The document as text, as if read from a file.
    std::string text = ergon::model::serializeComponent(ergon::bench::makeChainModel(n));
    double firstBuild = 0.0, bestBuild = 1e30, bestSolve = 1e30;
    ergon::sim::SimulationResult last;
    size_t full = 0, reduced = 0;
    for (int r = 0; r < repeat; ++r) {
      // Build: parse, flatten, reduce, analyse, compile.
      auto t0 = Clock::now();
      ergon::model::Component doc = ergon::model::parseComponent(text, "chain.bgm");
      auto parsed = Clock::now();
      ergon::dae::BuiltModel model = ergon::dae::buildModel(std::move(doc), "chain.bgm");
      auto t1 = Clock::now();
      if (phases && r == repeat - 1) {
        std::fprintf(stderr, "N = %d: parse %.3f s", n, seconds(t0, parsed));
        for (const auto& [name, s] : model.phaseSeconds) std::fprintf(stderr, ", %s %.3f s", name.c_str(), s);
        std::fprintf(stderr, "\n");
      }
      if (r == 0) firstBuild = seconds(t0, t1);
      bestBuild = std::min(bestBuild, seconds(t0, t1));
      full = model.flat.system.unknowns.size();
      reduced = model.solvedSystem.unknowns.size();
      if (buildOnly) continue;

      // Simulate 10 s with the model's settings.
      ergon::sim::RunRequest request = ergon::sim::defaultRequest(model);
      auto t2 = Clock::now();
      last = ergon::sim::simulate(model, request);
      auto t3 = Clock::now();
      bestSolve = std::min(bestSolve, seconds(t2, t3));
      if (last.run.status != ergon::solver::RunStatus::Finished) {
        std::fprintf(stderr, "N = %d: run failed: %s\n", n, last.run.message.c_str());
        return 1;
      }
    }
    const auto& s = last.run.statistics;
    if (buildOnly) bestSolve = 0.0;
    std::printf("| %d | %zu | %zu | %.4f | %.4f | %.4f | %ld | %ld | %s |\n", n, full, reduced, firstBuild,
                bestBuild, bestSolve, s.steps, s.jacobianEvaluations, s.linearSolver.c_str());
    std::fflush(stdout);
  }
  return 0;
}
