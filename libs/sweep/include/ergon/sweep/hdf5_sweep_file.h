#pragma once
// A sweep's results in one HDF5 file, DIR/sweep.h5 (ergon sweep --hdf5): a dataset per run
// (/runs/run-NNNNNN, the run's CSV as numbers, its column names in the attribute "columns")
// and the summary as a table (/summary, a compound dataset with a field per summary column).
// The file is written as DIR/sweep.h5.partial and renamed when the sweep is done, so a
// sweep.h5 that is there is complete. Layout: docs/sweeps.md, "HDF5".

#include <cstdint>
#include <mutex>
#include <string>

#include "ergon/sim/simulation.h"
#include "ergon/sweep/sweep_output.h"
#include "ergon/sweep/sweep_summary.h"

namespace ergon::sweep {

class Hdf5SweepFile : public SweepOutput {
 public:
  /// Creates DIR when missing and starts DIR/sweep.h5.partial; throws InputError naming the
  /// file when it cannot.
  Hdf5SweepFile(const std::string& dir, const Sweep& sweep);
  /// Closes the file; a sweep that did not finish leaves no sweep.h5 (the partial file is
  /// removed).
  ~Hdf5SweepFile() override;
  Hdf5SweepFile(const Hdf5SweepFile&) = delete;
  Hdf5SweepFile& operator=(const Hdf5SweepFile&) = delete;

  std::string resultFile() const override { return file_; }
  /// None: an HDF5 sweep is not resumed (ergon sweep refuses --resume with --hdf5).
  std::optional<std::string> completedRow(const Sweep& sweep, int index) const override;
  void write(const RunRecord& record, const std::string& row) const override;
  void finish(const Sweep& sweep, const std::vector<std::string>& rows) const override;

 private:
  std::string file_;     ///< DIR/sweep.h5
  std::string partial_;  ///< DIR/sweep.h5.partial, renamed to file_ by finish()
  mutable std::mutex lock_;
  mutable std::int64_t handle_ = -1;  ///< the open file (an hid_t), -1 once closed
  mutable bool finished_ = false;
};

/// The summary of `file` (a sweep.h5) with the fields as summary.csv writes them (numbers in
/// their shortest exact text, empty for NaN and for steps -1); `dir` and `hdf5` set. Throws
/// InputError naming the file when it cannot be read or holds no sweep.
SweepSummary readHdf5Summary(const std::string& dir, const std::string& file);
/// The samples of run number `run` (1-based) in `file`; InputError naming the file and the
/// run when it has no such dataset.
sim::ResultTable readHdf5Run(const std::string& file, int run);
/// Whether `file` holds a dataset for run number `run`.
bool hasHdf5Run(const std::string& file, int run);

}  // namespace ergon::sweep
