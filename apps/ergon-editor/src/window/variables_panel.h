#pragma once
// The variables dock: every variable of the current document's last build as a tree by
// element ("cell1" > "spring" > "q"), with its kind (effort, flow, state, signal) and its
// unit where a declared output gives one, the declared outputs first; a search field filters
// by name. Any entry can be plotted or made a model output (buttons, double-click, context
// menu); the window does the work.

#include <QWidget>
#include <memory>

#include "ergon/dae/model_build.h"

class QLabel;
class QLineEdit;
class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace ergon::editor {

class VariablesPanel : public QWidget {
  Q_OBJECT
 public:
  explicit VariablesPanel(QWidget* parent = nullptr);

  /// Shows the variables of `model` (null: none yet, with a hint to build). `title` names
  /// the document.
  void showModel(std::shared_ptr<const dae::BuiltModel> model, const QString& title);
  /// Filters by `text` (case-insensitive substring of the hierarchical name); the search
  /// field shows it.
  void setFilter(const QString& text);
  /// The entry of hierarchical variable name or output name `name` (null when none).
  QTreeWidgetItem* findVariable(const QString& name) const;
  /// Selects the entry of `name`; false when there is none.
  bool selectVariable(const QString& name);
  /// Names of the entries the filter lets through (variables and outputs, in tree order).
  QStringList visibleVariables() const;
  /// The result column of the selected entry ("" when none): the output's name or the
  /// variable's hierarchical name.
  QString selectedColumn() const;
  /// Asks to plot or declare the selected entry (as the buttons do); false when none.
  bool plotSelected();
  bool makeOutputOfSelected();
  QTreeWidget* tree() const { return tree_; }

 Q_SIGNALS:
  /// Plot column `column` (an output name or a variable's hierarchical name) against t.
  void plotRequested(const QString& column);
  /// Declare `variable` as a model output.
  void outputRequested(const QString& variable);
  /// The user asked for a fresh build (the Refresh button).
  void buildRequested();

 private:
  void fill();
  void applyFilter();

  std::shared_ptr<const dae::BuiltModel> model_;
  QLineEdit* search_ = nullptr;
  QTreeWidget* tree_ = nullptr;
  QLabel* summary_ = nullptr;
  QPushButton* plot_ = nullptr;
  QPushButton* output_ = nullptr;
};

}  // namespace ergon::editor
