// ergon run: simulate a model and write its CSV.

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "command_line.h"
#include "ergon/base/display.h"
#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "ergon/sim/paced_exchange.h"
#include "ergon/sim/visual_link.h"

namespace ergon::cli {

namespace {

// Ctrl-C cancels the run; the samples computed so far are still written.
volatile std::sig_atomic_t interrupted = 0;
extern "C" void onInterrupt(int) {
  interrupted = 1;
}

}  // namespace

int runCommand(const CommandLine& cl, const char* argv0) {
  // This program only runs the model: unless every variable is written, the build frees what
  // only listings need before it compiles (--all needs it).
  dae::BuiltModel model = buildFromCommandLine(cl, /*keepForListings=*/cl.all);

  sim::RunRequest request = runRequest(cl, model);

  // --visual: ergon-visual is the peer of every ipc block that names a script.
  // --visualizer names another program that speaks docs/protocol.md. The exchanges are paced
  // (--speed; by default real time when a window is shown, else as fast as possible).
  if (cl.visual) {
    sim::VisualLaunch launch;
    launch.program = cl.visualizer.empty() ? sim::visualProgramBeside(argv0) : cl.visualizer;
    launch.offscreen = cl.offscreen;
    if (!cl.snapshot.empty())
      launch.arguments = {"--snapshot", cl.snapshot, "--snapshot-at", cl.snapshotAt};
    if (cl.trail) launch.arguments.push_back("--trail");
    if (sim::coupleVisualizer(model, launch, request) == 0)
      throw InputError(cl.model + ": --visual needs an ipc block with a \"script\" in the model");
    const bool window = !cl.offscreen && displayAvailable();
    const double speed = cl.speed ? *cl.speed : (window ? 1.0 : 0.0);
    for (auto& [path, exchange] : request.exchanges)
      exchange = sim::pacedExchange(exchange, speed);
  }

  // A progress line on stderr when it is a terminal.
  bool showProgress = !cl.quiet && isatty(STDERR_FILENO);
  int lastPercent = -1;
  std::signal(SIGINT, onInterrupt);
  auto progress = [&](double t, double tEnd) {
    if (interrupted) return false;
    if (showProgress && tEnd > request.solver.tStart) {
      int percent =
          static_cast<int>(100.0 * (t - request.solver.tStart) / (tEnd - request.solver.tStart));
      if (percent != lastPercent) {
        std::fprintf(stderr, "\rergon: t = %-10.4g %3d%%", t, percent);
        lastPercent = percent;
      }
    }
    return true;
  };

  // The rows go out as they are made, a megabyte at a time: to standard output, or into the
  // output file's temporary, which is put in place at the end, after a failure too (a run
  // keeps what it computed). Nothing of the samples stays in memory.
  std::unique_ptr<AtomicFileWriter> file;
  if (!cl.out.empty()) file = std::make_unique<AtomicFileWriter>(cl.out);
  std::string pending;
  auto flush = [&] {
    if (file)
      file->write(pending);
    else
      std::cout << pending;
    pending.clear();
  };
  constexpr std::size_t kFlushBytes = std::size_t{1} << 20;
  request.stream.columns = [&](const std::vector<std::string>& columns) {
    sim::appendCsvHeader(pending, columns);
  };
  request.stream.row = [&](const std::vector<double>& row) {
    sim::appendCsvRow(pending, row);
    if (pending.size() >= kFlushBytes) flush();
  };
  request.keepRows = false;

  sim::SimulationResult result = sim::simulate(model, request, progress);
  if (showProgress) std::fprintf(stderr, "\r%40s\r", "");
  flush();
  if (file) file->commit();
  for (const auto& w : result.run.warnings)
    std::cerr << "ergon: solver warning: " << w << "\n";
  if (!cl.quiet)
    for (const auto& n : result.notes)
      std::cerr << "ergon: note: " << n << "\n";
  if (result.run.status == solver::RunStatus::Cancelled) {
    std::cerr << "ergon: " << cl.model << ": run interrupted at t = " << result.lastTime << " ("
              << result.rowCount << " samples written)\n";
    return 130;
  }
  if (result.run.status == solver::RunStatus::Failed) {
    std::cerr << "ergon: " << cl.model << ": simulation failed: " << result.run.message << " ("
              << result.rowCount << " samples written)\n";
    return 1;
  }
  if (!cl.quiet) {
    const auto& s = result.run.statistics;
    std::cerr << "ergon: " << result.rowCount << " samples"
              << (cl.out.empty() ? "" : " written to " + cl.out) << "; " << s.steps << " steps, "
              << s.residualEvaluations << " residual and " << s.jacobianEvaluations
              << " Jacobian evaluations, " << s.errorTestFailures << " error-test and "
              << s.convergenceFailures << " convergence failures (" << s.linearSolver << ")";
    if (s.timeEvents + s.stateEvents > 0)
      std::cerr << "; " << s.timeEvents << " time and " << s.stateEvents << " state events";
    if (s.eventsWithinMinimumStep + s.chatteringConditions > 0)
      std::cerr << " (" << s.eventsWithinMinimumStep << " within the minimum step, "
                << s.chatteringConditions << " chattering)";
    if (s.consistentValueRetries > 0)
      std::cerr << "; " << s.consistentValueRetries << " IDACalcIC retries";
    std::cerr << "\n";
  }
  return 0;
}

}  // namespace ergon::cli
