#pragma once
// A plot of run results (QCustomPlot): the series of a model::PlotSpec for each of several
// named runs overlaid, one y axis per unit, zoom and pan with the mouse, a cursor readout,
// export as PNG, SVG and CSV, CSV to the clipboard. The same code draws the editor's plots
// and the offscreen figures.
//
// Interface agreed between the plot part and the main window; the plot part owns the
// implementation (apps/ergon-editor/src/plot/).

#include <QPointF>
#include <QString>
#include <QWidget>
#include <map>
#include <memory>
#include <string>

#include "ergon/model/document.h"
#include "ergon/sim/simulation.h"

class QCustomPlot;

namespace ergon::editor {

/// A finished (or failed, partial) run shown in plots.
struct NamedRun {
  QString name;  ///< "run 1", "run 2 (rtol 1e-9)", ...
  std::shared_ptr<const sim::ResultTable> table;
};

class PlotWidget : public QWidget {
  Q_OBJECT
 public:
  explicit PlotWidget(QWidget* parent = nullptr);
  ~PlotWidget() override;

  void setSpec(const model::PlotSpec& spec);
  const model::PlotSpec& spec() const;
  /// Units of result columns ("x" -> "m", "mass.f" -> "m/s"): the series get one y axis per
  /// unit (the first on the left, the others on the right), each titled with its series and
  /// unit. Columns without a unit share the first axis.
  void setUnits(const std::map<std::string, std::string>& units);
  /// The y axes drawn, left to right: their titles (tests).
  QStringList valueAxisLabels() const;
  /// The index among valueAxisLabels() of the axis graph `index` is drawn against.
  int valueAxisOf(int index) const;
  /// Adds a run's curves (one per series; a column missing from the run is skipped with a
  /// note in notes()). Runs stay overlaid until clearRuns().
  void addRun(const NamedRun& run);
  void clearRuns();
  /// Hides or shows run `name`'s curves in this plot (the context menu's "Show run N"
  /// entries): a hidden run is not drawn, not in the legend, the readout or the CSV, and the
  /// view fits what is drawn. Runs are not saved, so neither is this.
  void setRunShown(const QString& name, bool shown);
  bool runShown(const QString& name) const;
  /// The runs overlaid, in run order.
  QStringList runNames() const;
  /// A marker at every sample of every curve (the context menu's "Markers at samples"; off
  /// by default).
  void setMarkers(bool on);
  bool markers() const;
  /// Whether graph `index` is drawn, and with markers (tests).
  bool graphShown(int index) const;
  bool graphHasMarkers(int index) const;
  /// Draws rows [firstRow, end) of run `name`'s table, which has grown since addRun (a run
  /// streaming its rows).
  void appendRows(const QString& name, std::size_t firstRow);
  /// Redraws run `name` whole, now that its table is complete.
  void finishRun(const QString& name);
  int graphCount() const;
  /// The (x, y) data of graph `index`, in drawing order (tests check the plotted series).
  std::vector<std::pair<double, double>> graphData(int index) const;
  QStringList notes() const;
  /// The text shown in the middle of the plot ("" when none): that no run is there yet, or
  /// which columns the runs lack (the notes).
  QString message() const;

  bool exportPng(const QString& file, int width, int height, QString* error = nullptr);
  bool exportSvg(const QString& file, int width, int height, QString* error = nullptr);
  /// The plotted series as CSV: one block of columns per graph, numbers with 17
  /// significant digits (they read back exactly).
  bool exportCsv(const QString& file, QString* error = nullptr);
  QString csv() const;
  /// Copies csv() to the clipboard (Ctrl+Shift+C on the plot, and its context menu).
  void copyCsv() const;

  /// The cursor readout for the mouse at `pixel` (coordinates in customPlot()): x, then each
  /// graph's y nearest there; the readout label shows it as the mouse moves.
  QString readoutAt(QPointF pixel) const;
  /// The text the readout label shows now.
  QString readout() const;
  /// The QCustomPlot drawing (for actions the window adds, and tests).
  QCustomPlot* customPlot() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Draws every plot of `document` over `runs` offscreen and writes DIR/<plot name>.png;
/// returns the files written. Throws nothing: failures go to `error` and return false.
/// Needs a QApplication (without a display: QT_QPA_PLATFORM=offscreen); GUI thread only.
bool exportFigures(const model::Component& document, const std::vector<NamedRun>& runs,
                   const QString& dir, QStringList* written, QString* error);

}  // namespace ergon::editor
