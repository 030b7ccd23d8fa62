// Closing a tab during a long run frees the run's memory (issue 14, item 7): a chain of
// mass-spring-damper cells (tests/bench/chain_model.h) runs with "Record every variable", so
// that its result grows by hundreds of megabytes; closing its tab cancels the run, joins its
// worker, and what the run held is destroyed and its memory returned. The oracles are the
// process's own accounting, not the editor's: the resident set (/proc/self/status VmRSS,
// after malloc_trim so that glibc gives back what was freed) and the threads of the process
// (/proc/self/task), besides weak pointers to the run's table and built model.

#include <malloc.h>

#include <QDir>
#include <QElapsedTimer>
#include <QPointer>
#include <QTabWidget>
#include <QThread>
#include <QtTest>

#include <fstream>
#include <memory>
#include <set>
#include <string>

#include "chain_model.h"
#include "ergon/dae/model_build.h"
#include "ergon/model/bgm_file.h"
#include "run/run_controller.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

// [bytes] this process's resident set (VmRSS of /proc/self/status), after giving the memory
// that is free back to the system (malloc_trim) when `trim`, so that the reading follows what
// is in use.
double residentBytes(bool trim = true) {
  if (trim) malloc_trim(0);
  std::ifstream status("/proc/self/status");
  std::string key;
  double kilobytes = -1.0;
  while (status >> key) {
    if (key == "VmRSS:") {
      status >> kilobytes;
      break;
    }
    status.ignore(4096, '\n');
  }
  return 1024.0 * kilobytes;
}

// The ids of this process's threads (/proc/self/task).
std::set<QString> threadIds() {
  const QStringList names = QDir("/proc/self/task").entryList(QDir::Dirs | QDir::NoDotAndDotDot);
  return {names.begin(), names.end()};
}

// [bytes] the growth the run must reach before its tab is closed: far above what the
// allocator and Qt move by themselves (a few MB), far below the machine's memory.
constexpr double kGrowth = 300e6;
// The rows that reach the window's table (and its plots) before the growth is waited for.
constexpr std::size_t kFirstRows = 1000;
// The chain's cells: with every variable recorded, 423 columns (3.4 KB of numbers a row).
constexpr int kCells = 30;

}  // namespace

class WindowCloseRunMemoryTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { test::useTestSettings(); }

  void closingATabMidRunFreesItsMemory() {
    QTemporaryDir dir;
    const QString file = dir.filePath("chain.bgm");
    model::saveComponentFile(bench::makeChainModel(kCells), file.toStdString());
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    QVERIFY2(window.openFile(file), qPrintable(window.lastError()));
    window.newDocument();  // a second document: closing the chain's tab leaves the window as is
    auto* tabs = window.findChild<QTabWidget*>();
    QVERIFY(tabs);
    tabs->setCurrentIndex(0);
    QCOMPARE(window.tabCount(), 2);

    // What the run will hold, seen from outside.
    QPointer<RunController> run = window.runController();
    QVERIFY(run);
    std::weak_ptr<const sim::ResultTable> table;
    std::weak_ptr<const dae::BuiltModel> built;
    int progressReports = 0;
    connect(run.data(), &RunController::started, this,
            [&](std::shared_ptr<const sim::ResultTable> t, const QString&) { table = t; });
    connect(run.data(), &RunController::modelBuilt, this,
            [&](std::shared_ptr<const dae::BuiltModel> m) { built = m; });
    connect(run.data(), &RunController::progress, this, [&] { ++progressReports; });
    const std::set<QString> threadsBefore = threadIds();
    const double before = residentBytes();

    // A run that would take hours, every variable recorded.
    RunParameters p;
    p.tEnd = 1e6;
    p.step = 0.01;
    p.variables = true;
    QVERIFY(window.startRun(p));
    // Its first rows reach the table and the plots (the automatic plot of every column).
    QTRY_VERIFY_WITH_TIMEOUT(!table.expired() && table.lock()->rows.size() >= kFirstRows, 120000);
    const std::size_t columns = table.lock()->columns.size();
    QVERIFY2(columns > 10 * static_cast<std::size_t>(kCells), qPrintable(QString::number(columns)));

    // Then until the process holds kGrowth more than before, the run still going. The window
    // handles no events meanwhile: the rows the run makes wait in its queued batches (a
    // window that plots every column of a fast run falls behind it and would grow by
    // gigabytes before the test could look again).
    QElapsedTimer waited;
    waited.start();
    while (residentBytes(false) - before < kGrowth && waited.elapsed() < 240000)
      QThread::msleep(5);
    QVERIFY(run->running());
    QVERIFY(progressReports > 0);
    const double peak = residentBytes();
    const std::size_t rows = table.lock()->rows.size();
    // [bytes] what the numbers of the rows in the table take (the others are on their way).
    const double rowBytes = 8.0 * static_cast<double>(rows) * static_cast<double>(columns);
    const std::set<QString> threadsRunning = threadIds();
    QVERIFY(threadsRunning.size() > threadsBefore.size());  // the run's worker

    // Closing the tab: the run is cancelled and its worker joined before closeTab returns;
    // its controller, table, model and plots go.
    QVERIFY(window.closeTab(0));
    QCOMPARE(window.tabCount(), 1);
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
    QVERIFY(run.isNull());
    QVERIFY(table.expired());
    QVERIFY(built.expired());

    // The run is no longer going: no progress comes, and every thread it started is gone.
    const int reportsAtClose = progressReports;
    QTest::qWait(500);
    QCOMPARE(progressReports, reportsAtClose);
    for (const QString& id : threadsRunning)
      QVERIFY2(threadsBefore.count(id) != 0 || threadIds().count(id) == 0,
               qPrintable("thread " + id + " of the run is still there"));

    // At least 80 % of what the run had grown by is given back.
    const double after = residentBytes();
    qInfo(
        "resident set: %.0f MB before the run, %.0f MB with %zu rows of %zu columns "
        "(%.0f MB of numbers), %.0f MB after closing its tab",
        before / 1e6, peak / 1e6, rows, columns, rowBytes / 1e6, after / 1e6);
    QVERIFY2(peak - after >= 0.8 * (peak - before),
             qPrintable(QString("%1 MB of the %2 MB grown returned")
                            .arg((peak - after) / 1e6)
                            .arg((peak - before) / 1e6)));
  }
};

QTEST_MAIN(WindowCloseRunMemoryTest)
#include "window_close_run_memory_test.moc"
