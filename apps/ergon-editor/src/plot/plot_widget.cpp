#include "plot/plot_widget.h"

#include <algorithm>
#include <set>

#include <QAction>
#include <QClipboard>
#include <QGuiApplication>
#include <QLabel>
#include <QMouseEvent>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include "plot/qcustomplot_header.h"

#include "plot/cursor_readout.h"
#include "plot/plot_data.h"
#include "plot/plot_export.h"
#include "plot/plot_style.h"

namespace ergon::editor {

namespace {

// Result columns of one drawn graph (for the CSV header).
struct GraphColumns {
  QString xColumn;
  QString yColumn;
  int run = -1;  ///< index of the run it draws
  int x = -1;    ///< column indices in the run's table
  int y = -1;
};

// Index of `name` in `columns`, -1 when absent.
int columnIndex(const std::vector<std::string>& columns, const std::string& name) {
  auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

// Legend text of a series: its label, or its column name.
QString seriesLabel(const model::PlotSeries& series) {
  return QString::fromStdString(series.label.empty() ? series.y : series.label);
}

}  // namespace

struct PlotWidget::Impl {
  QCustomPlot* plot = nullptr;
  QLabel* readout = nullptr;
  QCPTextElement* title = nullptr;
  QCPItemText* message = nullptr;  ///< in the middle of the axes: no run yet, missing columns
  model::PlotSpec spec;
  std::vector<NamedRun> runs;
  QStringList notes;
  std::vector<GraphColumns> columns;         ///< one per plottable, in drawing order
  std::map<std::string, std::string> units;  ///< of result columns
  /// The y axes by unit, left to right: plot->yAxis first, then yAxis2, then added ones.
  std::vector<std::pair<std::string, QCPAxis*>> valueAxes;
  std::set<QString> hidden;  ///< names of the runs not drawn in this plot
  bool markers = false;      ///< a marker at every sample (QCPScatterStyle)
  QAction* markersAction = nullptr;
  QAction* runsSeparator = nullptr;
  std::vector<QAction*> runActions;  ///< "Show run N", one per run, checkable

  void rebuild();
  void resetAxes();
  /// The y axis of a series whose y is `column` (made when its unit has none yet).
  QCPAxis* axisFor(const std::string& column);
  std::string unitOf(const std::string& column) const;
  void fitView();
  void addCurves(const NamedRun& run, int runIndex);
  void updateLabels();
  /// Shows or hides each plottable by its run, its markers as set (after new curves).
  void applyVisibility();
  /// The context menu's "Show run N" entries, one per run, checked when the run is drawn.
  void updateRunActions(PlotWidget* widget);
};

// Redraws every run's curves from scratch (after a new spec).
void PlotWidget::Impl::rebuild() {
  plot->clearPlottables();
  resetAxes();
  columns.clear();
  notes.clear();
  for (size_t r = 0; r < runs.size(); ++r)
    addCurves(runs[r], static_cast<int>(r));
  applyVisibility();
  updateLabels();
  fitView();
}

void PlotWidget::Impl::applyVisibility() {
  // A hidden run's curves are neither drawn nor in the legend; every curve of a plot with
  // markers gets a small circle at each sample.
  const QCPScatterStyle scatter = markers ? QCPScatterStyle(QCPScatterStyle::ssCircle, 5.0)
                                          : QCPScatterStyle(QCPScatterStyle::ssNone);
  for (int i = 0; i < plot->plottableCount(); ++i) {
    const auto k = static_cast<size_t>(i);
    QCPAbstractPlottable* p = plot->plottable(i);
    const bool shown = k >= columns.size() || columns[k].run < 0 ||
                       hidden.count(runs[static_cast<size_t>(columns[k].run)].name) == 0;
    p->setVisible(shown);
    if (shown)
      p->addToLegend();
    else
      p->removeFromLegend();
    if (auto* graph = qobject_cast<QCPGraph*>(p)) graph->setScatterStyle(scatter);
    if (auto* curve = qobject_cast<QCPCurve*>(p)) curve->setScatterStyle(scatter);
  }
}

void PlotWidget::Impl::updateRunActions(PlotWidget* widget) {
  // Made anew: one entry per run, in run order, after the separator.
  for (QAction* a : runActions) {
    plot->removeAction(a);
    a->deleteLater();
  }
  runActions.clear();
  for (const NamedRun& run : runs) {
    auto* show = new QAction(PlotWidget::tr("Show %1").arg(run.name), plot);
    show->setObjectName(QStringLiteral("showRun"));
    show->setData(run.name);
    show->setCheckable(true);
    show->setChecked(hidden.count(run.name) == 0);
    const QString name = run.name;
    QObject::connect(show, &QAction::toggled, widget,
                     [widget, name](bool on) { widget->setRunShown(name, on); });
    plot->addAction(show);
    runActions.push_back(show);
  }
  runsSeparator->setVisible(!runs.empty());
}

// Back to the one y axis on the left (the others go with their curves).
void PlotWidget::Impl::resetAxes() {
  for (size_t i = 2; i < valueAxes.size(); ++i)
    plot->axisRect()->removeAxis(valueAxes[i].second);
  plot->yAxis2->setVisible(false);
  plot->yAxis2->setLabel({});
  valueAxes.clear();
}

std::string PlotWidget::Impl::unitOf(const std::string& column) const {
  auto found = units.find(column);
  // An entry of a vector or matrix output ("xC[2]") has the unit of the whole.
  const size_t open = column.rfind('[');
  if (found == units.end() && open != std::string::npos && column.back() == ']')
    found = units.find(column.substr(0, open));
  return found == units.end() ? std::string() : found->second;
}

QCPAxis* PlotWidget::Impl::axisFor(const std::string& column) {
  // The axis of the column's unit; no unit: the first axis.
  const std::string unit = unitOf(column);
  if (valueAxes.empty()) valueAxes.emplace_back(unit, plot->yAxis);
  if (unit.empty()) return valueAxes.front().second;
  for (const auto& [u, axis] : valueAxes)
    if (u == unit) return axis;
  if (valueAxes.front().first.empty() && valueAxes.size() == 1 && plot->plottableCount() == 0) {
    valueAxes.front().first = unit;
    return plot->yAxis;
  }
  // A new unit: the right axis, then more on the right; the grid stays the first axis's.
  QCPAxis* axis =
      valueAxes.size() == 1 ? plot->yAxis2 : plot->axisRect()->addAxis(QCPAxis::atRight);
  axis->setVisible(true);
  axis->setTickLabels(true);
  axis->grid()->setVisible(false);
  valueAxes.emplace_back(unit, axis);
  QList<QCPAxis*> vertical;
  for (const auto& entry : valueAxes)
    vertical << entry.second;
  plot->axisRect()->setRangeDragAxes({plot->xAxis}, vertical);
  plot->axisRect()->setRangeZoomAxes({plot->xAxis}, vertical);
  return axis;
}

// Shows every curve drawn, with a little room above and below.
void PlotWidget::Impl::fitView() {
  plot->rescaleAxes(true);
  if (plot->plottableCount() > 0)
    for (const auto& entry : valueAxes)
      entry.second->scaleRange(1.05, entry.second->range().center());
  plot->replot();
}

// One curve per series of the spec for `run`: a graph when x increases (time), a curve in
// row order otherwise (one output against another).
void PlotWidget::Impl::addCurves(const NamedRun& run, int runIndex) {
  for (size_t s = 0; s < spec.series.size(); ++s) {
    const model::PlotSeries& series = spec.series[s];
    std::string missing;
    const auto points = run.table ? seriesPoints(*run.table, series, &missing) : std::nullopt;
    if (!points) {
      notes << QStringLiteral("%1: no column \"%2\"; series \"%3\" skipped")
                   .arg(run.name, QString::fromStdString(run.table ? missing : series.y),
                        seriesLabel(series));
      continue;
    }

    // Split the points into keys and values.
    QVector<double> keys, values;
    keys.reserve(static_cast<int>(points->size()));
    values.reserve(static_cast<int>(points->size()));
    for (const auto& [x, y] : *points) {
      keys << x;
      values << y;
    }
    // (a table still growing is drawn against t as a graph; a run's end redraws it whole)
    const bool increasing = std::is_sorted(keys.begin(), keys.end());

    // The plottable, its pen and legend text.
    QCPAbstractPlottable* plottable = nullptr;
    QCPAxis* valueAxis = axisFor(series.y);
    if (increasing) {
      QCPGraph* graph = plot->addGraph(plot->xAxis, valueAxis);
      graph->setData(keys, values, true);
      plottable = graph;
    } else {
      auto* curve = new QCPCurve(plot->xAxis, valueAxis);
      curve->setData(keys, values);
      plottable = curve;
    }
    plottable->setPen(seriesPen(static_cast<int>(s), runIndex));
    plottable->setName(seriesLabel(series) + QStringLiteral(" \u2014 ") + run.name);
    columns.push_back({QString::fromStdString(series.x), QString::fromStdString(series.y), runIndex,
                       columnIndex(run.table->columns, series.x),
                       columnIndex(run.table->columns, series.y)});
  }
}

// Title, axis titles (the spec's, or the column names) and the legend.
void PlotWidget::Impl::updateLabels() {
  const QString titleText = QString::fromStdString(spec.title);
  if (!titleText.isEmpty() && !title) {
    plot->plotLayout()->insertRow(0);
    title = new QCPTextElement(plot, titleText, QFont(plot->font().family(), 11, QFont::Bold));
    plot->plotLayout()->addElement(0, 0, title);
  } else if (titleText.isEmpty() && title) {
    plot->plotLayout()->remove(title);
    plot->plotLayout()->simplify();
    title = nullptr;
  }
  if (title) title->setText(titleText);

  QString xLabel = QString::fromStdString(spec.xLabel);
  if (xLabel.isEmpty() && !spec.series.empty()) xLabel = QString::fromStdString(spec.series[0].x);
  QString yLabel = QString::fromStdString(spec.yLabel);
  if (yLabel.isEmpty() && spec.series.size() == 1) yLabel = seriesLabel(spec.series[0]);
  plot->xAxis->setLabel(xLabel);
  plot->yAxis->setLabel(yLabel);
  // Several units: each axis titled with its series and its unit.
  if (valueAxes.size() > 1) {
    for (const auto& [unit, axis] : valueAxes) {
      QStringList names;
      for (const model::PlotSeries& series : spec.series) {
        const std::string u = unitOf(series.y);
        const bool here = u == unit || (u.empty() && axis == plot->yAxis);
        if (here && !names.contains(seriesLabel(series))) names << seriesLabel(series);
      }
      QString text = names.join(QStringLiteral(", "));
      if (!unit.empty()) text += QStringLiteral(" [%1]").arg(QString::fromStdString(unit));
      axis->setLabel(text);
    }
  }
  // Legend below the plot: a row per run, a column per series (at most four).
  plot->legend->setWrap(std::clamp(static_cast<int>(spec.series.size()), 1, 4));
  plot->legend->setFillOrder(QCPLegend::foColumnsFirst, true);
  plot->legend->setVisible(plot->plottableCount() > 0);

  // What the plot lacks, written where the curves would be.
  QString text;
  if (runs.empty() && !spec.series.empty()) text = QStringLiteral("No run yet: Model > Run (F5)");
  if (!notes.isEmpty())
    text =
        notes.join('\n') + QStringLiteral(
                               "\nThe run did not record it: declare it as an output, or run again "
                               "(runs record what the open plots show).");
  message->setText(text);
  message->setVisible(!text.isEmpty());
}

PlotWidget::PlotWidget(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  // The drawing above the readout line.
  impl_->plot = new QCustomPlot(this);
  impl_->plot->setMinimumSize(200, 150);
  impl_->readout = new QLabel(this);
  impl_->readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(impl_->plot, 1);
  layout->addWidget(impl_->readout);

  // Zoom with the wheel, pan by dragging, double-click to see everything again.
  QCustomPlot* plot = impl_->plot;
  plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot->axisRect()->setRangeDrag(Qt::Horizontal | Qt::Vertical);
  plot->axisRect()->setRangeZoom(Qt::Horizontal | Qt::Vertical);
  plot->legend->setVisible(false);

  // The legend goes below the axes (never over the curves), as small as its entries.
  plot->axisRect()->insetLayout()->take(plot->legend);
  plot->plotLayout()->addElement(1, 0, plot->legend);
  plot->plotLayout()->setRowStretchFactor(1, 0.001);
  plot->legend->setBorderPen(Qt::NoPen);
  impl_->message = new QCPItemText(plot);
  impl_->message->position->setType(QCPItemPosition::ptAxisRectRatio);
  impl_->message->position->setCoords(0.5, 0.5);
  impl_->message->setPositionAlignment(Qt::AlignCenter);
  impl_->message->setTextAlignment(Qt::AlignCenter);
  impl_->message->setColor(QColor(150, 40, 0));
  impl_->message->setClipToAxisRect(false);
  impl_->updateLabels();
  connect(plot, &QCustomPlot::mouseDoubleClick, this, [this](QMouseEvent*) { impl_->fitView(); });

  // Copy as CSV, from the plot's context menu or Ctrl+Shift+C (Ctrl+C copies the diagram's
  // selection).
  auto* copy = new QAction(tr("Copy as CSV"), plot);
  copy->setObjectName(QStringLiteral("copyCsv"));
  copy->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+C")));
  copy->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  connect(copy, &QAction::triggered, this, &PlotWidget::copyCsv);
  plot->addAction(copy);
  plot->setContextMenuPolicy(Qt::ActionsContextMenu);

  // Markers at the samples (off by default), then a "Show run N" entry per run.
  impl_->markersAction = new QAction(tr("Markers at samples"), plot);
  impl_->markersAction->setObjectName(QStringLiteral("markers"));
  impl_->markersAction->setCheckable(true);
  connect(impl_->markersAction, &QAction::toggled, this, &PlotWidget::setMarkers);
  plot->addAction(impl_->markersAction);
  impl_->runsSeparator = new QAction(plot);
  impl_->runsSeparator->setSeparator(true);
  impl_->runsSeparator->setVisible(false);
  plot->addAction(impl_->runsSeparator);

  // The readout follows the mouse.
  connect(plot, &QCustomPlot::mouseMove, this, [this](QMouseEvent* event) {
    impl_->readout->setText(readoutText(*impl_->plot, event->localPos()));
  });
}

PlotWidget::~PlotWidget() = default;

void PlotWidget::setSpec(const model::PlotSpec& spec) {
  impl_->spec = spec;
  impl_->rebuild();
}

void PlotWidget::setUnits(const std::map<std::string, std::string>& units) {
  if (units == impl_->units) return;
  impl_->units = units;
  impl_->rebuild();
}

QStringList PlotWidget::valueAxisLabels() const {
  QStringList labels;
  for (const auto& entry : impl_->valueAxes)
    labels << entry.second->label();
  if (labels.isEmpty()) labels << impl_->plot->yAxis->label();
  return labels;
}

int PlotWidget::valueAxisOf(int index) const {
  if (index < 0 || index >= impl_->plot->plottableCount()) return -1;
  const QCPAxis* axis = impl_->plot->plottable(index)->valueAxis();
  for (size_t i = 0; i < impl_->valueAxes.size(); ++i)
    if (impl_->valueAxes[i].second == axis) return static_cast<int>(i);
  return -1;
}

const model::PlotSpec& PlotWidget::spec() const {
  return impl_->spec;
}

void PlotWidget::addRun(const NamedRun& run) {
  // The new run's curves go on top of the others; the view shows them all.
  impl_->runs.push_back(run);
  impl_->addCurves(run, static_cast<int>(impl_->runs.size()) - 1);
  impl_->applyVisibility();
  impl_->updateRunActions(this);
  impl_->updateLabels();
  impl_->fitView();
}

void PlotWidget::clearRuns() {
  impl_->runs.clear();
  impl_->hidden.clear();
  impl_->rebuild();
  impl_->updateRunActions(this);
  impl_->readout->clear();
}

void PlotWidget::setRunShown(const QString& name, bool shown) {
  // Only runs of this plot; the view fits what is drawn.
  const bool known = std::any_of(impl_->runs.begin(), impl_->runs.end(),
                                 [&](const NamedRun& r) { return r.name == name; });
  if (!known || shown == runShown(name)) return;
  if (shown)
    impl_->hidden.erase(name);
  else
    impl_->hidden.insert(name);
  for (QAction* a : impl_->runActions)
    if (a->data().toString() == name) {
      const QSignalBlocker quiet(a);
      a->setChecked(shown);
    }
  impl_->applyVisibility();
  impl_->updateLabels();
  impl_->fitView();
}

bool PlotWidget::runShown(const QString& name) const {
  return impl_->hidden.count(name) == 0;
}

QStringList PlotWidget::runNames() const {
  QStringList names;
  for (const NamedRun& run : impl_->runs)
    names << run.name;
  return names;
}

void PlotWidget::setMarkers(bool on) {
  if (on == impl_->markers) return;
  impl_->markers = on;
  {
    const QSignalBlocker quiet(impl_->markersAction);
    impl_->markersAction->setChecked(on);
  }
  impl_->applyVisibility();
  impl_->plot->replot();
}

bool PlotWidget::markers() const {
  return impl_->markers;
}

bool PlotWidget::graphShown(int index) const {
  if (index < 0 || index >= impl_->plot->plottableCount()) return false;
  return impl_->plot->plottable(index)->visible();
}

bool PlotWidget::graphHasMarkers(int index) const {
  if (index < 0 || index >= impl_->plot->plottableCount()) return false;
  QCPAbstractPlottable* p = impl_->plot->plottable(index);
  if (auto* graph = qobject_cast<QCPGraph*>(p)) return !graph->scatterStyle().isNone();
  if (auto* curve = qobject_cast<QCPCurve*>(p)) return !curve->scatterStyle().isNone();
  return false;
}

void PlotWidget::appendRows(const QString& name, std::size_t firstRow) {
  // The plottables of that run get the new rows' points.
  for (size_t r = 0; r < impl_->runs.size(); ++r) {
    const NamedRun& run = impl_->runs[r];
    if (run.name != name || !run.table) continue;
    const auto& rows = run.table->rows;
    for (int i = 0; i < impl_->plot->plottableCount(); ++i) {
      const auto k = static_cast<size_t>(i);
      if (k >= impl_->columns.size() || impl_->columns[k].run != static_cast<int>(r)) continue;
      const GraphColumns& c = impl_->columns[k];
      if (c.x < 0 || c.y < 0) continue;
      QVector<double> keys, values;
      for (size_t row = firstRow; row < rows.size(); ++row) {
        keys << rows[row][static_cast<size_t>(c.x)];
        values << rows[row][static_cast<size_t>(c.y)];
      }
      if (auto* graph = qobject_cast<QCPGraph*>(impl_->plot->plottable(i))) {
        graph->addData(keys, values, true);
      } else if (auto* curve = qobject_cast<QCPCurve*>(impl_->plot->plottable(i))) {
        QVector<double> order;
        for (size_t row = firstRow; row < rows.size(); ++row)
          order << static_cast<double>(row);
        curve->addData(order, keys, values, true);
      }
    }
  }
  impl_->updateLabels();
  impl_->fitView();
}

void PlotWidget::finishRun(const QString& name) {
  (void)name;
  impl_->rebuild();
}

int PlotWidget::graphCount() const {
  return impl_->plot->plottableCount();
}

std::vector<std::pair<double, double>> PlotWidget::graphData(int index) const {
  if (index < 0 || index >= impl_->plot->plottableCount()) return {};
  return plottablePoints(impl_->plot->plottable(index));
}

QStringList PlotWidget::notes() const {
  return impl_->notes;
}

QString PlotWidget::message() const {
  return impl_->message->visible() ? impl_->message->text() : QString();
}

bool PlotWidget::exportPng(const QString& file, int width, int height, QString* error) {
  return writePlotPng(*impl_->plot, file, width, height, error);
}

bool PlotWidget::exportSvg(const QString& file, int width, int height, QString* error) {
  return writePlotSvg(*impl_->plot, file, width, height, error);
}

QString PlotWidget::csv() const {
  // Each plottable's name, columns and points (plottables added from outside through
  // customPlot() have no result columns: "x", "y").
  std::vector<CsvGraph> graphs;
  for (int i = 0; i < impl_->plot->plottableCount(); ++i) {
    const auto k = static_cast<size_t>(i);
    if (!impl_->plot->plottable(i)->visible()) continue;  // a hidden run's
    const GraphColumns cols = k < impl_->columns.size()
                                  ? impl_->columns[k]
                                  : GraphColumns{QStringLiteral("x"), QStringLiteral("y")};
    graphs.push_back({impl_->plot->plottable(i)->name(), cols.xColumn, cols.yColumn, graphData(i)});
  }
  return QString::fromStdString(csvText(graphs));
}

bool PlotWidget::exportCsv(const QString& file, QString* error) {
  return writeTextFile(file, csv().toStdString(), error);
}

void PlotWidget::copyCsv() const {
  QGuiApplication::clipboard()->setText(csv());
}

QString PlotWidget::readoutAt(QPointF pixel) const {
  return readoutText(*impl_->plot, pixel);
}

QString PlotWidget::readout() const {
  return impl_->readout->text();
}

QCustomPlot* PlotWidget::customPlot() const {
  return impl_->plot;
}

}  // namespace ergon::editor
