// Runs belong to their document: each counts its own runs; the plots are fed while a run
// goes; closing a tab mid-run cancels the run and frees what it computed; closing the window
// cancels every run.

#include <QFile>
#include <QPointer>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>

#include <memory>
#include "plot/qcustomplot_header.h"

#include "run/run_controller.h"
#include "window/plot_area.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

// A run long enough to be seen going: 1e6 samples of the mass-spring-damper.
RunParameters longRun() {
  RunParameters p;
  p.tEnd = 1e4;
  p.step = 0.01;
  return p;
}

RunParameters shortRun() {
  RunParameters p;
  p.tEnd = 1.0;
  p.step = 0.1;
  return p;
}

}  // namespace

class WindowRunsTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { test::useTestSettings(); }

  // Two documents: each run is "run N" of its own document.
  void runCounterPerDocument() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    const QString second = dir.filePath("second.bgm");
    QVERIFY(QFile::copy(test::massSpringDamperExample(), second));
    QVERIFY(window.openFile(test::massSpringDamperExample()));
    const int first = window.tabCount() - 1;
    QVERIFY(window.openFile(second));
    QCOMPARE(window.tabCount(), 2);

    QSignalSpy finished(&window, &MainWindow::runFinished);
    auto runIn = [&](int tab) {
      window.findChild<QTabWidget*>()->setCurrentIndex(tab);
      const int before = finished.count();
      if (!window.startRun(shortRun())) return QString("not started");
      while (finished.count() == before)
        if (!finished.wait(60000)) return QString("no end");
      return finished.last().first().toString();
    };
    QCOMPARE(runIn(first), QString("run 1"));
    QCOMPARE(runIn(1 - first), QString("run 1"));
    QCOMPARE(runIn(first), QString("run 2"));
    QCOMPARE(window.plotArea()->runs().size(), size_t(2));
  }

  // Runs are named by what changed since the document's last run (the legend says it): a
  // parameter ("k = 9") and a run setting ("rtol 1e-09"); the same inputs again: no suffix.
  void runsNamedByWhatChanged() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY(w.open(test::massSpringDamperExample()));
    QSignalSpy finished(&window, &MainWindow::runFinished);
    auto run = [&](const RunParameters& p) {
      const int before = finished.count();
      if (!window.startRun(p)) return QString("not started");
      while (finished.count() == before)
        if (!finished.wait(60000)) return QString("no end");
      return finished.last().first().toString();
    };
    QCOMPARE(run(shortRun()), QString("run 1"));
    std::vector<model::Parameter> parameters = window.currentSession()->document().parameters;
    for (model::Parameter& p : parameters)
      if (p.name == "k") p.value = 9.0;
    QVERIFY(window.applyParameters(parameters));
    QCOMPARE(run(shortRun()), QString("run 2 (k = 9)"));
    RunParameters tighter = shortRun();
    tighter.rtol = 1e-9;
    QCOMPARE(run(tighter), QString("run 3 (rtol 1e-09)"));
    QCOMPARE(run(tighter), QString("run 4"));
    // The legend of a plot names the curves by those runs.
    PlotWidget* plot = window.plotArea()->plots().front();
    QStringList names;
    for (int i = 0; i < plot->customPlot()->plottableCount(); ++i)
      names << plot->customPlot()->plottable(i)->name();
    QVERIFY2(names.join('\n').contains("run 2 (k = 9)"), qPrintable(names.join('\n')));
  }

  // "Clear old runs" under the plots: every run but the last leaves every plot, and their
  // tables are freed; the next run is still counted on.
  void clearOldRuns() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY(w.open(test::massSpringDamperExample()));
    QSignalSpy finished(&window, &MainWindow::runFinished);
    for (int i = 0; i < 3; ++i) {
      QVERIFY(window.startRun(shortRun()));
      QVERIFY(finished.wait(60000));
    }
    PlotArea* plots = window.plotArea();
    QCOMPARE(plots->runs().size(), size_t(3));
    std::weak_ptr<const sim::ResultTable> first = plots->runs().front().table;
    PlotWidget* plot = plots->plots().front();
    const int perRun = plot->graphCount() / 3;
    QVERIFY(perRun > 0);

    auto* button = plots->findChild<QPushButton*>("clearOldRunsButton");
    QVERIFY(button);
    QTest::mouseClick(button, Qt::LeftButton);
    QCOMPARE(plots->runs().size(), size_t(1));
    QCOMPARE(plots->runs().front().name, QString("run 3"));
    QCOMPARE(plot->graphCount(), perRun);
    QVERIFY(plot->customPlot()->plottable(0)->name().endsWith("run 3"));
    QVERIFY(first.expired());

    QVERIFY(window.startRun(shortRun()));
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.last().first().toString(), QString("run 4"));
    QCOMPARE(plots->runs().size(), size_t(2));
  }

  // A long run: its rows reach the plot while it goes. Closing its tab cancels it, and the
  // rows it made are held by nobody afterwards.
  void plotsFedWhileRunningAndFreedOnClose() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    QVERIFY(window.openFile(test::massSpringDamperExample()));
    window.newDocument();  // a second document keeps the window's tabs
    const QString other = window.currentView() ? window.findChild<QTabWidget*>()->tabText(1) : "";
    window.findChild<QTabWidget*>()->setCurrentIndex(0);
    PlotArea* plots = window.plotArea();
    QVERIFY(plots);
    QPointer<RunController> run = window.runController();
    QVERIFY(window.startRun(longRun()));

    // Rows arrive in the plot while the run is still going.
    QSignalSpy rows(run.data(), &RunController::rowsAdded);
    QVERIFY(rows.wait(60000));
    QVERIFY(run->running());
    PlotWidget* plot = plots->currentPlot();
    QVERIFY(plot);
    QTRY_VERIFY_WITH_TIMEOUT(plot->graphCount() > 0 && !plot->graphData(0).empty(), 60000);
    QTRY_VERIFY_WITH_TIMEOUT(plots->runs().front().table->rows.size() >= 20000, 60000);
    QVERIFY(run->running());
    QVERIFY(plot->graphData(0).size() >= 20000);  // drawn as they came
    QCOMPARE(plots->runs().size(), size_t(1));
    std::weak_ptr<const sim::ResultTable> table = plots->runs().front().table;
    const size_t held = table.lock()->rows.size();
    QVERIFY(held > 0);
    QVERIFY(held < 1000001);

    // Closing the tab: the run stops, its controller and table go.
    QVERIFY(window.closeTab(0));
    QCOMPARE(window.tabCount(), 1);
    QCOMPARE(window.findChild<QTabWidget*>()->tabText(0), other);
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
    QVERIFY(run.isNull());
    QVERIFY(table.expired());
    qInfo("rows held by the plots when the tab was closed: %zu (none after)", held);
  }

  // Closing the window cancels a run that goes.
  void closingTheWindowCancelsItsRuns() {
    QTemporaryDir dir;
    auto window = std::make_unique<MainWindow>(test::quietOptions(dir.filePath("recovery")));
    QVERIFY(window->openFile(test::massSpringDamperExample()));
    QPointer<RunController> run = window->runController();
    QVERIFY(window->startRun(longRun()));
    QSignalSpy rows(run.data(), &RunController::rowsAdded);
    QVERIFY(rows.wait(60000));
    QVERIFY(run->running());
    QVERIFY(window->close());
    QVERIFY(!run->running());
    window.reset();
    QVERIFY(run.isNull());
  }
};

QTEST_MAIN(WindowRunsTest)
#include "window_runs_test.moc"
