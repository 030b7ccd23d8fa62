#include <dlfcn.h>

#include <filesystem>
#include <system_error>

#include "ergon/base/error.h"
#include "render_module.h"

namespace ergon::visual {
namespace {

// The module's path: <program dir>/../lib/FILE, else <program dir>/FILE.
std::filesystem::path modulePath() {
  std::error_code ec;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return kRenderModuleFile;
  const std::filesystem::path dir = program.parent_path();
  const std::filesystem::path inLib = dir.parent_path() / "lib" / kRenderModuleFile;
  if (std::filesystem::exists(inLib, ec)) return inLib;
  return dir / kRenderModuleFile;
}

// Loads the module and asks it for its functions.
const RenderModule* load() {
  const std::filesystem::path path = modulePath();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw Error("ergon-visual: cannot load the renderer " + path.string() + ": " + (why ? why : "unknown reason"));
  }
  using Entry = const RenderModule* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, kRenderModuleEntry));
  if (!entry)
    throw Error("ergon-visual: the renderer " + path.string() + " has no " + kRenderModuleEntry);
  return entry();  // the module stays loaded for the life of the program
}

}  // namespace

const RenderModule& renderModule() {
  static const RenderModule* module = load();
  return *module;
}

}  // namespace ergon::visual
