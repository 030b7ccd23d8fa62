#pragma once
// The library dock: element kinds, signal blocks and the components found under the library
// directories, each component with its ports (bundles with their members) as child entries
// and in its tooltip. Items drag onto the canvas as elements (kElementMimeType); activating
// one asks for it as the placement tool's prototype.

#include <QTreeWidget>

#include "ergon/model/document.h"
#include "window/element_prototypes.h"

namespace ergon::editor {

class LibraryPanel : public QTreeWidget {
  Q_OBJECT
 public:
  explicit LibraryPanel(QWidget* parent = nullptr);

  /// Refills the list (element kinds and the library directories' components).
  void reload();
  /// The element an item stands for (the item's drag data); nullopt for group items.
  std::optional<model::Element> elementOf(const QTreeWidgetItem* item) const;
  /// The item whose text is `text` (tests).
  QTreeWidgetItem* findItem(const QString& text) const;

 Q_SIGNALS:
  /// Double-click or Enter on an item: place this element with the placement tool.
  void placeRequested(const ergon::model::Element& prototype);

 protected:
  QMimeData* mimeData(const QList<QTreeWidgetItem*> items) const override;
  QStringList mimeTypes() const override;

 private:
  /// Under a component's entry, its ports (and a bundle's members); its tooltip lists them.
  void addPorts(QTreeWidgetItem* item, const LibraryComponent& found);
};

}  // namespace ergon::editor
