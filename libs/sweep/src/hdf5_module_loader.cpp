// Loading the HDF5 module (hdf5_module.h) on first use, and the public functions of
// hdf5_sweep_file.h forwarded to it.

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <system_error>

#include "ergon/base/error.h"
#include "ergon/sweep/hdf5_sweep_file.h"
#include "hdf5_module.h"

namespace ergon::sweep {

namespace {

// The module's path: <program dir>/../lib/FILE, else <program dir>/FILE.
std::filesystem::path modulePath() {
  std::error_code ec;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return kHdf5ModuleFile;
  const std::filesystem::path dir = program.parent_path();
  const std::filesystem::path inLib = dir.parent_path() / "lib" / kHdf5ModuleFile;
  if (std::filesystem::exists(inLib, ec)) return inLib;
  return dir / kHdf5ModuleFile;
}

// Loads the module and asks it for its functions; it stays loaded for the program's life.
const Hdf5Module* load() {
  const std::filesystem::path path = modulePath();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw Error("cannot load the HDF5 module " + path.string() + ": " +
                (why ? why : "unknown reason"));
  }
  using Entry = const Hdf5Module* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, kHdf5ModuleEntry));
  if (!entry) throw Error("the HDF5 module " + path.string() + " has no " + kHdf5ModuleEntry);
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
