#pragma once
// The sweep view (File > Open sweep…): a sweep directory that `ergon sweep` wrote. Its summary
// as a sortable table; one column of every run overlaid in a plot, each run's curve coloured
// by the value of a varied parameter (with a colour bar); the runs picked in the table (or a
// curve clicked) replayed together in ergon-visual (`--replay A.csv B.csv ...`: the first opaque,
// the others ghosts) and the first two compared (`ergon compare`'s metrics; the tip path when the
// runs have px, py, pz).

#include <QWidget>
#include <map>
#include <string>

#include "ergon/sim/simulation.h"
#include "ergon/sweep/sweep_summary.h"

class QCPColorScale;
class QComboBox;
class QCustomPlot;
class QLabel;
class QPlainTextEdit;
class QSortFilterProxyModel;
class QStandardItemModel;
class QTableView;

namespace ergon::editor {

class SweepWindow : public QWidget {
  Q_OBJECT

 public:
  /// The most curves the overlay draws: a larger sweep is plotted with every k-th run.
  static constexpr std::size_t kMaxCurves = 200;

  /// Shows `summary`; `script` is the visual script the runs are replayed with ("" when the
  /// current model has none: replay then says so).
  SweepWindow(sweep::SweepSummary summary, QString script, QWidget* parent = nullptr);

  /// Colours the curves by varied parameter `name` and plots run column `column`.
  void setColouring(const QString& name);
  void setPlottedColumn(const QString& column);
  /// The runs (rows of the summary, 0-based) selected in the table, in the order picked.
  std::vector<std::size_t> selectedRuns() const;
  /// Selects these rows of the summary in the table (as a click and Ctrl+clicks would).
  void selectRuns(const std::vector<std::size_t>& rows);
  /// The metrics of the first two selected runs, shown below the plot (and returned).
  QString compareSelected();
  /// ergon-visual's arguments for replaying the selected runs (empty with no script or run);
  /// the runs of a sweep.h5 are written as CSV files in the temporary directory first.
  QStringList replayArguments();
  /// Starts ergon-visual on the selected runs, detached; false (with the reason shown) when it
  /// cannot.
  bool replaySelected();
  /// A click on curve `graph` of the plot: selects its run in the table and replays it.
  bool pickCurve(int graph);

  QTableView* table() const { return table_; }
  QCustomPlot* plot() const { return plot_; }
  QCPColorScale* colourScale() const { return colourScale_; }
  /// The run (summary row) each graph of the plot shows, in graph order.
  const std::vector<std::size_t>& graphRuns() const { return graphRuns_; }
  QString message() const;

 private:
  void fillTable();
  void redraw();
  const sim::ResultTable* runTable(std::size_t row);

  sweep::SweepSummary summary_;
  QString script_;
  std::map<std::size_t, sim::ResultTable> tables_;  // the runs' CSVs, read when first plotted
  std::vector<std::size_t> graphRuns_;
  QComboBox* colourBy_ = nullptr;
  QComboBox* column_ = nullptr;
  QStandardItemModel* model_ = nullptr;
  QSortFilterProxyModel* sorted_ = nullptr;
  QTableView* table_ = nullptr;
  QCustomPlot* plot_ = nullptr;
  QCPColorScale* colourScale_ = nullptr;
  QPlainTextEdit* metrics_ = nullptr;
  QLabel* message_ = nullptr;
};

}  // namespace ergon::editor
