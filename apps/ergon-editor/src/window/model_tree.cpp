#include "window/model_tree.h"

#include <QFileInfo>

#include "canvas/instance_ports.h"
#include "ergon/model/bgm_file.h"
#include "ergon/model/component_library.h"
#include "window/component_target.h"

namespace ergon::editor {

namespace {

constexpr int kLocalRole = Qt::UserRole + 1;  // bool: a definition of the document
constexpr int kPathRole = Qt::UserRole + 2;   // QStringList: its path
constexpr int kFileRole = Qt::UserRole + 3;   // QString: otherwise, its file
constexpr int kMaxDepth = 12;                 // stops self-containing components

QStringList toStringList(const edit::ComponentPath& path) {
  QStringList list;
  for (const auto& p : path)
    list << QString::fromStdString(p);
  return list;
}

// Adds the instances of `component` under `parent`, recursing into what they refer to.
// Local paths stay meaningful while `local` (inside the shown document).
void addInstances(QTreeWidgetItem* parent, const model::Component& top,
                  const model::Component& component, const edit::ComponentPath& path, bool local,
                  const std::string& file, model::ComponentLibrary& library, int depth) {
  if (depth > kMaxDepth) return;
  for (const auto& element : component.elements) {
    if (element.kind != model::ElementKind::Component) continue;
    auto ref = element.properties.find("ref");
    const std::string refText = ref != element.properties.end() && ref->second.is_string()
                                    ? ref->second.get<std::string>()
                                    : std::string();
    auto* item = new QTreeWidgetItem(
        parent, {QString::fromStdString(element.id), QString::fromStdString(refText)});

    // Where the reference leads: a definition here, or another file.
    std::string error;
    auto target = resolveComponentTarget(top, path, refText, file, library, &error);
    if (!target) {
      item->setToolTip(0, QString::fromStdString(error));
      item->setForeground(1, QColor(176, 0, 0));
      continue;
    }
    if (target->local) {
      const model::Component* def = componentAtPath(top, target->path);
      item->setData(0, kLocalRole, local);
      item->setData(0, kPathRole, toStringList(target->path));
      item->setData(0, kFileRole, QString::fromStdString(file));
      if (def) addInstances(item, top, *def, target->path, local, file, library, depth + 1);
    } else {
      item->setData(0, kLocalRole, false);
      item->setData(0, kFileRole, QString::fromStdString(target->file));
      item->setToolTip(1, QString::fromStdString(target->file));
      try {
        auto resolved = library.resolve(refText, component, file);
        if (resolved.component)
          addInstances(item, *resolved.component, *resolved.component, {}, false, resolved.file,
                       library, depth + 1);
      } catch (const std::exception& e) {
        item->setToolTip(0, QString::fromStdString(e.what()));
      }
    }
  }
}

// Instances and their references of a component and its definitions, as text.
std::string hierarchyKey(const model::Component& c) {
  std::string key = c.name;
  for (const auto& e : c.elements) {
    if (e.kind != model::ElementKind::Component) continue;
    auto ref = e.properties.find("ref");
    key += "\x1f" + e.id + "=" + (ref != e.properties.end() ? ref->second.dump() : "");
  }
  for (const auto& [name, def] : c.definitions)
    key += "\x1e" + name + "{" + (def ? hierarchyKey(*def) : "") + "}";
  return key;
}

}  // namespace

ModelTree::ModelTree(QWidget* parent) : QTreeWidget(parent) {
  setColumnCount(2);
  setHeaderLabels({tr("Instance"), tr("Reference")});
  // Double-click: a definition of this document, or another file.
  connect(this, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item) {
    if (!item) return;
    if (item->data(0, kLocalRole).toBool())
      Q_EMIT openDefinitionRequested(item->data(0, kPathRole).toStringList());
    else if (!item->data(0, kFileRole).toString().isEmpty())
      Q_EMIT openFileRequested(item->data(0, kFileRole).toString());
  });
}

void ModelTree::showDocument(const edit::Session* session, const QString& title) {
  session_ = session;
  title_ = title;
  shown_.clear();
  refresh();
}

void ModelTree::refresh() {
  // The hierarchy as text: moves and property edits leave it alone, and the tree too.
  std::string key = title_.toStdString();
  if (session_) key += "\n" + hierarchyKey(session_->document());
  if (!shown_.empty() && key == shown_) return;
  shown_ = key;
  clear();
  if (!session_) return;
  // The top component, then its instances and their definitions.
  const model::Component& top = session_->document();
  auto* root = new QTreeWidgetItem(this, {title_, QString::fromStdString(top.name)});
  root->setData(0, kLocalRole, true);
  root->setData(0, kPathRole, QStringList());
  model::ComponentLibrary library(canvasLibraryDirs(session_->file()));
  addInstances(root, top, top, {}, true, session_->file(), library, 0);
  expandToDepth(2);
  resizeColumnToContents(0);
}

QTreeWidgetItem* ModelTree::findItem(const QString& text) const {
  const auto found = findItems(text, Qt::MatchExactly | Qt::MatchRecursive);
  return found.isEmpty() ? nullptr : found.front();
}

}  // namespace ergon::editor
