#pragma once
// A sweep's results in one HDF5 file, DIR/sweep.h5 (ergon sweep --hdf5): a dataset per run
// (/runs/run-NNNNNN, the run's CSV as numbers, its column names in the attribute "columns")
// and the summary as a table (/summary, a compound dataset with a field per summary column).
// The file is written as DIR/sweep.h5.partial and renamed when the sweep is done, so a
// sweep.h5 that is there is complete. Layout: docs/sweeps.md, "HDF5".
//
// The HDF5 library (and the ~30 libraries it pulls in: curl, Kerberos, TLS) is in the module
// libergon-sweep-hdf5.so beside the program's lib directory (hdf5_module.h), loaded the first
// time one of these functions is called, so that a process that writes no HDF5 file (every
// `ergon run`) does not load it: it cost each process 7 MB and 10 ms.

#include <memory>
#include <string>

#include "ergon/sim/simulation.h"
#include "ergon/sweep/sweep_output.h"
#include "ergon/sweep/sweep_summary.h"

namespace ergon::sweep {

/// The results of `sweep` into DIR/sweep.h5: creates DIR when missing and starts
/// DIR/sweep.h5.partial; throws InputError naming the file when it cannot. The output is not
/// resumable (completedRow gives none: ergon sweep refuses --resume with --hdf5); a sweep that
/// did not finish leaves no sweep.h5 (the partial file is removed when the output goes).
std::unique_ptr<SweepOutput> openHdf5SweepFile(const std::string& dir, const Sweep& sweep);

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
