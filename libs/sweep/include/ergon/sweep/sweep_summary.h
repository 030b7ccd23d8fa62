#pragma once
// A sweep directory read back (the editor's sweep view): summary.csv's columns and lines (or
// those of sweep.h5's /summary), the varied names, and each run's samples.

#include <cstddef>
#include <string>
#include <vector>

#include "ergon/sim/simulation.h"

namespace ergon::sweep {

/// The fields of a summary line of `fields` columns: the first fields - 1 at the commas, the
/// last (the message) the rest of the line, unquoted ("" inside quotes is one quote).
std::vector<std::string> splitSummaryLine(const std::string& line, std::size_t fields);

struct SweepSummary {
  std::string dir;
  std::string hdf5;  ///< DIR/sweep.h5 when read from it (ergon sweep --hdf5); "" for CSV files
  std::vector<std::string> columns;            ///< summary.csv's header
  std::vector<std::string> varied;             ///< the names between run and status
  std::vector<std::vector<std::string>> rows;  ///< per run, its fields (columns.size() each)

  /// The number in row `row`, column `column` (NaN when empty or not a number).
  double number(std::size_t row, std::size_t column) const;
  /// The index of column `name`, or -1.
  int column(const std::string& name) const;
  /// DIR/runs/run-NNNNNN.csv of row `row` (by its run number; CSV sweeps).
  std::string runFile(std::size_t row) const;
  /// Whether row `row`'s run has samples (a run refused before it ran has none).
  bool hasRun(std::size_t row) const;
  /// Row `row`'s samples, from its CSV file or its HDF5 dataset. Throws InputError naming the
  /// file when it cannot be read.
  sim::ResultTable runTable(std::size_t row) const;
};

/// Reads DIR/summary.csv, or DIR/sweep.h5 when there is no summary.csv. Throws InputError
/// naming the file (and the line) when neither is there or it is not a sweep's summary (no
/// run, status or message column, a line of other fields).
SweepSummary readSweepSummary(const std::string& dir);

}  // namespace ergon::sweep
