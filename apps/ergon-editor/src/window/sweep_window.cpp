#include "window/sweep_window.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProcess>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QStandardItemModel>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ergon/base/display.h"
#include "ergon/base/error.h"
#include "ergon/sim/visual_link.h"
#include "ergon/sweep/csv_compare.h"
#include "plot/qcustomplot_header.h"
#include "run/visual_coupling.h"

namespace ergon::editor {

namespace {

// The role that holds a cell's summary row (0-based), for going back from a sorted row.
constexpr int kRowRole = Qt::UserRole + 1;

// The gradient of the curves and the colour bar: low values blue, high values red.
QCPColorGradient curveGradient() {
  return QCPColorGradient(QCPColorGradient::gpJet);
}

}  // namespace

SweepWindow::SweepWindow(sweep::SweepSummary summary, QString script, QWidget* parent)
    : QWidget(parent), summary_(std::move(summary)), script_(std::move(script)) {
  setWindowTitle(tr("Sweep %1").arg(QString::fromStdString(summary_.dir)));

  // The choices: the parameter that colours the curves, the column plotted.
  colourBy_ = new QComboBox(this);
  for (const auto& name : summary_.varied)
    colourBy_->addItem(QString::fromStdString(name));
  column_ = new QComboBox(this);
  auto* replay = new QPushButton(tr("Replay selected in 3D"), this);
  auto* compare = new QPushButton(tr("Compare two selected"), this);
  auto* choices = new QHBoxLayout;
  choices->addWidget(new QLabel(tr("Colour by"), this));
  choices->addWidget(colourBy_);
  choices->addWidget(new QLabel(tr("Plot"), this));
  choices->addWidget(column_);
  choices->addStretch();
  choices->addWidget(replay);
  choices->addWidget(compare);

  // The summary, sortable (numbers as numbers).
  model_ = new QStandardItemModel(this);
  sorted_ = new QSortFilterProxyModel(this);
  sorted_->setSourceModel(model_);
  sorted_->setSortRole(Qt::UserRole);
  table_ = new QTableView(this);
  table_->setModel(sorted_);
  table_->setSortingEnabled(true);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  fillTable();
  table_->sortByColumn(0, Qt::AscendingOrder);

  // The overlay and its colour bar; the metrics under it.
  plot_ = new QCustomPlot(this);
  plot_->setMinimumSize(420, 300);
  colourScale_ = new QCPColorScale(plot_);
  plot_->plotLayout()->addElement(0, 1, colourScale_);
  colourScale_->setGradient(curveGradient());
  metrics_ = new QPlainTextEdit(this);
  metrics_->setReadOnly(true);
  metrics_->setLineWrapMode(QPlainTextEdit::NoWrap);
  metrics_->setFont(QFont("monospace"));
  metrics_->setPlaceholderText(tr("Select two runs and press Compare"));
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  auto* right = new QWidget(this);
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->addWidget(plot_, 3);
  rightLayout->addWidget(metrics_, 1);
  auto* split = new QSplitter(this);
  split->addWidget(table_);
  split->addWidget(right);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(choices);
  layout->addWidget(split, 1);
  layout->addWidget(message_);

  // The columns a run has: those of the first run with a CSV.
  for (std::size_t r = 0; r < summary_.rows.size(); ++r)
    if (const sim::ResultTable* t = runTable(r)) {
      for (std::size_t c = 1; c < t->columns.size(); ++c)
        column_->addItem(QString::fromStdString(t->columns[c]));
      break;
    }
  connect(colourBy_, &QComboBox::currentTextChanged, this, [this] { redraw(); });
  connect(column_, &QComboBox::currentTextChanged, this, [this] { redraw(); });
  connect(replay, &QPushButton::clicked, this, [this] { replaySelected(); });
  connect(compare, &QPushButton::clicked, this, [this] { compareSelected(); });
  plot_->setInteraction(QCP::iSelectPlottables);
  connect(plot_, &QCustomPlot::plottableClick, this,
          [this](QCPAbstractPlottable* plottable, int, QMouseEvent*) {
            for (int g = 0; g < plot_->graphCount(); ++g)
              if (plot_->graph(g) == plottable) pickCurve(g);
          });
  redraw();
}

void SweepWindow::fillTable() {
  QStringList header;
  for (const auto& c : summary_.columns)
    header << QString::fromStdString(c);
  model_->setHorizontalHeaderLabels(header);
  for (std::size_t r = 0; r < summary_.rows.size(); ++r) {
    QList<QStandardItem*> cells;
    for (std::size_t c = 0; c < summary_.columns.size(); ++c) {
      auto* item = new QStandardItem(QString::fromStdString(summary_.rows[r][c]));
      const double v = summary_.number(r, c);
      // Sorted by number where there is one, by text otherwise.
      item->setData(std::isnan(v) ? QVariant(item->text()) : QVariant(v), Qt::UserRole);
      item->setData(static_cast<qulonglong>(r), kRowRole);
      cells << item;
    }
    model_->appendRow(cells);
  }
}

const sim::ResultTable* SweepWindow::runTable(std::size_t row) {
  if (auto it = tables_.find(row); it != tables_.end()) return &it->second;
  try {
    if (!summary_.hasRun(row)) return nullptr;
    return &tables_.emplace(row, summary_.runTable(row)).first->second;
  } catch (const Error& e) {
    message_->setText(QString::fromStdString(e.what()));
    return nullptr;
  }
}

void SweepWindow::setColouring(const QString& name) {
  colourBy_->setCurrentText(name);
  redraw();
}

void SweepWindow::setPlottedColumn(const QString& column) {
  column_->setCurrentText(column);
  redraw();
}

void SweepWindow::redraw() {
  plot_->clearGraphs();
  graphRuns_.clear();
  const int by = summary_.column(colourBy_->currentText().toStdString());
  const std::string name = column_->currentText().toStdString();
  // The range of the colouring parameter over the runs.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t r = 0; r < summary_.rows.size() && by >= 0; ++r) {
    const double v = summary_.number(r, static_cast<std::size_t>(by));
    if (std::isnan(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(lo <= hi)) {  // no values: one colour
    lo = 0.0;
    hi = 1.0;
  }
  const QCPRange range(lo, hi > lo ? hi : lo + 1.0);
  colourScale_->setDataRange(range);
  colourScale_->axis()->setLabel(colourBy_->currentText());
  QCPColorGradient gradient = curveGradient();  // color() is not const

  // One curve per run that has the column, in its parameter's colour; of a large sweep every
  // stride-th run, so that the runs read and drawn stay at most kMaxCurves.
  const std::size_t runs = summary_.rows.size();
  const std::size_t stride = runs > kMaxCurves ? (runs + kMaxCurves - 1) / kMaxCurves : 1;
  if (stride > 1)
    message_->setText(tr("Plotting one run in %1 of the %2 runs (at most %3 curves); the "
                         "table has them all.")
                          .arg(stride)
                          .arg(runs)
                          .arg(kMaxCurves));
  for (std::size_t r = 0; r < runs; r += stride) {
    const sim::ResultTable* t = runTable(r);
    if (!t) continue;
    const auto c = std::find(t->columns.begin(), t->columns.end(), name);
    if (c == t->columns.end()) continue;
    const auto k = static_cast<std::size_t>(c - t->columns.begin());
    QVector<double> x, y;
    for (const auto& row : t->rows) {
      x << row[0];
      y << row[k];
    }
    QCPGraph* graph = plot_->addGraph();
    graph->setData(x, y, true);
    graph->setName(tr("run %1").arg(QString::fromStdString(summary_.rows[r][0])));
    const double v = by >= 0 ? summary_.number(r, static_cast<std::size_t>(by)) : lo;
    graph->setPen(QPen(QColor::fromRgb(gradient.color(v, range)), 1.5));
    graphRuns_.push_back(r);
  }
  plot_->xAxis->setLabel("t [s]");
  plot_->yAxis->setLabel(QString::fromStdString(name));
  plot_->rescaleAxes();
  plot_->replot();
}

std::vector<std::size_t> SweepWindow::selectedRuns() const {
  std::vector<std::size_t> rows;
  for (const QModelIndex& i : table_->selectionModel()->selectedRows())
    rows.push_back(i.data(kRowRole).toULongLong());
  std::sort(rows.begin(), rows.end());
  return rows;
}

void SweepWindow::selectRuns(const std::vector<std::size_t>& rows) {
  table_->clearSelection();
  for (std::size_t r : rows) {
    const QModelIndex index = sorted_->mapFromSource(model_->index(static_cast<int>(r), 0));
    table_->selectionModel()->select(index,
                                     QItemSelectionModel::Select | QItemSelectionModel::Rows);
  }
}

QString SweepWindow::compareSelected() {
  const std::vector<std::size_t> runs = selectedRuns();
  if (runs.size() < 2) {
    metrics_->setPlainText(tr("Select two runs to compare."));
    return metrics_->toPlainText();
  }
  const sim::ResultTable* a = runTable(runs[0]);
  const sim::ResultTable* b = runTable(runs[1]);
  if (!a || !b) {
    metrics_->setPlainText(
        tr("A run without a CSV file (refused before it ran) has nothing to "
           "compare."));
    return metrics_->toPlainText();
  }
  // The tip path when both runs have px, py, pz (ergon compare --path px,py,pz).
  const std::vector<std::string> tip = {"px", "py", "pz"};
  auto has = [&](const sim::ResultTable& t) {
    return std::all_of(tip.begin(), tip.end(), [&](const std::string& n) {
      return std::find(t.columns.begin(), t.columns.end(), n) != t.columns.end();
    });
  };
  try {
    const sweep::Comparison c =
        sweep::compareTables(*a, *b, {}, has(*a) && has(*b) ? tip : std::vector<std::string>{});
    metrics_->setPlainText(tr("run %1 against run %2\n")
                               .arg(QString::fromStdString(summary_.rows[runs[1]][0]),
                                    QString::fromStdString(summary_.rows[runs[0]][0])) +
                           QString::fromStdString(sweep::comparisonText(c)));
  } catch (const Error& e) {
    metrics_->setPlainText(QString::fromStdString(e.what()));
  }
  return metrics_->toPlainText();
}

QStringList SweepWindow::replayArguments() {
  if (script_.isEmpty()) return {};
  const std::vector<std::size_t> runs = selectedRuns();
  QStringList files;
  for (std::size_t r : runs) {
    if (summary_.hdf5.empty()) {
      if (summary_.hasRun(r)) files << QString::fromStdString(summary_.runFile(r));
      continue;
    }
    // A run of sweep.h5 as the CSV ergon-visual reads, in the temporary directory.
    const sim::ResultTable* table = runTable(r);
    if (!table) continue;
    const QString csv = QDir(QDir::tempPath())
                            .filePath(QString("ergon-sweep-%1-run-%2.csv")
                                          .arg(QCoreApplication::applicationPid())
                                          .arg(QString::fromStdString(summary_.rows[r][0])));
    try {
      sim::writeCsv(*table, csv.toStdString());
    } catch (const Error& e) {
      message_->setText(QString::fromStdString(e.what()));
      return {};
    }
    files << csv;
  }
  if (files.isEmpty()) return {};
  QStringList arguments{script_, "--replay"};
  arguments << files;
  const std::string root = sim::visualMeshRoot(script_.toStdString());
  if (!root.empty()) arguments << "--mesh-root" << QString::fromStdString(root);
  return arguments;
}

bool SweepWindow::replaySelected() {
  auto fail = [this](const QString& text) {
    message_->setText(text);
    return false;
  };
  if (script_.isEmpty())
    return fail(tr("No visual script: open the sweep's model (with its ipc block) first."));
  const QStringList arguments = replayArguments();
  if (arguments.isEmpty()) return fail(tr("Select the runs to replay (with their CSV files)."));
  if (!ergon::displayAvailable()) return fail(tr("Replay in the 3D view needs a display."));
  const QString program = QString::fromStdString(editorVisualLaunch().program);
  if (!QProcess::startDetached(program, arguments)) return fail(tr("Cannot start %1").arg(program));
  message_->setText(tr("Replaying %1 runs in %2").arg(selectedRuns().size()).arg(program));
  return true;
}

bool SweepWindow::pickCurve(int graph) {
  if (graph < 0 || graph >= static_cast<int>(graphRuns_.size())) return false;
  selectRuns({graphRuns_[static_cast<std::size_t>(graph)]});
  return replaySelected();
}

QString SweepWindow::message() const {
  return message_->text();
}

}  // namespace ergon::editor
