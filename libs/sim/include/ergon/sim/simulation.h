#pragma once
// Running a built model: solver settings from the model and the caller, samples collected
// into a table of named columns, kept even when the run fails.

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ergon/dae/model_build.h"
#include "ergon/sim/exchange.h"
#include "ergon/solver/ida_solver.h"

namespace ergon::sim {

/// Results of a run: one row per sample, first column t.
struct ResultTable {
  std::vector<std::string> columns;  ///< "t", then the chosen names
  std::vector<std::vector<double>> rows;
};

/// Where the rows of a run go as they are made: `columns` once, before the first row, then
/// `row` for each sample (t first, then the columns' values; NaN where a value is missing).
struct RowStream {
  std::function<void(const std::vector<std::string>& columns)> columns;
  std::function<void(const std::vector<double>& row)> row;
  explicit operator bool() const { return static_cast<bool>(row); }
};

struct RunRequest {
  solver::SolverOptions solver;  ///< filled from the model by defaultRequest()
  bool allVariables = false;     ///< every variable, not only the declared outputs
  /// Choose the states again during the run where the start's choice becomes ill-conditioned
  /// (dynamic state selection, the default; false from the model's "states": "static" by
  /// defaultRequest()).
  bool dynamicStates = true;
  /// The declared outputs and then every variable (by hierarchical name): what the editor's
  /// plots choose from. Ignored with allVariables.
  bool outputsAndVariables = false;
  /// Peers of the model's IPC blocks, by block path ("visual"). Outputs that use the returns
  /// of a block without a peer are left out of the table (with a note); with a peer that
  /// refuses or fails, they stay, empty (NaN) where it gave no answer.
  std::map<std::string, std::shared_ptr<Exchange>> exchanges;
  /// Rows as they are made (e.g. to a CSV file while the run goes on).
  RowStream stream;
  /// Whether the result's table keeps the rows too; false with a stream keeps only the
  /// columns, so that the run's memory does not grow with its samples.
  bool keepRows = true;
};

struct SimulationResult {
  ResultTable table;
  std::size_t rowCount = 0;  ///< rows made (kept in the table or not)
  double lastTime = 0.0;     ///< t of the last row [s] (tStart when there is none)
  solver::RunResult run;
  double solveSeconds = 0.0;  ///< wall time of the integration [s]
  /// Things the user should know that are not solver trouble: start values the model gave
  /// for states that its constraints determine, where the consistent value differs.
  std::vector<std::string> notes;
};

/// Solver options from the model's run settings.
RunRequest defaultRequest(const dae::BuiltModel& model);

/// Integrates and samples. Numerical failure is reported in result.run, never thrown.
SimulationResult simulate(const dae::BuiltModel& model, const RunRequest& request,
                          const solver::ProgressCallback& progress = {});

/// CSV text: header "t,<names>", one row per sample, each value in the shortest text that
/// reads back exactly; a value that could not be computed (NaN) is left empty.
std::string toCsv(const ResultTable& table);
/// The CSV header line of `columns` ("t,x,v\n"), appended to `out`.
void appendCsvHeader(std::string& out, const std::vector<std::string>& columns);
/// One CSV row of `row` (as toCsv writes it, with its newline), appended to `out`.
void appendCsvRow(std::string& out, const std::vector<double>& row);

/// Writes the CSV atomically.
void writeCsv(const ResultTable& table, const std::string& path);

}  // namespace ergon::sim
