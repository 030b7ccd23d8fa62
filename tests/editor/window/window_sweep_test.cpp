// The sweep view (File > Open sweep…) over a sweep that ergon sweep wrote: the summary as a
// sortable table, the runs overlaid in a plot coloured by a varied parameter with a colour
// bar, two runs' metrics, the replay's arguments, and a directory that holds no sweep.

#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <cstdio>

#include "ergon/sweep/csv_compare.h"
#include "ergon_process.h"
#include "plot/qcustomplot_header.h"
#include "window/main_window.h"
#include "window/sweep_window.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

const QString kMsd = QString(ERGON_MODELS_DIR) + "/examples/mass-spring-damper.bgm";

// The text of the table's cell (row, column) as shown (after sorting).
QString cell(const QTableView* table, int row, int column) {
  return table->model()->index(row, column).data().toString();
}

// The table's column named `name`, or -1.
int columnOf(const QTableView* table, const QString& name) {
  for (int c = 0; c < table->model()->columnCount(); ++c)
    if (table->model()->headerData(c, Qt::Horizontal).toString() == name) return c;
  return -1;
}

}  // namespace

class WindowSweepTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() {
    editor::test::useTestSettings();
    QVERIFY(dir_.isValid());
    const ergon::test::ProcessResult r =
        ergon::test::runErgon({"sweep", kMsd.toStdString(), "--vary", "k=1:4:4", "--t-end", "2",
                               "--out", sweepDir().toStdString(), "-q"});
    QVERIFY2(r.status == 0, r.err.c_str());
  }

  // The summary in the table, sorted by a column's numbers both ways.
  void tableIsTheSummaryAndSorts() {
    MainWindow window;
    SweepWindow* sweep = window.openSweep(sweepDir());
    QVERIFY(sweep);
    QTableView* table = sweep->table();
    QCOMPARE(table->model()->rowCount(), 4);
    const int k = columnOf(table, "k");
    QCOMPARE(k, 1);
    QVERIFY(columnOf(table, "x_final") > 0);
    table->sortByColumn(k, Qt::DescendingOrder);
    QCOMPARE(cell(table, 0, 0), QString("4"));
    QCOMPARE(cell(table, 0, k), QString("4"));
    QCOMPARE(cell(table, 3, k), QString("1"));
    table->sortByColumn(k, Qt::AscendingOrder);
    QCOMPARE(cell(table, 0, 0), QString("1"));
    // A selection survives sorting: it is of summary rows.
    sweep->selectRuns({0, 3});
    table->sortByColumn(k, Qt::DescendingOrder);
    QCOMPARE(sweep->selectedRuns(), (std::vector<std::size_t>{0, 3}));
  }

  // One curve per run, ending at the summary's x_final; coloured from the low end of the bar
  // (k = 1, blue) to the high end (k = 4, red), all four apart; the bar spans k.
  void overlayIsColouredByTheParameter() {
    MainWindow window;
    SweepWindow* sweep = window.openSweep(sweepDir());
    QVERIFY(sweep);
    sweep->setColouring("k");
    sweep->setPlottedColumn("x");
    QCustomPlot* plot = sweep->plot();
    QCOMPARE(plot->graphCount(), 4);
    QCOMPARE(sweep->colourScale()->dataRange().lower, 1.0);
    QCOMPARE(sweep->colourScale()->dataRange().upper, 4.0);
    QCOMPARE(sweep->colourScale()->axis()->label(), QString("k"));
    const sweep::SweepSummary summary = sweep::readSweepSummary(sweepDir().toStdString());
    const int xFinal = summary.column("x_final");
    QVector<QColor> colours;
    for (int g = 0; g < 4; ++g) {
      const QCPGraph* graph = plot->graph(g);
      const std::size_t run = sweep->graphRuns()[static_cast<std::size_t>(g)];
      QVERIFY(!graph->data()->isEmpty());
      QCOMPARE((graph->data()->constEnd() - 1)->value,
               summary.number(run, static_cast<std::size_t>(xFinal)));
      colours << graph->pen().color();
    }
    QVERIFY(colours[0].blue() > colours[0].red());
    QVERIFY(colours[3].red() > colours[3].blue());
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        QVERIFY(colours[a] != colours[b]);
    // Another column, the same runs.
    sweep->setPlottedColumn("velocity");
    QCOMPARE(plot->graphCount(), 4);
    QCOMPARE(plot->yAxis->label(), QString("velocity"));
  }

  // Two runs' metrics: the largest |x_4 - x_1| at the common times, computed here from the two
  // files (same time grid), is in the text.
  void twoRunsAreCompared() {
    MainWindow window;
    SweepWindow* sweep = window.openSweep(sweepDir());
    QVERIFY(sweep);
    QVERIFY(sweep->compareSelected().contains("Select two runs"));
    sweep->selectRuns({0, 3});
    const QString text = sweep->compareSelected();
    const sim::ResultTable a =
        sweep::readCsvTable((sweepDir() + "/runs/run-000001.csv").toStdString());
    const sim::ResultTable b =
        sweep::readCsvTable((sweepDir() + "/runs/run-000004.csv").toStdString());
    QCOMPARE(a.rows.size(), b.rows.size());
    QCOMPARE(a.columns[1], std::string("x"));
    double largest = 0.0;
    for (std::size_t i = 0; i < a.rows.size(); ++i)
      largest = std::max(largest, std::abs(b.rows[i][1] - a.rows[i][1]));
    char expected[64];
    std::snprintf(expected, sizeof expected, "%.6g", largest);
    QVERIFY2(largest > 0.01, qPrintable(text));
    QVERIFY2(text.contains("run 4 against run 1"), qPrintable(text));
    QVERIFY2(text.contains(expected), qPrintable(text + " / expected " + expected));
  }

  // The replay is ergon-visual --replay with the selected runs' files, in run order (or a
  // clicked curve's run); without a visual script (the mass-spring-damper has none) it says so.
  void replayTakesTheSelectedRuns() {
    MainWindow window;
    SweepWindow* plain = window.openSweep(sweepDir());
    QVERIFY(plain);
    plain->selectRuns({2});
    QVERIFY(plain->replayArguments().isEmpty());
    QVERIFY(!plain->replaySelected());
    QVERIFY(plain->message().contains("No visual script"));

    // A click on a curve picks its run (and replays it: here it says why it cannot).
    plain->setPlottedColumn("x");
    const std::size_t third = plain->graphRuns()[2];
    QVERIFY(!plain->pickCurve(2));
    QCOMPARE(plain->selectedRuns(), (std::vector<std::size_t>{third}));
    QVERIFY(plain->message().contains("No visual script"));

    SweepWindow sweep(sweep::readSweepSummary(sweepDir().toStdString()), "/robot/robot.visual");
    sweep.selectRuns({3, 1});
    const QStringList arguments = sweep.replayArguments();
    QVERIFY(arguments.size() >= 4);
    QCOMPARE(arguments[0], QString("/robot/robot.visual"));
    QCOMPARE(arguments[1], QString("--replay"));
    QCOMPARE(arguments[2], sweepDir() + "/runs/run-000002.csv");
    QCOMPARE(arguments[3], sweepDir() + "/runs/run-000004.csv");
  }

  // A sweep written with --hdf5 (sweep.h5 alone) shows the same table, the same curves and
  // replays the same samples as the CSV sweep.
  void anHdf5SweepShowsAsTheCsvSweep() {
    const QString h5 = dir_.filePath("h5");
    const ergon::test::ProcessResult r =
        ergon::test::runErgon({"sweep", kMsd.toStdString(), "--vary", "k=1:4:4", "--t-end", "2",
                               "--out", h5.toStdString(), "--hdf5", "-q"});
    QVERIFY2(r.status == 0, r.err.c_str());
    MainWindow window;
    SweepWindow* fromCsv = window.openSweep(sweepDir());
    SweepWindow* fromH5 = window.openSweep(h5);
    QVERIFY(fromCsv && fromH5);
    const QAbstractItemModel* a = fromCsv->table()->model();
    const QAbstractItemModel* b = fromH5->table()->model();
    QCOMPARE(b->rowCount(), a->rowCount());
    QCOMPARE(b->columnCount(), a->columnCount());
    for (int row = 0; row < a->rowCount(); ++row)
      for (int c = 0; c < a->columnCount(); ++c)
        QCOMPARE(b->index(row, c).data().toString(), a->index(row, c).data().toString());
    fromH5->setPlottedColumn("x");
    fromCsv->setPlottedColumn("x");
    QCOMPARE(fromH5->plot()->graphCount(), 4);
    for (int g = 0; g < 4; ++g)
      QCOMPARE(fromH5->plot()->graph(g)->data()->size(), fromCsv->plot()->graph(g)->data()->size());
    // Replayed from a CSV written from the HDF5 dataset: the run file's samples.
    SweepWindow sweep(sweep::readSweepSummary(h5.toStdString()), "/robot/robot.visual");
    sweep.selectRuns({1});
    const QStringList arguments = sweep.replayArguments();
    QVERIFY(arguments.size() >= 3);
    const sim::ResultTable replayed = sweep::readCsvTable(arguments[2].toStdString());
    const sim::ResultTable original =
        sweep::readCsvTable((sweepDir() + "/runs/run-000002.csv").toStdString());
    QCOMPARE(replayed.columns, original.columns);
    QVERIFY(replayed.rows == original.rows);
    QFile::remove(arguments[2]);
  }

  // A sweep of more runs than the overlay draws: every second run of 250, the table whole.
  void aLargeSweepIsPlottedThinned() {
    const QString big = dir_.filePath("big");
    const ergon::test::ProcessResult r =
        ergon::test::runErgon({"sweep", kMsd.toStdString(), "--vary", "k=1:4:250", "--t-end", "0.2",
                               "--out", big.toStdString(), "--hdf5", "-q"});
    QVERIFY2(r.status == 0, r.err.c_str());
    MainWindow window;
    SweepWindow* sweep = window.openSweep(big);
    QVERIFY(sweep);
    QCOMPARE(sweep->table()->model()->rowCount(), 250);
    QCOMPARE(sweep->plot()->graphCount(), 125);
    QCOMPARE(sweep->graphRuns().front(), std::size_t{0});
    QCOMPARE(sweep->graphRuns()[1], std::size_t{2});
    QVERIFY2(sweep->message().contains("one run in 2 of the 250 runs"),
             qPrintable(sweep->message()));
    // The colour bar still spans every run's value.
    QCOMPARE(sweep->colourScale()->dataRange().upper, 4.0);
  }

  // A directory without summary.csv, or with another CSV as summary.csv, is refused by name.
  void aDirectoryWithoutASweepIsRefused() {
    MainWindow window;
    QTemporaryDir empty;
    QVERIFY(!window.openSweep(empty.path()));
    QVERIFY2(window.lastError().contains("summary.csv: no summary here, nor a sweep.h5"),
             qPrintable(window.lastError()));
    QFile other(empty.filePath("summary.csv"));
    QVERIFY(other.open(QIODevice::WriteOnly));
    other.write("t,x\n0,1\n");
    other.close();
    QVERIFY(!window.openSweep(empty.path()));
    QVERIFY2(window.lastError().contains("summary.csv:1: not a sweep's summary"),
             qPrintable(window.lastError()));
  }

 private:
  QString sweepDir() const { return dir_.filePath("sweep"); }
  QTemporaryDir dir_;
};

QTEST_MAIN(WindowSweepTest)
#include "window_sweep_test.moc"
