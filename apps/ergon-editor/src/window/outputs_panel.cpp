#include "window/outputs_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStyledItemDelegate>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

#include "ergon/base/error.h"
#include "ergon/edit/commands.h"
#include "ergon/model/document.h"
#include "window/expression_check.h"
#include "window/field_issue.h"

namespace ergon::editor {

namespace {

// The table's cell editors: line edits that the panel checks at every keystroke.
class CheckedCellDelegate : public QStyledItemDelegate {
 public:
  explicit CheckedCellDelegate(OutputsPanel* panel) : QStyledItemDelegate(panel), panel_(panel) {}

  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&,
                        const QModelIndex& index) const override {
    auto* editor = new QLineEdit(parent);
    editor->setObjectName("outputCellEditor");
    editor->setFrame(false);
    const int row = index.row(), column = index.column();
    OutputsPanel* panel = panel_;
    connect(editor, &QLineEdit::textChanged, panel,
            [panel, editor, row, column] { panel->checkTyping(editor, row, column); });
    return editor;
  }

  void destroyEditor(QWidget* editor, const QModelIndex& index) const override {
    panel_->editorClosed();
    QStyledItemDelegate::destroyEditor(editor, index);
  }

 private:
  OutputsPanel* panel_;
};

}  // namespace

OutputsPanel::OutputsPanel(QWidget* parent) : QWidget(parent) {
  // The table, the message of a refused cell under it, then Add and Remove.
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  table_ = new QTableWidget(0, 3, this);
  table_->setObjectName("outputsTable");
  table_->setHorizontalHeaderLabels({tr("Name"), tr("Expression"), tr("Unit")});
  table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  table_->verticalHeader()->setVisible(false);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setToolTip(tr("The model's outputs: the columns of every run (ergon run writes them)"));
  table_->setItemDelegate(new CheckedCellDelegate(this));
  layout->addWidget(table_, 1);
  issue_ = new QLabel(this);
  issue_->setObjectName("outputIssue");
  issue_->setWordWrap(true);
  issue_->setStyleSheet("color: #b00000;");
  issue_->setFont(QFont("monospace"));
  issue_->setVisible(false);
  layout->addWidget(issue_);
  auto* row = new QHBoxLayout;
  auto* add = new QPushButton(tr("Add"), this);
  add->setObjectName("addOutputButton");
  auto* remove = new QPushButton(tr("Remove"), this);
  remove->setObjectName("removeOutputButton");
  row->addWidget(add);
  row->addWidget(remove);
  row->addStretch(1);
  layout->addLayout(row);

  // Buttons and edited cells become commands.
  connect(add, &QPushButton::clicked, this, &OutputsPanel::addOutput);
  connect(remove, &QPushButton::clicked, this, [this] { removeOutput(table_->currentRow()); });
  // (after the table's own signal has returned: the command refreshes the table)
  connect(table_, &QTableWidget::cellChanged, this, [this](int r, int c) {
    if (filling_) return;
    const QString text = table_->item(r, c)->text();
    QMetaObject::invokeMethod(
        this, [this, r, c, text] { setCell(r, c, text); }, Qt::QueuedConnection);
  });
  showDocument(nullptr);
}

void OutputsPanel::showDocument(edit::Session* session) {
  // Another document: the refused text was typed for the one shown before.
  if (session != session_) refused_.clear();
  session_ = session;
  refresh();
}

void OutputsPanel::refresh() {
  // One row per output of the top component; refused text stays in its cells.
  filling_ = true;
  const int current = table_->currentRow();
  table_->setRowCount(0);
  if (session_) {
    const auto& outputs = session_->document().outputs;
    table_->setRowCount(static_cast<int>(outputs.size()));
    for (size_t i = 0; i < outputs.size(); ++i) {
      const int r = static_cast<int>(i);
      table_->setItem(r, 0, new QTableWidgetItem(QString::fromStdString(outputs[i].name)));
      table_->setItem(r, 1, new QTableWidgetItem(QString::fromStdString(outputs[i].expr)));
      table_->setItem(r, 2, new QTableWidgetItem(QString::fromStdString(outputs[i].unit)));
      for (int c = 0; c < 2; ++c) {
        auto found = refused_.find({outputs[i].name, c});
        if (found != refused_.end()) showRefused(r, c, &found->second);
      }
    }
  }
  // (the refused text of outputs no longer there goes)
  for (auto it = refused_.begin(); it != refused_.end();) {
    const std::string& name = it->first.first;
    const bool kept = session_ && std::any_of(session_->document().outputs.begin(),
                                              session_->document().outputs.end(),
                                              [&name](const auto& o) { return o.name == name; });
    it = kept ? std::next(it) : refused_.erase(it);
  }
  if (current >= 0 && current < table_->rowCount()) table_->setCurrentCell(current, 0);
  setEnabled(session_ != nullptr);
  filling_ = false;
  showIssue();
}

bool OutputsPanel::addOutput() {
  if (!session_) return false;
  const std::string name = edit::freshOutputName(session_->document(), "output1");
  try {
    session_->execute(edit::addOutput({}, {name, "0", ""}));
  } catch (const Error& e) {
    Q_EMIT message(QString::fromStdString(e.what()));
    return false;
  }
  // The listener has refreshed the table: edit the new expression.
  const int r = table_->rowCount() - 1;
  if (r >= 0 && table_->item(r, 1)) {
    table_->setCurrentCell(r, 1);
    if (table_->isVisible()) table_->editItem(table_->item(r, 1));
  }
  return true;
}

bool OutputsPanel::removeOutput(int row) {
  if (!session_ || row < 0 || static_cast<size_t>(row) >= session_->document().outputs.size())
    return false;
  try {
    session_->execute(
        edit::removeOutput({}, session_->document().outputs[static_cast<size_t>(row)].name));
  } catch (const Error& e) {
    Q_EMIT message(QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

QString OutputsPanel::problemOf(int row, int column, const QString& text) const {
  if (!session_ || row < 0 || static_cast<size_t>(row) >= session_->document().outputs.size())
    return {};
  const auto& outputs = session_->document().outputs;
  const model::Output& output = outputs[static_cast<size_t>(row)];
  const QString t = text.trimmed();
  // The name: an identifier that no other output has.
  if (column == 0) {
    const std::string name = t.toStdString();
    if (!model::isIdentifier(name))
      return tr("output name \"%1\" is not an identifier (a letter or _, then letters, digits, _)")
          .arg(t);
    for (const model::Output& other : outputs)
      if (&other != &output && other.name == name)
        return tr("output name \"%1\" is already used").arg(t);
    return {};
  }
  // The expression: its syntax (which variables it names the build checks).
  if (column == 1) {
    if (auto issue = checkExpressionSyntax(t.toStdString()))
      return tr("output %1: %2")
          .arg(QString::fromStdString(output.name), issueWithCaret(t, *issue));
    return {};
  }
  return {};
}

QString OutputsPanel::cellProblem(int row, int column) const {
  const QTableWidgetItem* item = table_->item(row, column);
  return item ? item->data(Qt::UserRole).toString() : QString();
}

void OutputsPanel::checkTyping(QLineEdit* editor, int row, int column) {
  // The editor red with the problem in its tooltip; the message with its caret below.
  typing_ = problemOf(row, column, editor->text());
  markField(editor, typing_);
  showIssue();
}

void OutputsPanel::editorClosed() {
  typing_.clear();
  showIssue();
}

void OutputsPanel::showRefused(int row, int column, const Refused* refused) {
  // The cell's text, background, tooltip and problem (kept in its UserRole).
  QTableWidgetItem* item = table_->item(row, column);
  if (!item) return;
  const bool wasFilling = filling_;
  filling_ = true;
  if (refused) item->setText(refused->text);
  item->setData(Qt::UserRole, refused ? refused->problem : QString());
  item->setBackground(refused ? QBrush(kInvalidFieldColour) : QBrush());
  item->setToolTip(refused ? refused->problem : QString());
  filling_ = wasFilling;
}

void OutputsPanel::showIssue() {
  QString shown = typing_;
  for (auto it = refused_.begin(); shown.isEmpty() && it != refused_.end(); ++it)
    shown = it->second.problem;
  issue_->setText(shown);
  issue_->setVisible(!shown.isEmpty());
}

bool OutputsPanel::setCell(int row, int column, const QString& text) {
  if (!session_ || row < 0 || static_cast<size_t>(row) >= session_->document().outputs.size())
    return false;
  const model::Output& old = session_->document().outputs[static_cast<size_t>(row)];
  const std::pair<std::string, int> key{old.name, column};

  // Refused text stays in its red cell and makes no command.
  const QString problem = problemOf(row, column, text);
  if (!problem.isEmpty()) {
    Refused& refused = refused_[key];
    refused = {text, problem};
    showRefused(row, column, &refused);
    showIssue();
    Q_EMIT message(problem.section('\n', 0, 0));  // (the caret is shown below the table)
    return false;
  }
  refused_.erase(key);
  showRefused(row, column, nullptr);

  // The output with the cell's new text; unchanged text makes no command.
  model::Output changed = old;
  const std::string value = text.trimmed().toStdString();
  if (column == 0) changed.name = value;
  if (column == 1) changed.expr = value;
  if (column == 2) changed.unit = value;
  if (changed.name == old.name && changed.expr == old.expr && changed.unit == old.unit) {
    refresh();
    return false;
  }
  bool ok = true;
  try {
    session_->execute(edit::editOutput({}, old.name, changed));
  } catch (const Error& e) {
    Q_EMIT message(QString::fromStdString(e.what()));
    ok = false;
  }
  // Refused by the command: the table shows the document again (a success refreshed it).
  if (!ok) refresh();
  return ok;
}

}  // namespace ergon::editor
