#pragma once
// The results of one document: a tab per plot (one PlotWidget per PlotSpec of the document,
// then the plots made with "New plot"), every finished run overlaid by name.

#include <QWidget>
#include <map>
#include <string>
#include <vector>

#include "ergon/model/document.h"
#include "plot/plot_widget.h"

class QTabWidget;

namespace ergon::editor {

class PlotArea : public QWidget {
  Q_OBJECT
 public:
  explicit PlotArea(QWidget* parent = nullptr);

  /// The document's plots (replacing the previous ones; user plots stay). Runs are redrawn.
  void setModelPlots(const std::vector<model::PlotSpec>& plots);
  /// Units of result columns (the declared outputs'): every plot draws one y axis per unit.
  void setUnits(const std::map<std::string, std::string>& units);
  /// The model's declared outputs' names: the automatic plot of a first run draws those.
  void setOutputNames(const std::vector<std::string>& names) { outputNames_ = names; }
  /// Adds a plot of the user's ("New plot"); runs so far are drawn on it.
  PlotWidget* addPlot(const model::PlotSpec& spec);
  /// Overlays a finished run on every plot. When there is no plot at all, a plot of every
  /// column against t is made first.
  void addRun(const NamedRun& run);
  void clearRuns();
  /// Drops every run but the last from the plots (the "Clear old runs" button): their
  /// tables are freed unless held elsewhere.
  void keepLastRun();
  /// A run's table grew: rows [firstRow, end) of run `name` are drawn.
  void appendRows(const QString& name, std::size_t firstRow);
  /// Run `name` (added while it was going) has ended: its curves are drawn whole again.
  /// False when no run of that name is shown.
  bool finishRun(const QString& name);

  const std::vector<NamedRun>& runs() const { return runs_; }
  std::vector<PlotWidget*> plots() const;
  /// The plot named `name` (PlotSpec::name), or null.
  PlotWidget* plot(const QString& name) const;
  /// Columns of the last run ("t" first), for "New plot".
  QStringList columns() const;
  /// Makes `plot`'s tab the current one.
  void showPlot(PlotWidget* plot);
  /// The plot of the current tab, or null.
  PlotWidget* currentPlot() const;
  /// Exports the current plot: PNG, SVG or CSV by the file's suffix. False with `error`
  /// when there is no plot, the suffix is none of those, or the file cannot be written.
  bool exportCurrent(const QString& file, QString* error);
  /// Asks for a file, then exportCurrent.
  void exportDialog();

  /// Shows the "New plot" dialog; its plot goes to plotMade (the window keeps it in the
  /// document, one undo step), or, with nobody listening, is added here.
  void newPlotDialog();

 Q_SIGNALS:
  void plotMade(const ergon::model::PlotSpec& spec);

 private:
  struct Entry {
    PlotWidget* widget;
    bool fromModel;
  };
  void insert(const model::PlotSpec& spec, bool fromModel);

  QTabWidget* tabs_ = nullptr;
  std::vector<Entry> entries_;
  std::vector<NamedRun> runs_;
  std::map<std::string, std::string> units_;
  std::vector<std::string> outputNames_;  ///< the declared outputs (setOutputNames)
  int userPlots_ = 0;
};

}  // namespace ergon::editor
