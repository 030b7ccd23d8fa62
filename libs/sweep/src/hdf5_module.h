#pragma once
// The HDF5 half of the sweep library: the module libergon-sweep-hdf5.so (hdf5_sweep_file.cpp,
// the only code that uses the HDF5 C API), loaded by hdf5_module_loader.cpp on first use.

#include <memory>
#include <string>

#include "ergon/sim/simulation.h"
#include "ergon/sweep/sweep_output.h"
#include "ergon/sweep/sweep_summary.h"

namespace ergon::sweep {

/// What the module provides (the functions of hdf5_sweep_file.h, same contracts).
struct Hdf5Module {
  std::unique_ptr<SweepOutput> (*open)(const std::string& dir, const Sweep& sweep);
  SweepSummary (*readSummary)(const std::string& dir, const std::string& file);
  sim::ResultTable (*readRun)(const std::string& file, int run);
  bool (*hasRun)(const std::string& file, int run);
};

/// The module's file name and the name of its entry point, `const Hdf5Module* entry()`.
inline constexpr const char* kHdf5ModuleFile = "libergon-sweep-hdf5.so";
inline constexpr const char* kHdf5ModuleEntry = "ergonSweepHdf5Module";

/// The loaded module (loaded on the first call); throws Error naming the file when it cannot.
const Hdf5Module& hdf5Module();

}  // namespace ergon::sweep
