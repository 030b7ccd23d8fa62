#include "window/library_panel.h"

#include <QMimeData>
#include <QTreeWidgetItemIterator>

#include "canvas/connection_members.h"
#include "canvas/element_summary.h"
#include "ergon/base/error.h"
#include "ergon/model/bgm_file.h"
#include "ergon/model/bundle.h"
#include "ergon/model/element_kind.h"
#include "window/element_mime.h"
#include "window/element_prototypes.h"

namespace ergon::editor {

namespace {
constexpr int kElementRole = Qt::UserRole + 1;
}  // namespace

LibraryPanel::LibraryPanel(QWidget* parent) : QTreeWidget(parent) {
  // A one-column tree whose leaves drag out as elements.
  setHeaderHidden(true);
  setDragEnabled(true);
  setDragDropMode(QAbstractItemView::DragOnly);
  setSelectionMode(QAbstractItemView::SingleSelection);
  connect(this, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item) {
    if (auto element = elementOf(item)) Q_EMIT placeRequested(*element);
  });
  reload();
}

void LibraryPanel::reload() {
  clear();
  // A group of leaves, each carrying its element's JSON.
  auto group = [this](const QString& title) {
    auto* item = new QTreeWidgetItem(this, {title});
    item->setFlags(Qt::ItemIsEnabled);
    item->setExpanded(true);
    return item;
  };
  auto leaf = [](QTreeWidgetItem* parent, const QString& text, const model::Element& element,
                 const QString& tip) {
    auto* item = new QTreeWidgetItem(parent, {text});
    item->setData(0, kElementRole, elementToJson(element));
    item->setToolTip(0, tip);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled);
    return item;
  };

  // Bond-graph elements and signal blocks, by kind.
  auto* power = group(tr("Bond-graph elements"));
  for (auto kind : powerKinds()) {
    const QString name = QString::fromStdString(model::kindName(kind));
    leaf(power, name, elementPrototype(kind),
         tr("element %1 \u2014 %2").arg(name, kindSummary(kind)));
  }
  auto* blocks = group(tr("Signal blocks"));
  for (auto kind : signalKinds()) {
    const QString name = QString::fromStdString(model::kindName(kind));
    leaf(blocks, name, elementPrototype(kind),
         tr("block %1 \u2014 %2").arg(name, kindSummary(kind)));
  }

  // Components of the library directories, grouped by sub-directory.
  auto* components = group(tr("Components"));
  std::map<QString, QTreeWidgetItem*> groups;
  for (const auto& found : libraryComponents(libraryDirectories())) {
    QTreeWidgetItem* parentItem = components;
    if (!found.group.isEmpty()) {
      auto& g = groups[found.group];
      if (!g) {
        g = new QTreeWidgetItem(components, {found.group});
        g->setFlags(Qt::ItemIsEnabled);
        g->setExpanded(true);
      }
      parentItem = g;
    }
    model::Element instance = elementPrototype(model::ElementKind::Component);
    instance.properties["ref"] = found.ref.toStdString();
    QTreeWidgetItem* item = leaf(parentItem, found.ref.section('/', -1), instance, {});
    addPorts(item, found);
  }
  expandAll();
  // Components show their ports when opened (collapsed: the groups stay short).
  for (QTreeWidgetItemIterator it(components); *it; ++it)
    if (!(*it)->data(0, kElementRole).toByteArray().isEmpty()) (*it)->setExpanded(false);
}

void LibraryPanel::addPorts(QTreeWidgetItem* item, const LibraryComponent& found) {
  // The component's description and ports in the tooltip; a child entry per port, and under
  // a bundle one per member (neither drags: they are not elements).
  QString tip = found.ref + "\n" + found.file;
  model::Component component;
  try {
    component = model::loadComponentFile(found.file.toStdString());
  } catch (const Error& e) {
    item->setToolTip(0, tip + "\n" + QString::fromStdString(e.what()));
    return;
  }
  if (!component.description.empty()) tip += "\n" + QString::fromStdString(component.description);
  auto child = [](QTreeWidgetItem* parent, const QString& text, const QString& childTip) {
    auto* c = new QTreeWidgetItem(parent, {text});
    c->setFlags(Qt::ItemIsEnabled);
    c->setToolTip(0, childTip);
    return c;
  };
  for (const model::Element& e : component.elements) {
    QString what;
    switch (e.kind) {
      case model::ElementKind::PowerPort:
        what = e.dim > 1 ? tr("power port, %1-bond").arg(e.dim) : tr("power port");
        break;
      case model::ElementKind::SignalInput:
        what = tr("signal input");
        break;
      case model::ElementKind::SignalOutput:
        what = tr("signal output");
        break;
      case model::ElementKind::Bundle:
        what = bundleMembersText(e);
        break;
      default:
        continue;
    }
    const QString id = QString::fromStdString(e.id);
    tip += "\n  " + id + ": " + what;
    if (e.kind != model::ElementKind::Bundle) {
      child(item, id + " \u2014 " + what, what);
      continue;
    }
    const std::string type = model::bundleType(e);
    QTreeWidgetItem* bundle = child(
        item, id + " \u2014 " + QString::fromStdString(type.empty() ? "bundle" : type + " bundle"),
        what);
    try {
      for (const model::BundleMember& m : model::bundleMembers(e)) {
        const QString member = QString::fromStdString(m.name + ": " + model::memberText(m) +
                                                      (m.in ? ", in" : ", out"));
        child(bundle, member, member);
      }
    } catch (const Error&) {
      // Malformed members: the bundle's entry and the tooltip carry the message.
    }
  }
  item->setToolTip(0, tip);
}

std::optional<model::Element> LibraryPanel::elementOf(const QTreeWidgetItem* item) const {
  if (!item) return std::nullopt;
  const QByteArray json = item->data(0, kElementRole).toByteArray();
  if (json.isEmpty()) return std::nullopt;
  return elementFromJson(json);
}

QTreeWidgetItem* LibraryPanel::findItem(const QString& text) const {
  const auto found = findItems(text, Qt::MatchExactly | Qt::MatchRecursive);
  for (auto* item : found)
    if (!item->data(0, kElementRole).toByteArray().isEmpty()) return item;
  return nullptr;
}

QStringList LibraryPanel::mimeTypes() const {
  return {kElementMimeType};
}

QMimeData* LibraryPanel::mimeData(const QList<QTreeWidgetItem*> items) const {
  // The first dragged leaf's element.
  for (auto* item : items) {
    const QByteArray json = item->data(0, kElementRole).toByteArray();
    if (json.isEmpty()) continue;
    auto* mime = new QMimeData;
    mime->setData(kElementMimeType, json);
    mime->setText(item->text(0));
    return mime;
  }
  return nullptr;
}

}  // namespace ergon::editor
