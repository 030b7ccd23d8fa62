#pragma once
// Running a sweep's runs on threads, writing their files as they finish.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ergon/sweep/sweep.h"
#include "ergon/sweep/sweep_output.h"

namespace ergon::sweep {

/// Where a sweep stands, for a progress line.
struct SweepProgress {
  int done = 0;    ///< runs complete (skipped ones included)
  int failed = 0;  ///< of those, not ok
  int total = 0;
  double elapsed = 0.0;   ///< [s] since the sweep started
  double remaining = -1;  ///< [s] estimated from the runs made so far; -1 before the first
};

/// Counts runs and estimates the time left from the rate of the runs made in this process.
class ProgressCounter {
 public:
  ProgressCounter(int total, int skipped, int skippedFailed);
  /// Counts one more run; returns the new state.
  SweepProgress add(bool failed);
  SweepProgress state() const;

 private:
  SweepProgress progress_;
  int skipped_ = 0;
  double start_ = 0.0;
};

/// The progress line: "12/100 runs, 1 failed, about 34 s left".
std::string progressText(const SweepProgress& progress);

/// Whether a summary line is of a run that did not end ok (its status field).
bool rowFailed(const Sweep& sweep, int index, const std::string& row);

/// What is left to run: with --resume, the runs whose files are complete are read back.
struct SweepStart {
  std::vector<std::string> rows;  ///< by run index; the complete runs' lines, "" for the others
  std::vector<int> todo;          ///< the indices still to run, in order
  int skipped = 0, skippedFailed = 0;
};
/// The start of a sweep written to `out` (every run to do unless `resume`). Throws InputError
/// when `out` holds another sweep's runs.
SweepStart sweepStart(const Sweep& sweep, const SweepOutput& out, bool resume);

/// Runs every run of `sweep` on `jobs` threads (taken in order as threads come free), writing
/// each into `out` as it ends; with `resume`, runs whose files are complete are skipped.
/// Returns the summary lines in run order (written to the summary as well). `progress` is
/// called (under a lock) after each run.
std::vector<std::string> runOnThreads(const Sweep& sweep, const SweepOutput& out, int jobs,
                                      bool resume,
                                      const std::function<void(const SweepProgress&)>& progress);

/// A sweep set up and run on threads (what ergon sweep does).
struct ThreadSweep {
  std::unique_ptr<Sweep> sweep;
  std::unique_ptr<SweepOutput> out;
  std::vector<std::string> rows;  ///< the summary lines in run order
};

/// The runs a head start beside the set-up of a sweep of `setup` on `jobs` threads makes:
/// one for each job beyond the first (at most one run fewer than the sweep has): first the
/// run farthest from the base values, built listable when the sweep tries one build (the
/// verification's run when that build serves it), then the first runs in order. None with one
/// job. `probeModel` is left to the caller.
HeadStart headStartRuns(const SweepSetup& setup, int jobs);

/// Sets up the sweep of `setup` and runs it on `jobs` threads: while the first thread sets it
/// up (Sweep, then `open` for its output), the others start on the head start's runs, built on
/// their own (runBuiltAlone; docs/sweeps.md, "The first runs"); then every thread takes the
/// next runs in order as runOnThreads does. With `resume` (what is left to run is known only
/// once the output is read) there is no head start: the sweep is set up, then runOnThreads.
/// Throws what Sweep, `open` and runOnThreads throw.
ThreadSweep sweepOnThreads(SweepSetup setup, int jobs, bool resume,
                           const std::function<std::unique_ptr<SweepOutput>(const Sweep&)>& open,
                           const std::function<void(const SweepProgress&)>& progress);

/// How many of the lines (in run order) are of runs that did not end ok.
int failedCount(const Sweep& sweep, const std::vector<std::string>& rows);

/// summary.csv's text: the header, then the lines in order.
std::string summaryText(const Sweep& sweep, const std::vector<std::string>& rows);

}  // namespace ergon::sweep
