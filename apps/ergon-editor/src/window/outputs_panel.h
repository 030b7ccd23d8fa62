#pragma once
// The outputs dock: the current document's declared outputs (name, expression, unit) in a
// table. Editing a cell, Add and Remove are each one edit:: command (editOutput, addOutput,
// removeOutput). A name or expression cell is checked as it is typed, as the properties
// dock checks its fields (window/field_issue.h): the editor turns red with the message in
// its tooltip and, below the table, the message with the text and a caret under the
// position. Refused text is never committed: the cell keeps it, red, until it is corrected
// or the document's value is typed again.

#include <QString>
#include <QWidget>
#include <map>
#include <string>
#include <utility>

#include "ergon/edit/session.h"

class QLabel;
class QLineEdit;
class QTableWidget;

namespace ergon::editor {

class OutputsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit OutputsPanel(QWidget* parent = nullptr);

  /// Shows the outputs of `session`'s top component (null: none).
  void showDocument(edit::Session* session);
  /// Re-reads the outputs after a change of the document (refused cells keep their text).
  void refresh();
  /// Adds an output "output1 = 0" (one command) and opens its expression for editing.
  bool addOutput();
  /// Removes output `row` (one command); false when there is none.
  bool removeOutput(int row);
  /// Sets cell (`row`, `column`: 0 name, 1 expression, 2 unit) to `text` as a finished edit
  /// would: checked first (refused text stays in its red cell, with a message), then one
  /// command. Returns whether the document took it.
  bool setCell(int row, int column, const QString& text);
  QTableWidget* table() const { return table_; }
  /// What is wrong with the text of cell (`row`, `column`) as shown ("" when it is valid).
  QString cellProblem(int row, int column) const;
  /// What is wrong with the text of the cell editor open now ("" when valid or none).
  QString typingProblem() const { return typing_; }
  /// What is wrong with `text` as cell `column` of output `row` ("" when it is valid).
  QString problemOf(int row, int column, const QString& text) const;
  /// A cell editor's text changed: checked and marked as it is typed (the delegate).
  void checkTyping(QLineEdit* editor, int row, int column);
  /// A cell editor closed: its typed problem is no longer shown.
  void editorClosed();

 Q_SIGNALS:
  /// A refused edit, for the messages dock.
  void message(const QString& text);

 private:
  /// Text refused in a cell, by its output's name and column, with why.
  struct Refused {
    QString text;
    QString problem;
  };
  /// Writes a refused cell's text and red mark (or a valid cell's plain look) into the table.
  void showRefused(int row, int column, const Refused* refused);
  /// The typed problem, else the first refused cell's, below the table.
  void showIssue();

  edit::Session* session_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* issue_ = nullptr;  ///< the message with a caret, below the table
  QString typing_;           ///< the problem of the editor open now
  std::map<std::pair<std::string, int>, Refused> refused_;
  bool filling_ = false;  ///< true while the table is written from the document
};

}  // namespace ergon::editor
