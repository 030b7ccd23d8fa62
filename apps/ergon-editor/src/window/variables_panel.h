#pragma once
// The variables dock: every variable of the current document's last build as a tree by
// element ("cell1" > "spring" > "q"), with its element ("cell1.spring (C)"), its role
// (effort, flow, state, signal) and its unit where the model gives one (a declared output of
// exactly that variable), the declared outputs first and the parameters (role "parameter",
// their unit and value) last; a search field filters by name. Any entry can be plotted or made a
// model output (buttons, double-click, context menu); the window does the work. Watched entries
// head the tree with their value in the document's last run, at the dock's time cursor ("at t",
// empty: the last sample).

#include <QStringList>
#include <QWidget>
#include <map>
#include <memory>
#include <optional>

#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"
#include "window/element_catalog.h"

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

  /// The tree's columns (logical indices; the Element column is shown second).
  enum Column {
    NameColumn = 0,
    RoleColumn = 1,
    UnitColumn = 2,
    ValueColumn = 3,
    ElementColumn = 4
  };

  /// Shows the variables of `model` (null: none yet, with a hint to build). `title` names
  /// the document; `catalog` (of the document built, catalogOf) gives the kinds of elements
  /// that are not power elements of the build and the parameters' units.
  void showModel(std::shared_ptr<const dae::BuiltModel> model, const QString& title,
                 ElementCatalog catalog = {});
  /// Shows `message` instead of a build's variables (a definition that does not build on its
  /// own says why).
  void showMessage(const QString& message);

  // Watching -------------------------------------------------------------------------

  /// The watched result columns (output names or hierarchical variable names), in order.
  void setWatched(const QStringList& columns);
  const QStringList& watched() const { return watched_; }
  /// Watches the selected entry, or stops watching it when it is watched; false when none.
  bool toggleWatchSelected();
  /// The run watched entries show their values from (null table: none yet).
  void showRun(const QString& runName, std::shared_ptr<const sim::ResultTable> table);
  /// The time [s] watched values are read at, interpolated linearly between samples (at an
  /// event's time the sample after it); nullopt: the last sample. The "at t" field shows it.
  void setCursorTime(std::optional<double> t);
  std::optional<double> cursorTime() const { return cursor_; }
  /// The value text of watched column `column` ("" when it is not watched).
  QString watchedValue(const QString& column) const;
  /// Filters by `text` (case-insensitive substring of the hierarchical name); the search
  /// field shows it.
  void setFilter(const QString& text);
  /// The entry of hierarchical variable name or output name `name` (null when none).
  QTreeWidgetItem* findVariable(const QString& name) const;
  /// The unit the dock shows for `variable` (a hierarchical variable name or a top
  /// parameter, what Make output declares): a declared output's of exactly that variable, a
  /// parameter's as the document gives it; "" when it shows none (never guessed).
  QString unitOf(const QString& variable) const;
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
  /// The line under the tree: what is listed ("<title>: N variables, M outputs") or why not.
  QString summary() const;

 Q_SIGNALS:
  /// Plot column `column` (an output name or a variable's hierarchical name) against t.
  void plotRequested(const QString& column);
  /// Declare `variable` as a model output.
  void outputRequested(const QString& variable);
  /// The user asked for a fresh build (the Refresh button).
  void buildRequested();
  /// The watched columns changed (Watch button or context menu).
  void watchedChanged(const QStringList& columns);

 private:
  void fill();
  void applyFilter();
  /// The "Watched" group: one entry per watched column with its value.
  void fillWatched();
  QString valueText(const QString& column) const;

  /// The "Parameters" group: every parameter of the build with its value and unit.
  void fillParameters(const std::map<std::string, model::ElementKind>& kinds);

  std::shared_ptr<const dae::BuiltModel> model_;
  ElementCatalog catalog_;
  QLineEdit* search_ = nullptr;
  QTreeWidget* tree_ = nullptr;
  QLabel* summary_ = nullptr;
  QPushButton* plot_ = nullptr;
  QPushButton* output_ = nullptr;
  QPushButton* watch_ = nullptr;
  QLineEdit* cursorField_ = nullptr;
  QTreeWidgetItem* watchedGroup_ = nullptr;
  QStringList watched_;
  QString runName_;
  std::shared_ptr<const sim::ResultTable> table_;
  std::optional<double> cursor_;
};

}  // namespace ergon::editor
