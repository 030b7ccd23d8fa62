#pragma once
// A sweep directory read back (the editor's sweep view): summary.csv's columns and lines, the
// varied names, and where each run's CSV is.

#include <cstddef>
#include <string>
#include <vector>

namespace ergon::sweep {

/// The fields of a summary line of `fields` columns: the first fields - 1 at the commas, the
/// last (the message) the rest of the line, unquoted ("" inside quotes is one quote).
std::vector<std::string> splitSummaryLine(const std::string& line, std::size_t fields);

struct SweepSummary {
  std::string dir;
  std::vector<std::string> columns;            ///< summary.csv's header
  std::vector<std::string> varied;             ///< the names between run and status
  std::vector<std::vector<std::string>> rows;  ///< per run, its fields (columns.size() each)

  /// The number in row `row`, column `column` (NaN when empty or not a number).
  double number(std::size_t row, std::size_t column) const;
  /// The index of column `name`, or -1.
  int column(const std::string& name) const;
  /// DIR/runs/run-NNNNNN.csv of row `row` (by its run number).
  std::string runFile(std::size_t row) const;
  /// Whether row `row`'s run has a CSV (a run refused before it ran has none).
  bool hasRunFile(std::size_t row) const;
};

/// Reads DIR/summary.csv. Throws InputError naming the file (and the line) when it is missing
/// or not a sweep's summary (no run, status or message column, a line of other fields).
SweepSummary readSweepSummary(const std::string& dir);

}  // namespace ergon::sweep
