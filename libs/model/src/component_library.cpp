#include "ergon/model/component_library.h"

#include <cstdlib>
#include <filesystem>

#include "ergon/base/error.h"
#include "ergon/model/bgm_file.h"

namespace fs = std::filesystem;

namespace ergon::model {

ComponentLibrary::ComponentLibrary(std::vector<std::string> libraryDirs)
    : libraryDirs_(std::move(libraryDirs)) {}

std::vector<std::string> ComponentLibrary::libraryDirsFor(const std::string& referringFile) const {
  if (!libraryDirs_.empty()) return libraryDirs_;
  std::vector<std::string> dirs;

  // ERGON_LIBRARY_PATH first: colon-separated directories.
  if (const char* env = std::getenv("ERGON_LIBRARY_PATH")) {
    std::string list = env;
    size_t start = 0;
    while (start <= list.size()) {
      size_t end = list.find(':', start);
      if (end == std::string::npos) end = list.size();
      if (end > start) dirs.push_back(list.substr(start, end - start));
      start = end + 1;
    }
  }

  // Then every models/library (or library) directory above the referring file.
  std::error_code ec;
  fs::path dir = fs::absolute(fs::path(referringFile), ec).parent_path();
  for (; !dir.empty(); dir = dir.parent_path()) {
    for (const char* candidate : {"library", "models/library"}) {
      fs::path p = dir / candidate;
      if (fs::is_directory(p, ec)) dirs.push_back(p.string());
    }
    if (dir == dir.root_path()) break;
  }
  return dirs;
}

ComponentLibrary::Resolved ComponentLibrary::resolve(const std::string& ref,
                                                     const Component& referring,
                                                     const std::string& referringFile) {
  // "#Name": a definition in the same file.
  if (!ref.empty() && ref[0] == '#') {
    auto it = referring.definitions.find(ref.substr(1));
    if (it == referring.definitions.end())
      throw InputError(referringFile + ": no definition \"" + ref.substr(1) + "\" in this file");
    return {it->second, referringFile};
  }

  // Find the file: "library:" searches the library directories, else relative to the file.
  fs::path file;
  std::error_code ec;
  const std::string libraryPrefix = "library:";
  if (ref.rfind(libraryPrefix, 0) == 0) {
    std::string rel = ref.substr(libraryPrefix.size());
    auto dirs = libraryDirsFor(referringFile);
    for (const auto& d : dirs) {
      fs::path candidate = fs::path(d) / rel;
      if (fs::is_regular_file(candidate, ec)) {
        file = candidate;
        break;
      }
    }
    if (file.empty()) {
      std::string searched;
      for (const auto& d : dirs) searched += (searched.empty() ? "" : ", ") + d;
      throw InputError("component \"" + ref + "\" not found in the library (searched: " +
                       (searched.empty() ? "no library directory found" : searched) + ")");
    }
  } else {
    file = fs::path(referringFile).parent_path() / ref;
    if (!fs::is_regular_file(file, ec))
      throw InputError("component file \"" + file.string() + "\" not found");
  }

  // Load once per canonical path.
  std::string key = fs::weakly_canonical(file, ec).string();
  auto cached = cache_.find(key);
  if (cached != cache_.end()) return {cached->second, key};
  auto component = std::make_shared<const Component>(loadComponentFile(file.string()));
  cache_[key] = component;
  return {component, key};
}

}  // namespace ergon::model
