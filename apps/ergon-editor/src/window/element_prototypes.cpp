#include "window/element_prototypes.h"

#include <QDir>
#include <QDirIterator>
#include <QFileInfo>
#include <set>

namespace ergon::editor {

using model::ElementKind;

model::Element elementPrototype(ElementKind kind) {
  // Kind, then the properties a valid element of that kind needs.
  model::Element element;
  element.kind = kind;
  auto& p = element.properties;
  switch (kind) {
    case ElementKind::Se:
      p["e"] = 1.0;
      break;
    case ElementKind::Sf:
      p["f"] = 1.0;
      break;
    case ElementKind::C:
      p["C"] = 1.0;
      break;
    case ElementKind::I:
      p["I"] = 1.0;
      break;
    case ElementKind::R:
      p["R"] = 1.0;
      break;
    case ElementKind::TF:
    case ElementKind::MTF:
      p["m"] = 1.0;
      break;
    case ElementKind::GY:
    case ElementKind::MGY:
      p["r"] = 1.0;
      break;
    case ElementKind::Gain:
      p["k"] = 1.0;
      break;
    case ElementKind::Sum:
      p["signs"] = "++";
      break;
    case ElementKind::Integrator:
      p["x0"] = 0.0;
      break;
    case ElementKind::Expression:
      p["expr"] = "u";
      element.inputs = {"u"};
      break;
    case ElementKind::Ipc:
      // One input and one return, to be renamed; no script: any peer.
      p["returns"] = nlohmann::ordered_json::array({"y"});
      element.inputs = {"u"};
      break;
    case ElementKind::Table:
      p["data"] = nlohmann::ordered_json::array(
          {nlohmann::ordered_json::array({0.0, 0.0}), nlohmann::ordered_json::array({1.0, 1.0})});
      break;
    default:
      break;
  }
  return element;
}

std::vector<ElementKind> powerKinds() {
  return {ElementKind::Se,          ElementKind::Sf,
          ElementKind::C,           ElementKind::I,
          ElementKind::R,           ElementKind::TF,
          ElementKind::GY,          ElementKind::MTF,
          ElementKind::MGY,         ElementKind::ZeroJunction,
          ElementKind::OneJunction, ElementKind::PowerPort};
}

std::vector<ElementKind> signalKinds() {
  return {ElementKind::SignalInput, ElementKind::SignalOutput, ElementKind::Expression,
          ElementKind::Gain,        ElementKind::Sum,          ElementKind::Integrator,
          ElementKind::Table,       ElementKind::Ipc};
}

QStringList libraryDirectories() {
  // The environment first, as the model library resolves "library:" references.
  const QString env = qEnvironmentVariable("ERGON_LIBRARY_PATH");
  QStringList dirs;
  for (const QString& d : env.split(':', Qt::SkipEmptyParts))
    if (QFileInfo(d).isDir()) dirs << QDir(d).absolutePath();
  if (dirs.isEmpty()) dirs << QString(ERGON_SOURCE_MODELS_DIR) + "/library";
  return dirs;
}

std::vector<LibraryComponent> libraryComponents(const QStringList& directories) {
  // Walk each directory for .bgm files, in a stable (sorted) order.
  std::vector<LibraryComponent> found;
  std::set<QString> refs;
  for (const QString& dirName : directories) {
    const QDir dir(dirName);
    QStringList files;
    QDirIterator it(dirName, {"*.bgm"}, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext())
      files << it.next();
    files.sort();
    for (const QString& file : files) {
      const QString relative = dir.relativeFilePath(file);
      const QString ref = "library:" + relative;
      if (!refs.insert(ref).second) continue;
      const QString group = QFileInfo(relative).path();
      found.push_back({ref, QFileInfo(file).absoluteFilePath(), group == "." ? QString() : group});
    }
  }
  return found;
}

}  // namespace ergon::editor
