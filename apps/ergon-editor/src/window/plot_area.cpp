#include "window/plot_area.h"

#include <algorithm>

#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QMessageBox>
#include <QMetaMethod>
#include <QPushButton>
#include <QTabWidget>
#include <QVBoxLayout>

#include "window/default_plot.h"
#include "window/new_plot_dialog.h"

namespace ergon::editor {

PlotArea::PlotArea(QWidget* parent) : QWidget(parent) {
  // Tabs of plots, "New plot" in the corner.
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  tabs_ = new QTabWidget(this);
  tabs_->setDocumentMode(true);
  auto* corner = new QWidget(tabs_);
  auto* buttons = new QHBoxLayout(corner);
  buttons->setContentsMargins(0, 0, 0, 0);
  auto* exportPlot = new QPushButton(tr("Export…"), corner);
  exportPlot->setObjectName("exportPlotButton");
  exportPlot->setToolTip(tr("Export the plot shown as PNG, SVG or CSV"));
  connect(exportPlot, &QPushButton::clicked, this, &PlotArea::exportDialog);
  auto* keepLast = new QPushButton(tr("Clear old runs"), corner);
  keepLast->setObjectName("clearOldRunsButton");
  keepLast->setToolTip(tr("Remove every run but the last from the plots (and free them)"));
  connect(keepLast, &QPushButton::clicked, this, &PlotArea::keepLastRun);
  auto* newPlot = new QPushButton(tr("New plot…"), corner);
  newPlot->setObjectName("newPlotButton");
  connect(newPlot, &QPushButton::clicked, this, &PlotArea::newPlotDialog);
  buttons->addWidget(keepLast);
  buttons->addWidget(exportPlot);
  buttons->addWidget(newPlot);
  tabs_->setCornerWidget(corner, Qt::TopRightCorner);
  layout->addWidget(tabs_);
}

void PlotArea::insert(const model::PlotSpec& spec, bool fromModel) {
  // A plot widget over every run so far; model plots before the user's.
  auto* widget = new PlotWidget(tabs_);
  widget->setUnits(units_);
  widget->setSpec(spec);
  for (const auto& run : runs_)
    widget->addRun(run);
  const QString title = QString::fromStdString(spec.title.empty() ? spec.name : spec.title);
  int at = tabs_->count();
  if (fromModel) {
    at = 0;
    for (const auto& e : entries_)
      at += e.fromModel ? 1 : 0;
  }
  tabs_->insertTab(at, widget, title);
  tabs_->setTabToolTip(at, QString::fromStdString(spec.name));
  entries_.insert(entries_.begin() + at, {widget, fromModel});
}

void PlotArea::setUnits(const std::map<std::string, std::string>& units) {
  units_ = units;
  for (const auto& e : entries_)
    e.widget->setUnits(units);
}

void PlotArea::setModelPlots(const std::vector<model::PlotSpec>& plots) {
  // Drop the model's old plots, then add the new ones in their order.
  for (size_t i = entries_.size(); i-- > 0;) {
    if (!entries_[i].fromModel) continue;
    tabs_->removeTab(static_cast<int>(i));
    entries_[i].widget->deleteLater();
    entries_.erase(entries_.begin() + static_cast<long>(i));
  }
  for (const auto& spec : plots)
    insert(spec, true);
  if (!entries_.empty()) tabs_->setCurrentIndex(0);
}

PlotWidget* PlotArea::addPlot(const model::PlotSpec& spec) {
  ++userPlots_;
  insert(spec, false);
  tabs_->setCurrentIndex(tabs_->count() - 1);
  return entries_.back().widget;
}

void PlotArea::addRun(const NamedRun& run) {
  // A first run of a model without plots: its outputs against t.
  if (entries_.empty() && run.table && run.table->columns.size() > 1)
    insert(outputsPlot(run.table->columns, outputNames_), false);
  runs_.push_back(run);
  for (const auto& e : entries_)
    e.widget->addRun(run);
}

void PlotArea::appendRows(const QString& name, std::size_t firstRow) {
  for (const auto& e : entries_)
    e.widget->appendRows(name, firstRow);
}

bool PlotArea::finishRun(const QString& name) {
  const bool shown = std::any_of(runs_.begin(), runs_.end(),
                                 [&](const NamedRun& run) { return run.name == name; });
  if (!shown) return false;
  for (const auto& e : entries_)
    e.widget->finishRun(name);
  return true;
}

void PlotArea::clearRuns() {
  runs_.clear();
  for (const auto& e : entries_)
    e.widget->clearRuns();
}

void PlotArea::keepLastRun() {
  // The last run (a run going on keeps streaming into it) drawn alone again.
  if (runs_.size() < 2) return;
  const NamedRun last = runs_.back();
  clearRuns();
  runs_.push_back(last);
  for (const auto& e : entries_)
    e.widget->addRun(last);
}

std::vector<PlotWidget*> PlotArea::plots() const {
  std::vector<PlotWidget*> list;
  for (const auto& e : entries_)
    list.push_back(e.widget);
  return list;
}

PlotWidget* PlotArea::plot(const QString& name) const {
  for (const auto& e : entries_)
    if (QString::fromStdString(e.widget->spec().name) == name) return e.widget;
  return nullptr;
}

QStringList PlotArea::columns() const {
  QStringList list;
  if (runs_.empty() || !runs_.back().table) return {"t"};
  for (const auto& c : runs_.back().table->columns)
    list << QString::fromStdString(c);
  return list;
}

void PlotArea::showPlot(PlotWidget* plot) {
  const int index = tabs_->indexOf(plot);
  if (index >= 0) tabs_->setCurrentIndex(index);
}

PlotWidget* PlotArea::currentPlot() const {
  return qobject_cast<PlotWidget*>(tabs_->currentWidget());
}

bool PlotArea::exportCurrent(const QString& file, QString* error) {
  PlotWidget* plot = currentPlot();
  if (!plot) {
    if (error) *error = tr("there is no plot to export");
    return false;
  }
  // The format from the suffix; images at the plot's size on screen (or 900 x 600 offscreen).
  const QString suffix = QFileInfo(file).suffix().toLower();
  const int width = plot->width() > 100 ? plot->width() : 900;
  const int height = plot->height() > 100 ? plot->height() : 600;
  if (suffix == "png") return plot->exportPng(file, width, height, error);
  if (suffix == "svg") return plot->exportSvg(file, width, height, error);
  if (suffix == "csv") return plot->exportCsv(file, error);
  if (error) *error = tr("%1: export as .png, .svg or .csv").arg(file);
  return false;
}

void PlotArea::exportDialog() {
  PlotWidget* plot = currentPlot();
  if (!plot) return;
  const QString file = QFileDialog::getSaveFileName(
      this, tr("Export plot"), QString::fromStdString(plot->spec().name) + ".png",
      tr("PNG image (*.png);;SVG drawing (*.svg);;CSV data (*.csv)"));
  if (file.isEmpty()) return;
  QString error;
  if (!exportCurrent(file, &error)) QMessageBox::warning(this, tr("Export plot"), error);
}

void PlotArea::newPlotDialog() {
  NewPlotDialog dialog(columns(), QString("plot%1").arg(userPlots_ + 1), this);
  if (dialog.exec() != QDialog::Accepted || dialog.spec().series.empty()) return;
  if (isSignalConnected(QMetaMethod::fromSignal(&PlotArea::plotMade)))
    Q_EMIT plotMade(dialog.spec());
  else
    addPlot(dialog.spec());
}

}  // namespace ergon::editor
