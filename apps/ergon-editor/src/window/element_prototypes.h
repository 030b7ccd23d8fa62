#pragma once
// The elements the library dock offers: every element kind and signal block with default
// properties that make a valid element, and the component files found in the libraries.

#include <QString>
#include <QStringList>
#include <vector>

#include "ergon/model/document.h"

namespace ergon::editor {

/// A new element of `kind` with default properties ("C": 1.0, "signs": "++", ...).
model::Element elementPrototype(model::ElementKind kind);

/// Bond-graph kinds in the order the library lists them.
std::vector<model::ElementKind> powerKinds();
/// Signal-block kinds in the order the library lists them.
std::vector<model::ElementKind> signalKinds();

/// Library directories: ERGON_LIBRARY_PATH (colon-separated) when set, otherwise the
/// source tree's models/library.
QStringList libraryDirectories();

/// A component file found under a library directory.
struct LibraryComponent {
  QString ref;    ///< "library:mechanics1d/mass-spring-cell.bgm"
  QString file;   ///< absolute path
  QString group;  ///< sub-directory ("mechanics1d")
};
/// Every .bgm file under the library directories (first directory wins on equal refs).
std::vector<LibraryComponent> libraryComponents(const QStringList& directories);

}  // namespace ergon::editor
