#pragma once
// Where a sweep's results go: a directory of CSV files (SweepDirectory) or one HDF5 file
// (Hdf5SweepFile). The runs on threads and rank 0 under MPI write through this.

#include <optional>
#include <string>
#include <vector>

#include "ergon/sweep/sweep.h"

namespace ergon::sweep {

class SweepOutput {
 public:
  virtual ~SweepOutput() = default;

  /// The file that holds the results when the sweep is done, for messages.
  virtual std::string resultFile() const = 0;
  /// The summary line of a run already complete (for --resume), when it is there. Throws
  /// InputError when that line is of other values.
  virtual std::optional<std::string> completedRow(const Sweep& sweep, int index) const = 0;
  /// Writes a run's results as it ends (`row`: its summary line). Safe from several threads.
  virtual void write(const RunRecord& record, const std::string& row) const = 0;
  /// Writes the summary (the lines in run order) once every run is written.
  virtual void finish(const Sweep& sweep, const std::vector<std::string>& rows) const = 0;
};

}  // namespace ergon::sweep
