#pragma once
// Resolving component references ("ref") to loaded documents.

#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "ergon/model/document.h"

namespace ergon::model {

/// Loads and caches the component files a model refers to.
/// A reference is one of:
///  - "#Name": a definition in the same file: of the referring component itself, else of the
///    component it is defined in, and so on out to the file's top component (the nearest
///    definition of that name wins), so that definitions of one file can use each other;
///  - "library:path/file.bgm": a file under a library directory (models/library);
///  - any other text: a path relative to the referring file's directory.
class ComponentLibrary {
 public:
  /// `libraryDirs` are searched in order for "library:" references; when empty, the
  /// environment variable ERGON_LIBRARY_PATH (colon-separated) and then the models/library
  /// directories found above the referring file are used.
  explicit ComponentLibrary(std::vector<std::string> libraryDirs = {});

  /// Resolves `ref` as seen from a component loaded from `referringFile` (whose own
  /// definitions are `referring`). Throws InputError naming the reference when it fails.
  struct Resolved {
    std::shared_ptr<const Component> component;
    std::string file;  ///< the file the component lives in
  };
  Resolved resolve(const std::string& ref, const Component& referring,
                   const std::string& referringFile);

  /// Makes `top` (not owned; it must outlive the library's use) known as the top component of
  /// `file`, so that "#Name" references from definitions inside it also find the definitions
  /// that enclose them. Files the library loads itself are known already.
  void addDocument(const std::string& file, const Component& top);

  /// Library directories used for "library:" references from `referringFile`.
  std::vector<std::string> libraryDirsFor(const std::string& referringFile) const;

 private:
  // The top component of `file` when it is known (a document or a loaded file), else nullptr.
  const Component* topOf(const std::string& file) const;
  // The component of `file` that holds `inner` among its definitions, nullptr for the top or
  // a component not in the file.
  const Component* enclosingOf(const std::string& file, const Component* inner);

  std::vector<std::string> libraryDirs_;
  std::map<std::string, std::shared_ptr<const Component>> cache_;  ///< by canonical path
  std::map<std::string, const Component*> documents_;              ///< by canonical path
  /// Per file top: each definition's enclosing component (the top's is nullptr).
  std::map<const Component*, std::unordered_map<const Component*, const Component*>> enclosing_;
};

}  // namespace ergon::model
