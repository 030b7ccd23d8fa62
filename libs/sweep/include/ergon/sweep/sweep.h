#pragma once
// One sweep: a model file, the values of its runs, and how each run is set up. A run is what
// `ergon run MODEL --set NAME=VALUE ...` does for its values, its CSV in memory.

#include <functional>
#include <map>
#include <memory>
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
};

/// A sweep ready to run: the model is built once with the common overrides to check the
/// varied names and to fix the columns every run must have.
class Sweep {
 public:
  /// Throws InputError naming the model, or a varied name the model has no parameter for.
  explicit Sweep(SweepSetup setup);

  int runCount() const { return static_cast<int>(setup_.plan.values.size()); }
  const SweepPlan& plan() const { return setup_.plan; }
  const std::string& modelFile() const { return setup_.modelFile; }
  /// The run's columns after t (the model's declared outputs, or every variable).
  const std::vector<std::string>& columns() const { return columns_; }

  /// Runs run `index`. Never throws for the run's own trouble (a value the model refuses, a
  /// failing solver, columns that differ from the others'): that is the record's status.
  /// Safe to call from several threads at once.
  RunRecord run(int index) const;

  /// Whether run `index` is made from the sweep's one build (else it is built on its own).
  bool sharesBuild(int index) const;
  /// What the sweep's one build serves, and why the other runs are built on their own (a
  /// line for the user; "" when every run is built on its own because sharing is off).
  const std::string& buildNote() const { return buildNote_; }

  /// "run,<names>,status,steps,<column>_final,<column>_min,<column>_max,...,message\n".
  std::string summaryHeader() const;
  /// The summary line of a run (numbers in their shortest exact text, the message quoted).
  std::string summaryRow(const RunRecord& record) const;
  /// The start of run `index`'s summary line: its number and values ("3,0.5,2,").
  std::string rowPrefix(int index) const;

 private:
  void shareOneBuild();

  SweepSetup setup_;
  std::vector<std::string> columns_;
  std::shared_ptr<const SharedBuild> shared_;  ///< null when every run is built on its own
  std::vector<char> served_;                   ///< by run: made from shared_
  std::string buildNote_;
};

}  // namespace ergon::sweep
