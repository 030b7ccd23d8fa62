// Benchmark: the RRP robot's 20 s run. Times the whole run as `ergon run` does it (load,
// build, solve, write CSV) and the solve alone, with the solver statistics; best of R repeats.
// Usage: robot_benchmark [MODEL.bgm] [--repeat R]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "ergon/dae/model_build.h"
#include "rnea.h"
#include "ergon/sim/simulation.h"

using Clock = std::chrono::steady_clock;

static double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

int main(int argc, char** argv) {
  std::string model = ERGON_MODELS_DIR "/robot-rrp/robot.bgm";
  int repeat = 5;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = std::atoi(argv[++i]);
    else model = a;
  }
  double bestWhole = 1e30, bestBuild = 1e30, bestSolve = 1e30;
  ergon::sim::SimulationResult last;
  size_t unknowns = 0;
  for (int r = 0; r < repeat; ++r) {
    // The whole run: load and build, solve, write the CSV.
    auto t0 = Clock::now();
    ergon::dae::BuiltModel built = ergon::dae::buildModel(model);
    auto t1 = Clock::now();
    last = ergon::sim::simulate(built, ergon::sim::defaultRequest(built));
    auto t2 = Clock::now();
    ergon::sim::writeCsv(last.table, "/tmp/ergon-robot-benchmark.csv");
    auto t3 = Clock::now();
    if (last.run.status != ergon::solver::RunStatus::Finished) {
      std::fprintf(stderr, "run failed: %s\n", last.run.message.c_str());
      return 1;
    }
    unknowns = built.solvedSystem.unknowns.size();
    bestWhole = std::min(bestWhole, seconds(t0, t3));
    bestBuild = std::min(bestBuild, seconds(t0, t1));
    bestSolve = std::min(bestSolve, seconds(t1, t2));
  }
  // The same 2001 effort samples by recursive Newton-Euler (tests/robot/rnea.h), best of 20.
  double bestRnea = 1e30;
  double checksum = 0.0;
  for (int r = 0; r < 20; ++r) {
    auto t0 = Clock::now();
    for (int k = 0; k <= 2000; ++k) checksum += ergon::robot_test::referenceEfforts(0.01 * k).sum();
    bestRnea = std::min(bestRnea, seconds(t0, Clock::now()));
  }

  const auto& s = last.run.statistics;
  std::printf("| whole run [ms] | build [ms] | solve [ms] | samples | unknowns | steps | residual evals | "
              "Jacobian evals | error-test fails | convergence fails | linear solver |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::printf("| %.1f | %.1f | %.1f | %zu | %zu | %ld | %ld | %ld | %ld | %ld | %s |\n", bestWhole * 1e3,
              bestBuild * 1e3, bestSolve * 1e3, last.table.rows.size(), unknowns, s.steps,
              s.residualEvaluations, s.jacobianEvaluations, s.errorTestFailures, s.convergenceFailures,
              s.linearSolver.c_str());
  std::printf("\nRNEA loop, 2001 samples: %.3f ms (checksum %.6g); solve / RNEA = %.0f\n", bestRnea * 1e3,
              checksum, bestSolve / bestRnea);
  return 0;
}
