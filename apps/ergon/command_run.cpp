// ergon run: simulate a model and write its CSV.

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "command_line.h"
#include "ergon/base/display.h"
#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "ergon/model/bgm_file.h"
#include "ergon/sim/paced_exchange.h"
#include "ergon/sim/visual_link.h"
#include "ergon/urdf/model_scene.h"

namespace ergon::cli {

namespace {

// Ctrl-C cancels the run; the samples computed so far are still written.
volatile std::sig_atomic_t interrupted = 0;
extern "C" void onInterrupt(int) {
  interrupted = 1;
}

// A private directory for the generated visual script, removed with everything in it when
// the run ends (the visualizer has read the script and its meshes by then).
class ScratchDirectory {
 public:
  ScratchDirectory() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/ergon-scene-XXXXXX";
    if (!mkdtemp(pattern.data()))
      throw InputError(pattern + ": cannot make a directory for the visual script");
    path_ = pattern;
  }
  ~ScratchDirectory() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// --visual: every ipc block of the top component that names no script gets the one ergon
// visual-script writes from the model, in `scratch` (ergon-visual's mesh root then). False
// when every block names one; a model whose blocks mix both is refused (one mesh root).
bool addGeneratedScripts(model::Component& document, const std::string& file,
                         std::unique_ptr<ScratchDirectory>& scratch) {
  std::string named, unnamed;
  for (const auto& e : document.elements)
    if (e.kind == model::ElementKind::Ipc) (e.has("script") ? named : unnamed) = e.id;
  if (unnamed.empty()) return false;
  if (!named.empty())
    throw InputError(file + ": --visual: ipc block " + named + " names a script and " + unnamed +
                     " none; give each a script, or none to use the model's own");
  bool added = false;
  for (auto& e : document.elements) {
    if (e.kind != model::ElementKind::Ipc) continue;
    if (!scratch) scratch = std::make_unique<ScratchDirectory>();
    const urdf::VisualScript script = urdf::modelVisualScript(document, file);
    for (const auto& w : script.warnings)
      std::cerr << "ergon: warning: " << w << "\n";
    const std::string target = scratch->path() + "/" + e.id + ".visual";
    urdf::writeVisualScript(script, target);
    e.properties["script"] = target;
    added = true;
  }
  return added;
}

}  // namespace

int runCommand(const CommandLine& cl, const char* argv0) {
  // This program only runs the model: unless every variable is written, the build frees what
  // only listings need before it compiles (--all needs it). With --visual, an ipc block that
  // names no script gets the model's own (ergon visual-script).
  std::unique_ptr<ScratchDirectory> scratch;  // the generated scripts, when there are any
  dae::BuiltModel model = [&] {
    if (cl.visual) {
      model::Component document = model::loadComponentFile(cl.model);
      if (addGeneratedScripts(document, cl.model, scratch))
        return buildFromCommandLine(cl, std::move(document), /*keepForListings=*/cl.all);
    }
    return buildFromCommandLine(cl, /*keepForListings=*/cl.all);
  }();

  sim::RunRequest request = runRequest(cl, model);

  // --visual: ergon-visual is the peer of every ipc block that names a script (its own or the
  // generated one).
  // --visualizer names another program that speaks docs/protocol.md. The exchanges are paced
  // (--speed; by default real time when a window is shown, else as fast as possible).
  if (cl.visual) {
    sim::VisualLaunch launch;
    launch.program = cl.visualizer.empty() ? sim::visualProgramBeside(argv0) : cl.visualizer;
    launch.offscreen = cl.offscreen;
    if (scratch) launch.meshRoot = scratch->path();
    if (!cl.snapshot.empty())
      launch.arguments = {"--snapshot", cl.snapshot, "--snapshot-at", cl.snapshotAt};
    if (cl.trail) launch.arguments.push_back("--trail");
    // The power view: the names of the efforts (and rates) among the block's inputs.
    sim::addPowerViewArguments({cl.visualPower, cl.visualPowerRates, cl.visualPowerRange}, launch);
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
    if (s.stateSelections > 0)
      std::cerr << "; " << s.stateSelections << " state selection switch"
                << (s.stateSelections == 1 ? "" : "es");
    std::cerr << "\n";
  }
  return 0;
}

}  // namespace ergon::cli
