#include "window/outputs_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "ergon/base/error.h"
#include "ergon/edit/commands.h"

namespace ergon::editor {

OutputsPanel::OutputsPanel(QWidget* parent) : QWidget(parent) {
  // The table, with Add and Remove below.
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  table_ = new QTableWidget(0, 3, this);
  table_->setObjectName("outputsTable");
  table_->setHorizontalHeaderLabels({tr("Name"), tr("Expression"), tr("Unit")});
  table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  table_->verticalHeader()->setVisible(false);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setToolTip(tr("The model's outputs: the columns of every run (ergon run writes them)"));
  layout->addWidget(table_, 1);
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
  session_ = session;
  refresh();
}

void OutputsPanel::refresh() {
  // One row per output of the top component.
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
    }
  }
  if (current >= 0 && current < table_->rowCount()) table_->setCurrentCell(current, 0);
  setEnabled(session_ != nullptr);
  filling_ = false;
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

bool OutputsPanel::setCell(int row, int column, const QString& text) {
  if (!session_ || row < 0 || static_cast<size_t>(row) >= session_->document().outputs.size())
    return false;
  // The output with the cell's new text; unchanged text makes no command.
  const model::Output& old = session_->document().outputs[static_cast<size_t>(row)];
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
  // Refused: the table shows the document again (a success refreshed it already).
  if (!ok) refresh();
  return ok;
}

}  // namespace ergon::editor
