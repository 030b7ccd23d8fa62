#pragma once
// The Parameters… dialog: a component's parameters (name, value expression, unit,
// description) in rows of text fields. Values are checked as they are typed (the expression
// parser, names of the other parameters); an error is shown with its message and a caret
// under its position, and the value's text is underlined there. OK gives the whole list,
// which the window applies as one command (edit::setParameters).

#include <QDialog>
#include <optional>
#include <vector>

#include "ergon/model/document.h"
#include "window/expression_check.h"

class QGridLayout;
class QLabel;
class QLineEdit;
class QPushButton;

namespace ergon::editor {

class ParametersDialog : public QDialog {
  Q_OBJECT
 public:
  explicit ParametersDialog(const std::vector<model::Parameter>& parameters,
                            QWidget* parent = nullptr);

  /// The parameters as edited (rows with an empty name are dropped).
  std::vector<model::Parameter> parameters() const;

  int rowCount() const { return static_cast<int>(rows_.size()); }
  void addRow(const model::Parameter& parameter = {});
  void removeRow(int row);
  QLineEdit* nameField(int row) const { return rows_.at(static_cast<size_t>(row)).name; }
  QLineEdit* valueField(int row) const { return rows_.at(static_cast<size_t>(row)).value; }
  QLineEdit* unitField(int row) const { return rows_.at(static_cast<size_t>(row)).unit; }
  QLineEdit* descriptionField(int row) const {
    return rows_.at(static_cast<size_t>(row)).description;
  }

  /// The problem found in a row (name or value), nullopt when it is fine.
  std::optional<ExpressionIssue> issue(int row) const;
  /// The message shown under the table ("" when every row is fine).
  QString errorText() const;
  /// True when every row is fine (OK is enabled).
  bool acceptable() const;

 private:
  struct Row {
    QLineEdit* name = nullptr;
    QLineEdit* value = nullptr;
    QLineEdit* unit = nullptr;
    QLineEdit* description = nullptr;
    std::optional<ExpressionIssue> issue;
    bool nameIssue = false;  ///< the issue is about the name, not the value
  };

  void relayout();
  void check();
  void showIssue();

  std::vector<Row> rows_;
  QGridLayout* grid_ = nullptr;
  QLabel* error_ = nullptr;
  QPushButton* ok_ = nullptr;
  int focusRow_ = -1;  ///< the row last edited (its issue is shown first)
};

}  // namespace ergon::editor
