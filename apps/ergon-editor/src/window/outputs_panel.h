#pragma once
// The outputs dock: the current document's declared outputs (name, expression, unit) in a
// table. Editing a cell, Add and Remove are each one edit:: command (editOutput, addOutput,
// removeOutput); a refused edit shows its message and the table goes back to the document.

#include <QWidget>

#include "ergon/edit/session.h"

class QTableWidget;

namespace ergon::editor {

class OutputsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit OutputsPanel(QWidget* parent = nullptr);

  /// Shows the outputs of `session`'s top component (null: none).
  void showDocument(edit::Session* session);
  /// Re-reads the outputs after a change of the document.
  void refresh();
  /// Adds an output "output1 = 0" (one command) and opens its expression for editing.
  bool addOutput();
  /// Removes output `row` (one command); false when there is none.
  bool removeOutput(int row);
  /// Sets cell (`row`, `column`: 0 name, 1 expression, 2 unit) to `text` as typing would: one
  /// command, or a message when refused. Returns whether the document took it.
  bool setCell(int row, int column, const QString& text);
  QTableWidget* table() const { return table_; }

 Q_SIGNALS:
  /// A refused edit, for the messages dock.
  void message(const QString& text);

 private:
  edit::Session* session_ = nullptr;
  QTableWidget* table_ = nullptr;
  bool filling_ = false;  ///< true while the table is written from the document
};

}  // namespace ergon::editor
