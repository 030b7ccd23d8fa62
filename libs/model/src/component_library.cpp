#include "ergon/model/component_library.h"

#include <cstdlib>
#include <filesystem>

#include "ergon/base/error.h"
#include "ergon/model/bgm_file.h"

namespace fs = std::filesystem;

namespace ergon::model {

namespace {

// The canonical form of a path, for keys.
std::string canonicalKey(const std::string& file) {
  std::error_code ec;
  return fs::weakly_canonical(fs::path(file), ec).string();
}

}  // namespace

ComponentLibrary::ComponentLibrary(std::vector<std::string> libraryDirs)
    : libraryDirs_(std::move(libraryDirs)) {}

void ComponentLibrary::addDocument(const std::string& file, const Component& top) {
  documents_[canonicalKey(file)] = &top;
}

const Component* ComponentLibrary::enclosingOf(const std::string& file, const Component* inner) {
  // The definitions' parents of the file, mapped once per file (an iterative walk down from
  // its top), so that each lookup follows parents instead of searching the file.
  const Component* top = topOf(file);
  if (!top) return nullptr;
  auto& parents = enclosing_[top];
  if (parents.empty()) {
    parents.emplace(top, nullptr);
    std::vector<const Component*> pending{top};
    while (!pending.empty()) {
      const Component* c = pending.back();
      pending.pop_back();
      for (const auto& [name, definition] : c->definitions)
        if (definition && parents.emplace(definition.get(), c).second)
          pending.push_back(definition.get());
    }
  }
  auto it = parents.find(inner);
  return it == parents.end() ? nullptr : it->second;
}

const Component* ComponentLibrary::topOf(const std::string& file) const {
  const std::string key = canonicalKey(file);
  auto document = documents_.find(key);
  if (document != documents_.end()) return document->second;
  auto loaded = cache_.find(key);
  return loaded == cache_.end() ? nullptr : loaded->second.get();
}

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
  // "#Name": a definition in the same file, the nearest enclosing one first.
  if (!ref.empty() && ref[0] == '#') {
    const std::string name = ref.substr(1);
    auto it = referring.definitions.find(name);
    if (it != referring.definitions.end()) return {it->second, referringFile};
    for (const Component* scope = enclosingOf(referringFile, &referring); scope;
         scope = enclosingOf(referringFile, scope)) {
      auto found = scope->definitions.find(name);
      if (found != scope->definitions.end()) return {found->second, referringFile};
    }
    throw InputError(referringFile + ": no definition \"" + name +
                     "\" in this file (a #Name sees the definitions of its component and of the "
                     "components it is defined in)");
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
      for (const auto& d : dirs)
        searched += (searched.empty() ? "" : ", ") + d;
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
