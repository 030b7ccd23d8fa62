// ergon sweep: many runs of one model over parameter values, on threads.

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include "command_line.h"
#include "ergon/base/error.h"
#include "ergon/sweep/hdf5_sweep_file.h"
#include "ergon/sweep/sweep_directory.h"

namespace ergon::cli {

namespace {

// Refuses to run when the environment says this process is one of several MPI ranks
// (mpirun -n R ergon sweep ...): every rank would run the whole sweep into the same directory.
// Open MPI sets OMPI_COMM_WORLD_SIZE, MPICH's Hydra and Slurm's PMI set PMI_SIZE.
void refuseUnderMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* value = std::getenv(name);
    if (value == nullptr) continue;
    char* end = nullptr;
    const long ranks = std::strtol(value, &end, 10);
    if (end == value || *end != '\0' || ranks <= 1) continue;
    throw InputError("ergon sweep: this process is one of " + std::to_string(ranks) +
                     " MPI ranks (" + name + "=" + value +
                     "), and each would run the whole sweep into the same directory; run "
                     "'mpirun -n R ergon-sweep-mpi MODEL.bgm --out DIR ...' instead, which "
                     "spreads the runs over the ranks (docs/sweeps.md, \"MPI: ergon-sweep-mpi\")");
  }
}

}  // namespace

sweep::SweepSetup sweepSetup(const CommandLine& cl) {
  sweep::SweepSetup setup;
  setup.modelFile = cl.model;
  setup.overrides = cl.overrides;
  setup.arrayOverrides = cl.arrayOverrides;
  if (!cl.vary.empty()) {
    std::vector<sweep::Variation> variations;
    for (const auto& v : cl.vary)
      variations.push_back(sweep::parseVariation(v));
    setup.plan = sweep::gridPlan(variations);
  } else {
    std::vector<sweep::Sampling> samplings;
    for (const auto& s : cl.sample)
      samplings.push_back(sweep::parseSampling(s));
    setup.plan = sweep::samplePlan(samplings, cl.runs.value_or(0), cl.seed.value_or(1));
  }
  setup.keepForListings = cl.all;  // as ergon run builds
  setup.request = [cl](const dae::BuiltModel& model) { return runRequest(cl, model); };
  return setup;
}

std::unique_ptr<sweep::SweepOutput> sweepOutput(const CommandLine& cl, const sweep::Sweep& sweep) {
  if (cl.hdf5) return sweep::openHdf5SweepFile(cl.out, sweep);
  return std::make_unique<sweep::SweepDirectory>(cl.out);
}

std::function<void(const sweep::SweepProgress&)> sweepProgressLine(const CommandLine& cl) {
  if (cl.quiet || !isatty(STDERR_FILENO)) return {};
  return [](const sweep::SweepProgress& p) {
    std::fprintf(stderr, "\rergon sweep: %-60s", sweep::progressText(p).c_str());
    if (p.done == p.total) std::fprintf(stderr, "\r%80s\r", "");
  };
}

int sweepEnd(const CommandLine& cl, const sweep::Sweep& sweep, const sweep::SweepOutput& out,
             const std::vector<std::string>& rows, const std::string& detail) {
  const int failed = sweep::failedCount(sweep, rows);
  if (!cl.quiet) {
    std::cerr << "ergon sweep: " << sweep.runCount() << " runs, " << failed << " failed" << detail
              << "; " << out.resultFile() << "\n";
    // Which runs one build served (docs/sweeps.md, "One build for many runs").
    if (!sweep.buildNote().empty()) std::cerr << "ergon sweep: " << sweep.buildNote() << "\n";
  }
  return failed ? 1 : 0;
}

int sweepCommand(const CommandLine& cl) {
  refuseUnderMpi();
  // The set-up on one thread while the other jobs start on runs of their own (docs/sweeps.md,
  // "The first runs").
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const sweep::ThreadSweep s = sweep::sweepOnThreads(
      sweepSetup(cl), cl.jobs.value_or(cores), cl.resume,
      [&](const sweep::Sweep& sweep) { return sweepOutput(cl, sweep); }, sweepProgressLine(cl));
  return sweepEnd(cl, *s.sweep, *s.out, s.rows, "");
}

}  // namespace ergon::cli
