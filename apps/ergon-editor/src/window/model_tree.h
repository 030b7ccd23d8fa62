#pragma once
// The model tree dock: the component hierarchy of the open model, each instance with its
// reference, nested instances below it. Double-click opens the component.

#include <QTreeWidget>

#include "ergon/edit/session.h"

namespace ergon::editor {

class ModelTree : public QTreeWidget {
  Q_OBJECT
 public:
  explicit ModelTree(QWidget* parent = nullptr);

  /// Shows the hierarchy of `session`'s document (null: nothing).
  void showDocument(const edit::Session* session, const QString& title);
  /// Refreshes from the same session after changes (only when the instances changed).
  void refresh();
  /// The item whose first column reads `text` (tests).
  QTreeWidgetItem* findItem(const QString& text) const;

 Q_SIGNALS:
  /// A definition of the shown document (`path` as edit::ComponentPath).
  void openDefinitionRequested(const QStringList& path);
  /// Another file's component (library and relative references).
  void openFileRequested(const QString& file);

 private:
  const edit::Session* session_ = nullptr;
  QString title_;
  std::string shown_;  ///< the hierarchy last shown (instances and references), as text
};

}  // namespace ergon::editor
