#pragma once
// The properties dock: the selected element's id, kind and properties as text fields (a
// selected connection: its ends and the members it joins).
// Each finished edit is one command: renameElement for the id, setElementProperty for a
// property, editElement for the label, vector size, inputs and overrides. Fields are checked
// as they are typed (expression syntax with the position, ids, sizes, inputs, overrides): an
// invalid one turns red with the message below the form, and is never committed. A component
// instance's parameter overrides are a table of the component's parameters (name, default,
// unit, override); the raw JSON field stays for an instance whose component does not resolve.

#include <QWidget>
#include <map>
#include <vector>

#include "ergon/edit/commands.h"

class QFormLayout;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace ergon::editor {

class PropertiesPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PropertiesPanel(QWidget* parent = nullptr);

  /// Shows the selection of `path` in `session` (null session: nothing).
  void showSelection(edit::Session* session, const edit::ComponentPath& path,
                     const edit::Selection& selection);
  /// Re-reads the shown element after a change (keeps the fields being edited).
  void refresh();
  /// The element shown ("" when none).
  const std::string& elementId() const { return elementId_; }
  /// The field of "id", "label", "dim", "inputs", "set" or a property key (null if absent).
  QLineEdit* field(const QString& key) const;
  /// What is wrong with field `key`'s text now ("" when it is valid or absent).
  QString fieldProblem(const QString& key) const;
  /// The overrides table of the instance shown (null when none): a row per parameter of its
  /// component (columns parameter, default, unit, override), then overrides of names the
  /// component does not have. Editing an override cell is one command; "" removes it.
  QTableWidget* overridesTable() const { return overrides_; }
  /// What is wrong with the override cell of row `row` ("" when it is valid).
  QString overrideProblem(int row) const;

 Q_SIGNALS:
  void message(const QString& text);
  /// The element was renamed by the id field.
  void elementRenamed(const QString& newId);

 private:
  void rebuild();
  void commit(const QString& key);
  /// Checks field `key`'s text and marks the field (red, tooltip, message below).
  bool validate(const QString& key);
  /// What is wrong with `text` as the value of field `key` of `element` ("" when valid).
  QString problemOf(const model::Element& element, const QString& key, const QString& text) const;
  QString currentText(const model::Element& element, const QString& key) const;
  const model::Element* element() const;
  /// With one connection selected: its ends and members instead of fields; false otherwise.
  bool showConnection();
  /// Fills the overrides table from the document (`parameters`: the component's).
  void fillOverrides(const model::Element& element);
  /// An override cell was edited: checked, then committed as one command when valid.
  void overrideEdited(int row);
  void showIssue();

  edit::Session* session_ = nullptr;
  edit::ComponentPath path_;
  std::string elementId_;
  int connection_ = -1;  ///< the one connection selected (index), -1 when none
  model::ElementKind kind_ = model::ElementKind::OneJunction;
  int selectedCount_ = 0;
  QFormLayout* form_ = nullptr;
  QLabel* summary_ = nullptr;
  QLabel* issue_ = nullptr;  ///< the message of the first invalid field, with a caret
  std::map<QString, QLineEdit*> fields_;
  QTableWidget* overrides_ = nullptr;
  std::vector<model::Parameter> parameters_;  ///< of the instance's component
};

}  // namespace ergon::editor
