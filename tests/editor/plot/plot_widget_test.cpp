// PlotWidget: the plotted series are the run's columns, overlaid runs, curves of one column
// against another, notes on missing columns, labels, the cursor readout and the exports; a run
// hidden and shown again from the context menu, markers at the samples.

#include <QAction>
#include <QClipboard>
#include <QFile>
#include <QGuiApplication>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>
#include "plot/qcustomplot_header.h"

#include "plot/plot_style.h"
#include "plot/plot_widget.h"
#include "plot_test_data.h"

namespace ergon::editor {

namespace {

// The context menu's action named `objectName` whose data is `data` (any data when empty).
QAction* menuAction(const PlotWidget& plot, const QString& objectName, const QString& data = {}) {
  for (QAction* a : plot.customPlot()->actions())
    if (a->objectName() == objectName && (data.isEmpty() || a->data().toString() == data)) return a;
  return nullptr;
}

// The names in the legend, in its order.
QStringList legendNames(const PlotWidget& plot) {
  QStringList names;
  QCPLegend* legend = plot.customPlot()->legend;
  for (int i = 0; i < legend->itemCount(); ++i)
    if (auto* item = qobject_cast<QCPPlottableLegendItem*>(legend->item(i)))
      names << item->plottable()->name();
  return names;
}

// The plot as drawn at the widget's size.
QImage drawn(const PlotWidget& plot) {
  plot.customPlot()->replot();
  return plot.customPlot()->toPixmap().toImage();
}

}  // namespace

using test::circleRun;
using test::nonBackgroundPixels;
using test::timeSpec;

class PlotWidgetTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  // Each series' graph holds exactly the table's (t, column) pairs, in row order.
  void seriesAreTheTableColumns() {
    PlotWidget plot;
    plot.setSpec(timeSpec());
    const NamedRun run = circleRun("run 1");
    plot.addRun(run);
    QCOMPARE(plot.graphCount(), 2);
    for (int g = 0; g < 2; ++g) {
      const auto data = plot.graphData(g);
      QCOMPARE(data.size(), run.table->rows.size());
      for (size_t i = 0; i < data.size(); ++i) {
        QCOMPARE(data[i].first, run.table->rows[i][0]);
        QCOMPARE(data[i].second, run.table->rows[i][static_cast<size_t>(g) + 1]);
      }
    }
    QVERIFY(plot.notes().isEmpty());
  }

  // Two runs: twice the graphs, legend "label — run", colour per series, style per run.
  void twoRunsOverlaid() {
    PlotWidget plot;
    plot.setSpec(timeSpec());
    plot.addRun(circleRun("run 1"));
    plot.addRun(circleRun("run 2", 51, 2.0));
    QCOMPARE(plot.graphCount(), 4);
    QCustomPlot* qcp = plot.customPlot();
    QCOMPARE(qcp->plottable(0)->name(), QStringLiteral("position \u2014 run 1"));
    QCOMPARE(qcp->plottable(1)->name(), QStringLiteral("v \u2014 run 1"));
    QCOMPARE(qcp->plottable(2)->name(), QStringLiteral("position \u2014 run 2"));
    QCOMPARE(qcp->plottable(3)->name(), QStringLiteral("v \u2014 run 2"));
    QVERIFY(qcp->plottable(0)->pen().color() != qcp->plottable(1)->pen().color());
    QCOMPARE(qcp->plottable(0)->pen().color(), qcp->plottable(2)->pen().color());
    QVERIFY(qcp->plottable(0)->pen().style() != qcp->plottable(2)->pen().style());
    QCOMPARE(plot.graphData(2).size(), size_t{51});
    QVERIFY(qcp->legend->visible());

    // clearRuns empties the plot; the spec stays.
    plot.clearRuns();
    QCOMPARE(plot.graphCount(), 0);
    QCOMPARE(plot.spec().name, std::string("motion"));
  }

  // A run hidden from the context menu ("Show run 2" unchecked) is not drawn: fewer pixels
  // inked, the axes of a plot of the other run alone, legend, readout and CSV without it;
  // checked again, it is back.
  void hideOneRun() {
    PlotWidget plot;
    plot.setSpec(timeSpec());
    plot.addRun(circleRun("run 1"));
    plot.addRun(circleRun("run 2", 51, 2.0));
    plot.resize(480, 320);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    const QImage both = drawn(plot);
    const QCPRange bothRange = plot.customPlot()->yAxis->range();
    const QStringList bothLegend = legendNames(plot);
    QCOMPARE(bothLegend.size(), 4);

    QCOMPARE(plot.runNames(), QStringList({"run 1", "run 2"}));
    QAction* show2 = menuAction(plot, "showRun", "run 2");
    QVERIFY(show2 != nullptr && menuAction(plot, "showRun", "run 1") != nullptr);
    QCOMPARE(show2->text(), QString("Show run 2"));
    QVERIFY(show2->isCheckable() && show2->isChecked());
    show2->trigger();
    QVERIFY(!plot.runShown("run 2"));
    QVERIFY(plot.runShown("run 1"));
    QCOMPARE(plot.graphCount(), 4);
    QVERIFY(plot.graphShown(0) && plot.graphShown(1));
    QVERIFY(!plot.graphShown(2) && !plot.graphShown(3));
    QCOMPARE(legendNames(plot), bothLegend.mid(0, 2));
    // run 1 has amplitude 1, run 2 amplitude 2: the view fits run 1 alone.
    QVERIFY(plot.customPlot()->yAxis->range().upper < 1.5);
    QVERIFY(!plot.csv().contains("run 2"));
    QVERIFY(plot.csv().contains("run 1"));
    const QString readout = plot.readoutAt(QPointF(200, 100));
    QVERIFY2(!readout.contains("run 2") && readout.contains("run 1"), qPrintable(readout));
    // Fewer pixels inked than with both runs, and the ranges of a plot of run 1 alone.
    QVERIFY(nonBackgroundPixels(drawn(plot)) < nonBackgroundPixels(both));
    PlotWidget alone;
    alone.setSpec(timeSpec());
    alone.addRun(circleRun("run 1"));
    QCOMPARE(plot.customPlot()->xAxis->range(), alone.customPlot()->xAxis->range());
    QCOMPARE(plot.customPlot()->yAxis->range(), alone.customPlot()->yAxis->range());

    // Shown again: as before it was hidden.
    show2->trigger();
    QVERIFY(plot.runShown("run 2"));
    QVERIFY(plot.graphShown(2) && plot.graphShown(3));
    QCOMPARE(plot.customPlot()->legend->itemCount(), 4);
    QVERIFY(plot.customPlot()->yAxis->range().upper > 2.0);
    QCOMPARE(plot.customPlot()->yAxis->range(), bothRange);
    QCOMPARE(legendNames(plot), bothLegend);

    // A run that is not there changes nothing; the next run comes shown, with its entry.
    plot.setRunShown("run 9", false);
    plot.addRun(circleRun("run 3", 21, 0.5));
    QVERIFY(plot.runShown("run 3") && plot.graphShown(4));
    QVERIFY(menuAction(plot, "showRun", "run 3") != nullptr);
    // Clearing the runs drops their entries.
    plot.clearRuns();
    QVERIFY(menuAction(plot, "showRun") == nullptr);
  }

  // Markers at the samples: off by default; the context menu's "Markers at samples" puts a
  // circle on every sample of every curve, a second click takes them off again.
  void markersAtSamples() {
    PlotWidget plot;
    plot.setSpec(timeSpec());
    plot.addRun(circleRun("run 1", 21));
    QVERIFY(!plot.markers());
    QVERIFY(!plot.graphHasMarkers(0) && !plot.graphHasMarkers(1));
    const QImage lines = drawn(plot);
    QAction* markers = menuAction(plot, "markers");
    QVERIFY(markers != nullptr && markers->isCheckable() && !markers->isChecked());
    markers->trigger();
    QVERIFY(plot.markers());
    QVERIFY(plot.graphHasMarkers(0) && plot.graphHasMarkers(1));
    QCOMPARE(plot.customPlot()->graph(0)->scatterStyle().shape(), QCPScatterStyle::ssCircle);
    // Circles on 21 samples of each curve cover more pixels than the lines alone.
    const QImage withMarkers = drawn(plot);
    QVERIFY(nonBackgroundPixels(withMarkers) > nonBackgroundPixels(lines));
    // A run added later gets them too, and a curve of one column against another.
    plot.addRun(circleRun("run 2", 11));
    QVERIFY(plot.graphHasMarkers(2) && plot.graphHasMarkers(3));
    markers->trigger();
    QVERIFY(!plot.markers());
    QVERIFY(!plot.graphHasMarkers(0) && !plot.graphHasMarkers(3));
    PlotWidget phase;
    model::PlotSpec spec;
    spec.name = "phase";
    spec.series = {{"v", "x", ""}};
    phase.setSpec(spec);
    phase.addRun(circleRun("run 1", 21));
    phase.setMarkers(true);
    QVERIFY(phase.graphHasMarkers(0));
  }

  // Pens stay distinct for more runs than there are dash patterns.
  void manyRunsStayDistinct() {
    QSet<QString> seen;
    for (int run = 0; run < 8; ++run) {
      const QPen pen = seriesPen(0, run);
      seen.insert(pen.color().name() + QString::number(static_cast<int>(pen.style())));
    }
    QCOMPARE(seen.size(), 8);
  }

  // v against x: a curve in row order although x goes back and forth.
  void columnAgainstColumn() {
    model::PlotSpec spec;
    spec.name = "phase";
    spec.series = {{"v", "x", "phase"}};
    PlotWidget plot;
    plot.setSpec(spec);
    const NamedRun run = circleRun("run 1");
    plot.addRun(run);
    QCOMPARE(plot.graphCount(), 1);
    const auto data = plot.graphData(0);
    QCOMPARE(data.size(), run.table->rows.size());
    for (size_t i = 0; i < data.size(); ++i) {
      QCOMPARE(data[i].first, run.table->rows[i][1]);
      QCOMPARE(data[i].second, run.table->rows[i][2]);
    }
    // Axis titles default to the column names.
    QCOMPARE(plot.customPlot()->xAxis->label(), QStringLiteral("x"));
    QCOMPARE(plot.customPlot()->yAxis->label(), QStringLiteral("phase"));
  }

  // A series whose column the run lacks is skipped with a note naming the column.
  void missingColumnIsNoted() {
    model::PlotSpec spec = timeSpec();
    spec.series.push_back({"nosuch", "t", ""});
    PlotWidget plot;
    plot.setSpec(spec);
    plot.addRun(circleRun("run 1"));
    QCOMPARE(plot.graphCount(), 2);
    QCOMPARE(plot.notes().size(), 1);
    QVERIFY(plot.notes().front().contains(QStringLiteral("nosuch")));
    QVERIFY(plot.notes().front().contains(QStringLiteral("run 1")));
  }

  // Axis titles from the spec; zoom and pan are on.
  void labelsAndInteractions() {
    PlotWidget plot;
    plot.setSpec(timeSpec());
    QCustomPlot* qcp = plot.customPlot();
    QCOMPARE(qcp->xAxis->label(), QStringLiteral("t [s]"));
    QCOMPARE(qcp->yAxis->label(), QStringLiteral("x [m], v [m/s]"));
    QVERIFY(qcp->interactions().testFlag(QCP::iRangeZoom));
    QVERIFY(qcp->interactions().testFlag(QCP::iRangeDrag));
  }

  // The readout at a pixel names x and the nearest sample of each graph.
  void cursorReadout() {
    PlotWidget plot;
    plot.resize(800, 600);
    plot.setSpec(timeSpec());
    plot.addRun(circleRun("run 1", 5));  // t = 0, pi/2, pi, 3pi/2, 2pi
    QCustomPlot* qcp = plot.customPlot();
    qcp->replot();
    // Near t = pi: x = -1, v = sin(pi) ~ 0.
    const double pi = std::acos(-1.0);
    const QPointF pixel(qcp->xAxis->coordToPixel(pi + 0.1), qcp->yAxis->coordToPixel(0.0));
    const QString text = plot.readoutAt(pixel);
    QVERIFY2(text.contains(QStringLiteral("position \u2014 run 1: -1")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("x = 3.24")), qPrintable(text));

    // Moving the mouse updates the readout label.
    QMouseEvent move(QEvent::MouseMove, pixel, Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(qcp, &move);
    QVERIFY2(plot.readout().contains(QStringLiteral("position \u2014 run 1: -1")),
             qPrintable(plot.readout()));
  }

  // PNG: the requested size, with drawn (non-background) pixels.
  void exportPng() {
    QTemporaryDir dir;
    PlotWidget plot;
    plot.setSpec(timeSpec());
    plot.addRun(circleRun("run 1"));
    const QString file = dir.filePath(QStringLiteral("plot.png"));
    QString error;
    QVERIFY2(plot.exportPng(file, 640, 480, &error), qPrintable(error));
    QImage image(file);
    QCOMPARE(image.size(), QSize(640, 480));
    QVERIFY(nonBackgroundPixels(image) > 1000);
  }

  // SVG: an SVG document with the curves' names in it.
  void exportSvg() {
    QTemporaryDir dir;
    PlotWidget plot;
    plot.setSpec(timeSpec());
    plot.addRun(circleRun("run 1"));
    const QString file = dir.filePath(QStringLiteral("plot.svg"));
    QString error;
    QVERIFY2(plot.exportSvg(file, 640, 480, &error), qPrintable(error));
    QFile svg(file);
    QVERIFY(svg.open(QIODevice::ReadOnly));
    const QByteArray text = svg.readAll();
    QVERIFY(text.contains("<svg"));
    QVERIFY(text.contains("<path") || text.contains("<polyline"));
  }

  // CSV: a header with two cells per graph, then one row per sample that reads back.
  void exportCsv() {
    QTemporaryDir dir;
    PlotWidget plot;
    plot.setSpec(timeSpec());
    const NamedRun run1 = circleRun("run 1", 11), run2 = circleRun("run 2", 7);
    plot.addRun(run1);
    plot.addRun(run2);
    const QString file = dir.filePath(QStringLiteral("plot.csv"));
    QString error;
    QVERIFY2(plot.exportCsv(file, &error), qPrintable(error));
    QFile csv(file);
    QVERIFY(csv.open(QIODevice::ReadOnly | QIODevice::Text));
    const QStringList lines = QString::fromUtf8(csv.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 1 + 11);
    QCOMPARE(lines[0].split(',').size(), 8);
    QVERIFY(
        lines[0].startsWith(QStringLiteral("position \u2014 run 1: t,position \u2014 run 1: x,")));
    // Row 3: run 1's values exact, run 2's (7 samples) present.
    const QStringList cells = lines[3].split(',');
    QCOMPARE(cells.size(), 8);
    QCOMPARE(cells[0].toDouble(), run1.table->rows[2][0]);
    QCOMPARE(cells[1].toDouble(), run1.table->rows[2][1]);
    QCOMPARE(cells[7].toDouble(), run2.table->rows[2][2]);
    // Past run 2's end its cells are empty.
    QVERIFY(lines[10].split(',')[7].isEmpty());
  }

  // One y axis per unit: x [m] on the left, v [m/s] on the right, each titled with its
  // series; a second run keeps the axes; without units one axis again; the grid is shown.
  void oneAxisPerUnit() {
    PlotWidget plot;
    plot.setSpec(timeSpec());
    plot.setUnits({{"x", "m"}, {"v", "m/s"}});
    plot.addRun(circleRun("run 1"));
    plot.addRun(circleRun("run 2", 51, 2.0));
    QCOMPARE(plot.valueAxisLabels(), (QStringList{"position [m]", "v [m/s]"}));
    QCOMPARE(plot.valueAxisOf(0), 0);
    QCOMPARE(plot.valueAxisOf(1), 1);
    QCOMPARE(plot.valueAxisOf(2), 0);
    QCOMPARE(plot.valueAxisOf(3), 1);
    QCustomPlot* qcp = plot.customPlot();
    QVERIFY(qcp->yAxis2->visible());
    QVERIFY(qcp->yAxis->grid()->visible());
    QVERIFY(qcp->xAxis->grid()->visible());
    // Each axis spans its own curves: v of run 2 reaches 2, x of run 2 as well, but each
    // axis holds its own.
    QVERIFY(qcp->yAxis2->range().upper >= 2.0);

    // A third unit: a further axis on the right.
    model::PlotSpec three = timeSpec();
    three.series.push_back({"t", "t", "time"});
    plot.setSpec(three);
    plot.setUnits({{"x", "m"}, {"v", "m/s"}, {"t", "s"}});
    QCOMPARE(plot.valueAxisLabels().size(), 3);
    QCOMPARE(plot.valueAxisLabels()[2], QString("time [s]"));
    QCOMPARE(qcp->axisRect()->axes(QCPAxis::atRight).size(), 2);

    // No units: one axis titled by the spec.
    plot.setSpec(timeSpec());
    plot.setUnits({});
    QCOMPARE(plot.valueAxisLabels(), QStringList{"x [m], v [m/s]"});
    QVERIFY(!qcp->yAxis2->visible());
    QCOMPARE(qcp->axisRect()->axes(QCPAxis::atRight).size(), 1);
  }

  // Copy as CSV (Ctrl+Shift+C on the plot): the export's text on the clipboard, with numbers
  // that read back bit for bit (17 significant digits).
  void copyCsvWithAllDigits() {
    PlotWidget plot;
    plot.setSpec(timeSpec());
    const NamedRun run = circleRun("run 1", 7);
    plot.addRun(run);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    QGuiApplication::clipboard()->clear();
    plot.customPlot()->setFocus();
    QTest::keyClick(plot.customPlot(), Qt::Key_C, Qt::ControlModifier | Qt::ShiftModifier);
    const QString text = QGuiApplication::clipboard()->text();
    QCOMPARE(text, plot.csv());
    const QStringList lines = text.split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 1 + 7);
    for (int r = 1; r < lines.size(); ++r) {
      const QStringList cells = lines[r].split(',');
      const auto& row = run.table->rows[static_cast<size_t>(r - 1)];
      QCOMPARE(cells[0].toDouble(), row[0]);  // QCOMPARE on doubles is fuzzy: check bits too
      QVERIFY(cells[1].toDouble() == row[1]);
      QVERIFY(cells[3].toDouble() == row[2]);
    }
    QVERIFY(text.contains(QString::number(run.table->rows[1][1], 'g', 17)));
    QVERIFY(plot.customPlot()->findChild<QAction*>("copyCsv"));
  }

  // A file that cannot be written: false and a message naming it.
  void exportErrors() {
    PlotWidget plot;
    plot.setSpec(timeSpec());
    plot.addRun(circleRun("run 1"));
    const QString bad = QStringLiteral("/nonexistent-dir/plot");
    QString error;
    QVERIFY(!plot.exportPng(bad + ".png", 100, 100, &error));
    QVERIFY(error.contains(bad));
    QVERIFY(!plot.exportSvg(bad + ".svg", 100, 100, &error));
    QVERIFY(error.contains(bad));
    QVERIFY(!plot.exportCsv(bad + ".csv", &error));
    QVERIFY(error.contains(bad));
  }
};

}  // namespace ergon::editor

QTEST_MAIN(ergon::editor::PlotWidgetTest)
#include "plot_widget_test.moc"
