#include <dlfcn.h>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"
#include "render_module.h"

namespace ergon::visual {
namespace {

// Loads the module and asks it for its functions.
const RenderModule* load() {
  const std::string path = moduleBesideProgram(kRenderModuleFile);
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw Error("ergon-visual: cannot load the renderer " + path + ": " +
                (why ? why : "unknown reason"));
  }
  using Entry = const RenderModule* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, kRenderModuleEntry));
  if (!entry) throw Error("ergon-visual: the renderer " + path + " has no " + kRenderModuleEntry);
  return entry();  // the module stays loaded for the life of the program
}

}  // namespace

const RenderModule& renderModule() {
  static const RenderModule* module = load();
  return *module;
}

}  // namespace ergon::visual
