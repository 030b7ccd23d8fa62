#pragma once
// One sweep: a model file, the values of its runs, and how each run is set up. A run is what
// `ergon run MODEL --set NAME=VALUE ...` does for its values, its CSV in memory.

#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"
#include "ergon/sweep/shared_build.h"
#include "ergon/sweep/sweep_plan.h"

namespace ergon::sweep {

/// The run request for a built model (solver settings and columns, as ergon run makes it).
using RequestMaker = std::function<sim::RunRequest(const dae::BuiltModel& model)>;

struct SweepSetup {
  std::string modelFile;
  std::map<std::string, double> overrides;                    ///< --set, the same in every run
  std::map<std::string, dae::ArrayParameter> arrayOverrides;  ///< vector and matrix --set
  SweepPlan plan;
  RequestMaker request;
  /// The runs' builds keep what listings need (dae::BuildOptions::keepForListings): as ergon
  /// run builds, true only when every variable is written.
  bool keepForListings = true;
  /// One build serves the runs whose values it can (SharedBuild; not with keepForListings,
  /// whose runs list every variable): false builds every run on its own.
  bool shareBuild = true;
  /// What differs between the shared build's model for a run and the model built on its own
  /// for the run's values ("" when nothing does): the verification of the shared build
  /// (modelDifference; a test may give another comparison).
  std::function<std::string(const dae::BuiltModel& served, const dae::BuiltModel& fresh)>
      difference = modelDifference;
};

/// What one run gave: its status, its statistics per column and its CSV.
struct RunRecord {
  int index = 0;        ///< 0-based; the run's number is index + 1
  std::string status;   ///< ok, failed, cancelled (the solver's), error (refused or not built)
  std::string message;  ///< why it failed ("" when ok)
  long steps = 0;       ///< solver steps
  std::size_t rows = 0;
  /// Per column after t: the last value, the smallest and the largest (NaN when none).
  std::vector<double> finals, mins, maxs;
  bool hasCsv = false;  ///< false when the run was refused before it ran (no file)
  std::string csv;      ///< byte for byte what ergon run writes for these values
  /// The run's own columns after t, which finals, mins and maxs are of (Sweep::adopt checks
  /// them against the sweep's).
  std::vector<std::string> columns;
};

/// A run's model built on its own (dae::buildModel), or the exception its build threw.
using FreshModel = std::shared_future<std::shared_ptr<const dae::BuiltModel>>;

/// Runs built on their own while the sweep is set up (sweepOnThreads: the jobs beyond the
/// first start on them while the first makes the shared build; docs/sweeps.md, "The first
/// runs"). They are made on their own builds whatever the shared build serves.
struct HeadStart {
  std::vector<int> runs;  ///< their indices
  /// Of those, the run farthest from the base values (-1: none), built listable, and its
  /// model: when the shared build serves that run, the verification compares with it instead
  /// of building the run once more.
  int probe = -1;
  FreshModel probeModel;
};

/// The run of `runs` farthest from `base` (the sum over the parameters of |value - base| /
/// |base|) among those `eligible` says; the first of equals, -1 when none is.
int farthestRun(const std::vector<std::vector<double>>& runs, const std::vector<double>& base,
                const std::function<bool(size_t)>& eligible);

/// Whether a sweep of `setup` tries one build for its runs (SharedBuild).
bool triesSharedBuild(const SweepSetup& setup);

/// Runs run `index` of `setup` on a model built on its own for its values, as ergon run --set
/// builds it (listable when `listable`; a listable build runs alike); its statistics are of
/// its own columns (Sweep::adopt checks them). With `model`, the build (or the exception it
/// threw) is handed there before the run starts. Never throws for the run's own trouble.
RunRecord runBuiltAlone(const SweepSetup& setup, int index, bool listable,
                        std::promise<std::shared_ptr<const dae::BuiltModel>>* model = nullptr);

/// A sweep ready to run: the model is built once with the common overrides (at the shared
/// build's base values when one build serves the runs) to check the varied names and to fix
/// the columns every run must have. The shared build's verification (a run built on its own
/// and compared) runs on a thread of its own beside the first runs; a served run waits for it
/// before it returns and is run again on its own build if the verification fails.
class Sweep {
 public:
  /// Throws InputError naming the model, or a varied name the model has no parameter for.
  /// The runs of `headStart` are being made on their own builds meanwhile (runBuiltAlone).
  explicit Sweep(SweepSetup setup, HeadStart headStart = {});

  int runCount() const { return static_cast<int>(setup_.plan.values.size()); }
  const SweepPlan& plan() const { return setup_.plan; }
  const std::string& modelFile() const { return setup_.modelFile; }
  /// The run's columns after t (the model's declared outputs, or every variable).
  const std::vector<std::string>& columns() const { return columns_; }

  /// Runs run `index`. Never throws for the run's own trouble (a value the model refuses, a
  /// failing solver, columns that differ from the others'): that is the record's status.
  /// Safe to call from several threads at once.
  RunRecord run(int index) const;
  /// A run made by runBuiltAlone as a run of this sweep: an error row when its columns are not
  /// the sweep's (a parameter that changes the structure).
  RunRecord adopt(RunRecord record) const;

  /// Whether run `index` is made from the sweep's one build (else it is built on its own).
  /// Waits for the verification.
  bool sharesBuild(int index) const;
  /// What the sweep's one build serves, and why the other runs are built on their own (a
  /// line for the user; "" when every run is built on its own because sharing is off).
  /// Waits for the verification.
  const std::string& buildNote() const;

  /// "run,<names>,status,steps,<column>_final,<column>_min,<column>_max,...,message\n".
  std::string summaryHeader() const;
  /// The summary line of a run (numbers in their shortest exact text, the message quoted).
  std::string summaryRow(const RunRecord& record) const;
  /// The start of run `index`'s summary line: its number and values ("3,0.5,2,").
  std::string rowPrefix(int index) const;

 private:
  void shareOneBuild(std::shared_ptr<SharedBuild> shared, const HeadStart& headStart);
  // The verification's outcome taken in, once: on a difference every run is built on its own.
  void settle() const;
  // Whether run `index` is to be made from the shared build, before the verification is in.
  bool servedBeforeVerification(int index) const;
  RunRecord runWith(int index, bool served) const;

  SweepSetup setup_;
  std::vector<std::string> columns_;
  /// null when every run is built on its own; set before any run and never changed
  std::shared_ptr<const SharedBuild> shared_;
  std::vector<char> served_;  ///< by run: made from shared_ (while shared_ is not null)
  mutable std::string buildNote_;
  /// The verification's outcome: why the shared build cannot serve ("" when it can).
  mutable std::future<std::string> verification_;
  mutable std::once_flag settled_;
  mutable bool verificationFailed_ = false;  ///< set by settle(): every run on its own build
};

}  // namespace ergon::sweep
