#pragma once
// The files of a sweep: DIR/summary.csv, and per run DIR/runs/run-NNNNNN.csv (its CSV) and
// DIR/runs/run-NNNNNN.row (its summary line, written last: a run is complete when it is there).

#include <optional>
#include <string>

#include "ergon/sweep/sweep_output.h"

namespace ergon::sweep {

class SweepDirectory : public SweepOutput {
 public:
  /// Creates DIR and DIR/runs when missing; throws InputError naming DIR when it cannot, or
  /// when it cannot write there.
  explicit SweepDirectory(std::string dir);

  const std::string& path() const { return dir_; }
  /// DIR/runs/run-NNNNNN.csv for run index `index` (its number is index + 1).
  std::string runFile(int index) const;
  /// DIR/runs/run-NNNNNN.row.
  std::string rowFile(int index) const;
  std::string summaryFile() const { return dir_ + "/summary.csv"; }
  std::string resultFile() const override { return summaryFile(); }

  /// The summary line of a run already complete (for --resume), when it is there. Throws
  /// InputError when that line is of other values: DIR holds another sweep.
  std::optional<std::string> completedRow(const Sweep& sweep, int index) const override;
  /// Writes a run's files, each atomically: its CSV (when it has one), then its summary line.
  void write(const RunRecord& record, const std::string& row) const override;
  /// Writes summary.csv atomically.
  void finish(const Sweep& sweep, const std::vector<std::string>& rows) const override;

 private:
  std::string dir_;
};

}  // namespace ergon::sweep
