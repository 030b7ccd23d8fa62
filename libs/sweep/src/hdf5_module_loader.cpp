// Loading the HDF5 module (hdf5_module.h) on first use, and the public functions of
// hdf5_sweep_file.h forwarded to it.

#include <dlfcn.h>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "ergon/sweep/hdf5_sweep_file.h"
#include "hdf5_module.h"

namespace ergon::sweep {

namespace {

// Loads the module and asks it for its functions; it stays loaded for the program's life.
const Hdf5Module* load() {
  const std::string path = moduleBesideProgram(kHdf5ModuleFile);
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw Error("cannot load the HDF5 module " + path + ": " + (why ? why : "unknown reason"));
  }
  using Entry = const Hdf5Module* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, kHdf5ModuleEntry));
  if (!entry) throw Error("the HDF5 module " + path + " has no " + kHdf5ModuleEntry);
  return entry();
}

}  // namespace

const Hdf5Module& hdf5Module() {
  static const Hdf5Module* module = load();  // thread-safe once (magic static)
  return *module;
}

std::unique_ptr<SweepOutput> openHdf5SweepFile(const std::string& dir, const Sweep& sweep) {
  return hdf5Module().open(dir, sweep);
}

SweepSummary readHdf5Summary(const std::string& dir, const std::string& file) {
  return hdf5Module().readSummary(dir, file);
}

sim::ResultTable readHdf5Run(const std::string& file, int run) {
  return hdf5Module().readRun(file, run);
}

bool hasHdf5Run(const std::string& file, int run) {
  return hdf5Module().hasRun(file, run);
}

}  // namespace ergon::sweep
