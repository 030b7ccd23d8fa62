#include "window/variables_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "window/run_values.h"

namespace ergon::editor {

namespace {

constexpr int kColumnRole = Qt::UserRole + 1;    // QString: the result column ("" for groups
                                                 // and parameters)
constexpr int kVariableRole = Qt::UserRole + 2;  // QString: the variable ("" for an output)
constexpr int kNameRole = Qt::UserRole + 3;      // QString: the name searched ("" for groups)

// The kind of a flat unknown as the user reads it.
QString kindText(dae::UnknownRole role) {
  switch (role) {
    case dae::UnknownRole::Effort:
      return QStringLiteral("effort");
    case dae::UnknownRole::Flow:
      return QStringLiteral("flow");
    case dae::UnknownRole::State:
      return QStringLiteral("state");
    case dae::UnknownRole::Signal:
      break;
  }
  return QStringLiteral("signal");
}

// The element column of `path` (a flat unknown's element, or a parameter's owner):
// "link1.inertia (I)" with the kind `kinds` gives; a bond between two junctions ("cell1.j0-j1",
// a name no element id can have) "cell1.j0-j1 (bond)"; the name alone when the kind is not
// known; "" for the top component.
QString elementColumnText(const std::map<std::string, model::ElementKind>& kinds,
                          const std::string& path) {
  if (path.empty()) return {};
  const auto found = kinds.find(path);
  if (found != kinds.end())
    return QString::fromStdString(path + " (" + model::kindName(found->second) + ")");
  const std::size_t dot = path.rfind('.');
  if (path.find('-', dot == std::string::npos ? 0 : dot + 1) != std::string::npos)
    return QString::fromStdString(path + " (bond)");
  return QString::fromStdString(path);
}

// The segments of a hierarchical name: "cell1.spring.q" -> cell1, spring, q (dots inside
// brackets, which names do not have today, stay in their segment).
QStringList segmentsOf(const QString& name) {
  QStringList parts;
  QString part;
  int depth = 0;
  for (QChar c : name) {
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == '.' && depth == 0) {
      parts << part;
      part.clear();
    } else {
      part += c;
    }
  }
  parts << part;
  return parts;
}

}  // namespace

VariablesPanel::VariablesPanel(QWidget* parent) : QWidget(parent) {
  // Search field and buttons above the tree, a summary below.
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* row = new QHBoxLayout;
  search_ = new QLineEdit(this);
  search_->setObjectName("variablesSearch");
  search_->setPlaceholderText(tr("Search variables"));
  search_->setClearButtonEnabled(true);
  row->addWidget(search_, 1);
  plot_ = new QPushButton(tr("Plot"), this);
  plot_->setObjectName("plotVariableButton");
  plot_->setToolTip(tr("Plot the selected variable against t (it is recorded at the next run)"));
  output_ = new QPushButton(tr("Make output"), this);
  output_->setObjectName("makeOutputButton");
  output_->setToolTip(tr("Declare the selected variable as a model output (one undo step)"));
  auto* refresh = new QPushButton(tr("Refresh"), this);
  refresh->setObjectName("refreshVariablesButton");
  refresh->setToolTip(tr("Build the document again to list its variables"));
  watch_ = new QPushButton(tr("Watch"), this);
  watch_->setObjectName("watchVariableButton");
  watch_->setToolTip(
      tr("Show the selected variable's value in the last run at the top of the "
         "list (again: stop watching it)"));
  row->addWidget(plot_);
  row->addWidget(output_);
  row->addWidget(watch_);
  row->addWidget(refresh);
  layout->addLayout(row);
  // The time cursor of the watched values: empty for the last sample.
  auto* cursorRow = new QHBoxLayout;
  cursorRow->addWidget(new QLabel(tr("Watched at t [s]:"), this));
  cursorField_ = new QLineEdit(this);
  cursorField_->setObjectName("watchTimeField");
  cursorField_->setPlaceholderText(tr("last sample"));
  cursorField_->setToolTip(
      tr("The time the watched values are read at (interpolated between "
         "samples); empty: the last sample of the last run"));
  cursorRow->addWidget(cursorField_, 1);
  layout->addLayout(cursorRow);
  tree_ = new QTreeWidget(this);
  tree_->setObjectName("variablesTree");
  tree_->setColumnCount(5);
  tree_->setHeaderLabels({tr("Variable"), tr("Role"), tr("Unit"), tr("Value"), tr("Element")});
  tree_->header()->setSectionResizeMode(NameColumn, QHeaderView::Stretch);
  tree_->header()->moveSection(ElementColumn, 1);  // shown after the name
  tree_->setContextMenuPolicy(Qt::CustomContextMenu);
  layout->addWidget(tree_, 1);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  layout->addWidget(summary_);

  // What the widgets do.
  connect(search_, &QLineEdit::textChanged, this, [this] { applyFilter(); });
  connect(plot_, &QPushButton::clicked, this, &VariablesPanel::plotSelected);
  connect(output_, &QPushButton::clicked, this, &VariablesPanel::makeOutputOfSelected);
  connect(refresh, &QPushButton::clicked, this, &VariablesPanel::buildRequested);
  connect(watch_, &QPushButton::clicked, this, &VariablesPanel::toggleWatchSelected);
  connect(cursorField_, &QLineEdit::editingFinished, this, [this] {
    // A number sets the cursor, empty text clears it; other text is refused (red field).
    const QString text = cursorField_->text().trimmed();
    bool ok = true;
    const double t = text.toDouble(&ok);
    const bool valid = text.isEmpty() || (ok && std::isfinite(t));
    cursorField_->setStyleSheet(valid ? QString() : QStringLiteral("background: #fdd"));
    cursorField_->setToolTip(valid ? QString() : tr("at t: \"%1\" is not a number").arg(text));
    if (valid) setCursorTime(text.isEmpty() ? std::nullopt : std::optional<double>(t));
  });
  connect(tree_, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) {
    const QString column = item->data(0, kColumnRole).toString();
    if (!column.isEmpty()) Q_EMIT plotRequested(column);
  });
  connect(tree_, &QTreeWidget::itemSelectionChanged, this, [this] {
    QTreeWidgetItem* item = tree_->currentItem();
    plot_->setEnabled(!selectedColumn().isEmpty());
    output_->setEnabled(item && !item->data(0, kVariableRole).toString().isEmpty());
    watch_->setEnabled(!selectedColumn().isEmpty());
    watch_->setText(watched_.contains(selectedColumn()) ? tr("Unwatch") : tr("Watch"));
  });
  connect(tree_, &QTreeWidget::customContextMenuRequested, this, [this](const QPoint& at) {
    QTreeWidgetItem* item = tree_->itemAt(at);
    if (!item || (item->data(0, kColumnRole).toString().isEmpty() &&
                  item->data(0, kVariableRole).toString().isEmpty()))
      return;
    tree_->setCurrentItem(item);
    // A run column is plotted and watched; a variable or a top parameter made an output.
    QMenu menu(this);
    const QString column = selectedColumn();
    if (!column.isEmpty())
      menu.addAction(tr("Plot %1").arg(column), this, &VariablesPanel::plotSelected);
    if (!item->data(0, kVariableRole).toString().isEmpty())
      menu.addAction(tr("Make output of %1").arg(item->data(0, kVariableRole).toString()), this,
                     &VariablesPanel::makeOutputOfSelected);
    if (!column.isEmpty())
      menu.addAction(
          (watched_.contains(column) ? tr("Stop watching %1") : tr("Watch %1")).arg(column), this,
          &VariablesPanel::toggleWatchSelected);
    menu.exec(tree_->viewport()->mapToGlobal(at));
  });
  showModel(nullptr, {});
}

void VariablesPanel::showModel(std::shared_ptr<const dae::BuiltModel> model, const QString& title,
                               ElementCatalog catalog) {
  model_ = std::move(model);
  catalog_ = std::move(catalog);
  fill();
  if (!model_) {
    summary_->setText(title.isEmpty() ? tr("No document")
                                      : tr("%1: build it (Model > Build or Refresh) or run it to "
                                           "list its variables")
                                            .arg(title));
    return;
  }
  summary_->setText(tr("%1: %2 variables, %3 outputs (last build)")
                        .arg(title)
                        .arg(model_->flat.system.unknowns.size())
                        .arg(model_->outputNames.size()));
}

void VariablesPanel::showMessage(const QString& message) {
  model_.reset();
  catalog_ = {};
  fill();
  summary_->setText(message);
}

void VariablesPanel::fill() {
  // The watched entries, the declared outputs, then the variables by element.
  tree_->clear();
  plot_->setEnabled(false);
  output_->setEnabled(false);
  watch_->setEnabled(false);
  watchedGroup_ = new QTreeWidgetItem(tree_, {tr("Watched")});
  if (!model_) {
    fillWatched();
    return;
  }
  std::map<std::string, const model::Output*> outputOfVariable;  // unit of "spring.q"
  auto* outputs = new QTreeWidgetItem(tree_, {tr("Outputs")});
  for (const auto& name : model_->outputNames) {
    const model::Output* declared = nullptr;
    for (const auto& o : model_->declaredOutputs)
      if (o.name == name) declared = &o;
    auto* item = new QTreeWidgetItem(
        outputs, {QString::fromStdString(name), tr("output"),
                  declared ? QString::fromStdString(declared->unit) : QString()});
    item->setData(0, kColumnRole, QString::fromStdString(name));
    item->setData(0, kNameRole, QString::fromStdString(name));
    if (declared) {
      item->setToolTip(0, QString::fromStdString(name + " = " + declared->expr));
      outputOfVariable[declared->expr] = declared;
    }
  }

  // The kinds of the elements: the build's power elements, then what the document says of
  // the others (signal blocks).
  std::map<std::string, model::ElementKind> kinds = catalog_.kinds;
  for (const dae::FlatElement& e : model_->flat.graph.elements)
    kinds[e.path] = e.kind;

  // Every flat unknown under its element's item (made on the way).
  auto* variables = new QTreeWidgetItem(tree_, {tr("Variables")});
  std::map<QString, QTreeWidgetItem*> groups;  // "cell1.spring" -> its item
  const dae::FlatSystem& flat = model_->flat.system;
  for (size_t u = 0; u < flat.unknowns.size(); ++u) {
    const dae::Unknown& unknown = flat.unknowns[u];
    const std::string flatName = flat.nameOf(static_cast<int>(u));
    const std::string_view element = flat.unknownElement(static_cast<int>(u));
    const QString name = QString::fromStdString(flatName);
    const QStringList parts = segmentsOf(name);
    QTreeWidgetItem* parent = variables;
    QString prefix;
    for (int i = 0; i + 1 < parts.size(); ++i) {
      prefix += (i ? "." : "") + parts[i];
      auto found = groups.find(prefix);
      if (found == groups.end())
        found = groups.emplace(prefix, new QTreeWidgetItem(parent, {parts[i]})).first;
      parent = found->second;
    }
    auto unit = outputOfVariable.find(flatName);
    auto* item = new QTreeWidgetItem(
        parent,
        {parts.back(), kindText(unknown.role),
         unit != outputOfVariable.end() ? QString::fromStdString(unit->second->unit) : QString(),
         QString(), elementColumnText(kinds, std::string(element))});
    item->setData(0, kColumnRole, name);
    item->setData(0, kVariableRole, name);
    item->setData(0, kNameRole, name);
    item->setToolTip(
        0, name + (element.empty() ? QString()
                                   : tr(" (element %1)")
                                         .arg(QString::fromUtf8(
                                             element.data(), static_cast<int>(element.size())))));
  }
  outputs->setExpanded(true);
  variables->setExpanded(true);
  fillParameters(kinds);
  fillWatched();
  applyFilter();
}

void VariablesPanel::fillParameters(const std::map<std::string, model::ElementKind>& kinds) {
  // Scalars with their value, vectors and matrices with their shape; the unit the document
  // gives; the owner (an instance, "" for the top) as element. Only a top component's
  // parameter can be made an output (an output's expression names the top's parameters).
  auto* group = new QTreeWidgetItem(tree_, {tr("Parameters")});
  auto add = [&](const std::string& name, const QString& value) {
    const auto unit = catalog_.parameterUnits.find(name);
    const std::size_t dot = name.rfind('.');
    const std::string owner = dot == std::string::npos ? std::string() : name.substr(0, dot);
    auto* item = new QTreeWidgetItem(
        group,
        {QString::fromStdString(name), tr("parameter"),
         unit != catalog_.parameterUnits.end() ? QString::fromStdString(unit->second) : QString(),
         value, elementColumnText(kinds, owner)});
    item->setData(0, kNameRole, QString::fromStdString(name));
    if (owner.empty()) item->setData(0, kVariableRole, QString::fromStdString(name));
  };
  std::map<std::string, QString> values;
  for (const auto& [name, value] : model_->flat.parameters)
    values[name] = QString::number(value, 'g', 6);
  for (const auto& [name, array] : model_->flat.arrayParameters)
    values[name] = tr("%1x%2 array").arg(array.rows).arg(array.cols);
  for (const auto& [name, value] : values)
    add(name, value);
  group->setExpanded(false);
  group->setHidden(values.empty());
}

void VariablesPanel::setFilter(const QString& text) {
  search_->setText(text);
  applyFilter();
}

void VariablesPanel::applyFilter() {
  // A leaf shows when its name holds the text; a group when one of its children shows.
  const QString text = search_->text().trimmed();
  std::function<bool(QTreeWidgetItem*)> filter = [&](QTreeWidgetItem* item) {
    const QString name = item->data(0, kNameRole).toString();
    bool visible = false;
    if (!name.isEmpty()) visible = text.isEmpty() || name.contains(text, Qt::CaseInsensitive);
    for (int i = 0; i < item->childCount(); ++i)
      visible = filter(item->child(i)) || visible;
    item->setHidden(!visible && item->parent() != nullptr);
    if (!text.isEmpty() && item->childCount() > 0) item->setExpanded(visible);
    return visible;
  };
  for (int i = 0; i < tree_->topLevelItemCount(); ++i)
    filter(tree_->topLevelItem(i));
}

QTreeWidgetItem* VariablesPanel::findVariable(const QString& name) const {
  // Outside the watched group (whose entries repeat names of the tree).
  for (QTreeWidgetItemIterator it(tree_); *it; ++it)
    if ((*it)->parent() != watchedGroup_ && (*it)->data(0, kNameRole).toString() == name)
      return *it;
  return nullptr;
}

QString VariablesPanel::unitOf(const QString& variable) const {
  // The entry that declares `variable` (a variable or a top parameter, outside the watched
  // group), its unit cell.
  for (QTreeWidgetItemIterator it(tree_); *it; ++it)
    if ((*it)->parent() != watchedGroup_ && (*it)->data(0, kVariableRole).toString() == variable)
      return (*it)->text(UnitColumn);
  return {};
}

// Watching ------------------------------------------------------------------------------

void VariablesPanel::setWatched(const QStringList& columns) {
  watched_ = columns;
  fillWatched();
}

bool VariablesPanel::toggleWatchSelected() {
  const QString column = selectedColumn();
  if (column.isEmpty()) return false;
  if (watched_.contains(column))
    watched_.removeAll(column);
  else
    watched_ << column;
  fillWatched();
  watch_->setText(watched_.contains(column) ? tr("Unwatch") : tr("Watch"));
  Q_EMIT watchedChanged(watched_);
  return true;
}

void VariablesPanel::showRun(const QString& runName,
                             std::shared_ptr<const sim::ResultTable> table) {
  runName_ = runName;
  table_ = std::move(table);
  fillWatched();
}

void VariablesPanel::setCursorTime(std::optional<double> t) {
  cursor_ = t;
  const QString text = t ? QString::number(*t, 'g', 10) : QString();
  if (cursorField_->text().trimmed() != text) cursorField_->setText(text);
  fillWatched();
}

QString VariablesPanel::watchedValue(const QString& column) const {
  for (int i = 0; watchedGroup_ && i < watchedGroup_->childCount(); ++i)
    if (watchedGroup_->child(i)->data(0, kColumnRole).toString() == column)
      return watchedGroup_->child(i)->text(ValueColumn);
  return {};
}

QString VariablesPanel::valueText(const QString& column) const {
  // The column read at the cursor or at the last sample (columnValue).
  if (!table_) return tr("no run yet");
  const auto& columns = table_->columns;
  if (std::find(columns.begin(), columns.end(), column.toStdString()) == columns.end())
    return tr("not recorded in %1").arg(runName_);
  const std::optional<double> value = columnValue(*table_, column.toStdString(), cursor_);
  if (!value) return tr("no samples in %1").arg(runName_);
  return QString::number(*value, 'g', 6);
}

void VariablesPanel::fillWatched() {
  // One entry per watched column, its value in column 3 and where it was read in the tooltip.
  if (watchedGroup_ == nullptr) return;
  for (QTreeWidgetItem* child : watchedGroup_->takeChildren())
    delete child;
  const QString where =
      table_ ? (cursor_ ? tr("%1 at t = %2 s").arg(runName_).arg(*cursor_, 0, 'g', 10)
                        : tr("%1, last sample").arg(runName_))
             : tr("no run yet");
  for (const QString& column : watched_) {
    auto* item =
        new QTreeWidgetItem(watchedGroup_, {column, tr("watched"), QString(), valueText(column)});
    item->setData(0, kColumnRole, column);
    item->setData(0, kNameRole, column);
    if (QTreeWidgetItem* entry = findVariable(column)) {
      item->setText(RoleColumn, entry->text(RoleColumn));
      item->setText(UnitColumn, entry->text(UnitColumn));
      item->setText(ElementColumn, entry->text(ElementColumn));
      item->setData(0, kVariableRole, entry->data(0, kVariableRole));
    }
    item->setToolTip(3, where);
  }
  watchedGroup_->setHidden(watched_.isEmpty());
  watchedGroup_->setExpanded(true);
}

bool VariablesPanel::selectVariable(const QString& name) {
  QTreeWidgetItem* item = findVariable(name);
  if (!item) return false;
  tree_->setCurrentItem(item);
  tree_->scrollToItem(item);
  return true;
}

QStringList VariablesPanel::visibleVariables() const {
  QStringList names;
  for (QTreeWidgetItemIterator it(tree_); *it; ++it) {
    bool shown = true;
    for (QTreeWidgetItem* i = *it; i && shown; i = i->parent())
      shown = !i->isHidden();
    const QString name = (*it)->data(0, kNameRole).toString();
    if (shown && !name.isEmpty() && (*it)->parent() != watchedGroup_) names << name;
  }
  return names;
}

QString VariablesPanel::summary() const {
  return summary_->text();
}

QString VariablesPanel::selectedColumn() const {
  QTreeWidgetItem* item = tree_->currentItem();
  return item ? item->data(0, kColumnRole).toString() : QString();
}

bool VariablesPanel::plotSelected() {
  const QString column = selectedColumn();
  if (column.isEmpty()) return false;
  Q_EMIT plotRequested(column);
  return true;
}

bool VariablesPanel::makeOutputOfSelected() {
  QTreeWidgetItem* item = tree_->currentItem();
  const QString variable = item ? item->data(0, kVariableRole).toString() : QString();
  if (variable.isEmpty()) return false;
  Q_EMIT outputRequested(variable);
  return true;
}

}  // namespace ergon::editor
