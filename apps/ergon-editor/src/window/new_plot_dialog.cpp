#include "window/new_plot_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QListWidget>
#include <QVBoxLayout>

namespace ergon::editor {

NewPlotDialog::NewPlotDialog(const QStringList& columns, const QString& name, QWidget* parent)
    : QDialog(parent), name_(name) {
  setWindowTitle(tr("New plot"));
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  layout->addLayout(form);

  // Title, x column, and the y columns as a checklist.
  title_ = new QLineEdit(this);
  form->addRow(tr("Title"), title_);
  x_ = new QComboBox(this);
  x_->addItems(columns);
  form->addRow(tr("Against"), x_);
  y_ = new QListWidget(this);
  for (const QString& c : columns) {
    if (c == "t") continue;
    auto* item = new QListWidgetItem(c, y_);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Unchecked);
  }
  form->addRow(tr("Columns"), y_);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

void NewPlotDialog::setXColumn(const QString& column) {
  x_->setCurrentText(column);
}

void NewPlotDialog::setYColumns(const QStringList& columns) {
  for (int i = 0; i < y_->count(); ++i)
    y_->item(i)->setCheckState(columns.contains(y_->item(i)->text()) ? Qt::Checked : Qt::Unchecked);
}

model::PlotSpec NewPlotDialog::spec() const {
  // Axis labels from the columns; the title defaults to "y1, y2 against x".
  model::PlotSpec spec;
  spec.name = name_.toStdString();
  spec.xLabel = x_->currentText() == "t" ? "t [s]" : x_->currentText().toStdString();
  QStringList ys;
  for (int i = 0; i < y_->count(); ++i) {
    if (y_->item(i)->checkState() != Qt::Checked) continue;
    ys << y_->item(i)->text();
    spec.series.push_back({y_->item(i)->text().toStdString(), x_->currentText().toStdString(), {}});
  }
  spec.yLabel = ys.join(", ").toStdString();
  spec.title = title_->text().isEmpty()
                   ? tr("%1 against %2").arg(ys.join(", "), x_->currentText()).toStdString()
                   : title_->text().toStdString();
  return spec;
}

}  // namespace ergon::editor
