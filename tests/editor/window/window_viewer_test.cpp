// The 3D view through the editor, with windows (an X server: this test runs under xvfb-run on
// Qt's xcb platform, not offscreen): a viewer the user quits mid-run (the `q` key in its
// window, as X delivers a user's key) is reaped at once, no zombie, and the run goes on to
// its end; a viewer left open after its run is reaped as soon as it is quit, while the editor
// goes on.

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <unistd.h>

#include "ergon/base/display.h"
#include "window_test_support.h"
#include "x_keys.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

// Longest wait for a run or a window in these tests [ms] (a limit, not a timing measurement).
constexpr int kWaitMs = 60000;

// The state letter of process `pid` in /proc ('R', 'S', 'Z', ...), 0 when there is no such
// process (it was reaped).
char processState(pid_t pid) {
  QFile stat(QStringLiteral("/proc/%1/stat").arg(pid));
  if (!stat.open(QIODevice::ReadOnly)) return 0;
  const QByteArray text = stat.readAll();
  const int close = text.lastIndexOf(')');  // the command's name may hold spaces
  return close >= 0 && close + 2 < text.size() ? text.at(close + 2) : 0;
}

// The children of this process whose command is `name` (from /proc: pid, comm, ppid).
std::vector<pid_t> childrenNamed(const QString& name) {
  std::vector<pid_t> found;
  for (const QString& entry : QDir(QStringLiteral("/proc")).entryList(QDir::Dirs)) {
    bool number = false;
    const pid_t pid = entry.toInt(&number);
    if (!number) continue;
    QFile stat(QStringLiteral("/proc/%1/stat").arg(entry));
    if (!stat.open(QIODevice::ReadOnly)) continue;
    const QByteArray text = stat.readAll();
    const int open = text.indexOf('('), close = text.lastIndexOf(')');
    if (open < 0 || close < open) continue;
    const QList<QByteArray> rest = text.mid(close + 2).split(' ');  // state, ppid, ...
    if (text.mid(open + 1, close - open - 1) == name.toUtf8() && rest.size() > 1 &&
        rest.at(1).toInt() == getpid())
      found.push_back(pid);
  }
  return found;
}

// Waits up to kWaitMs for the one ergon-visual this process started; -1 when none came.
pid_t waitForViewer() {
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < kWaitMs) {
    const std::vector<pid_t> viewers = childrenNamed(QStringLiteral("ergon-visual"));
    if (viewers.size() == 1) return viewers.front();
    QTest::qWait(50);
  }
  return -1;
}

// Presses `q` in the robot's 3D window (its title "ergon-visual: rrp"); false when no such
// window listening to keys appeared.
bool quitViewerWindow() {
  visual::test::XKeys keys;
  if (!keys.valid()) return false;
  const Window window = keys.find("ergon-visual: rrp", kWaitMs);
  if (window == 0) return false;
  keys.press(window, "q");
  return true;
}

// The robot's run in the editor with the 3D view, paced in real time (the default with
// windows) for `tEnd` model seconds.
RunParameters robotWithViewer(const model::Component& document, double tEnd) {
  RunParameters p = defaultRunParameters(document);
  p.tEnd = tEnd;
  p.visual = true;
  return p;
}

}  // namespace

class WindowViewerTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() {
    test::useTestSettings();
    if (!ergon::displayAvailable()) QSKIP("no X display (the ctest entry runs under xvfb-run)");
    if (!QFileInfo(QStringLiteral(ERGON_BIN_DIR "/ergon-visual")).isExecutable())
      QSKIP("ergon-visual is not built");
  }

  // Quit mid-run: the viewer is gone from the process table at once (reaped, not a zombie)
  // and the run finishes with all its samples.
  void aViewerQuitMidRunIsReapedAndTheRunGoesOn() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY(w.open(QStringLiteral(ERGON_MODELS_DIR "/robot-rrp/robot.bgm")));
    // 30 s paced in real time: the quit comes well before the end however slowly the window
    // opens; after it the run goes on unpaced.
    const RunParameters params = robotWithViewer(window.currentSession()->document(), 30.0);
    QCOMPARE(params.speed, 1.0);  // with windows the 3D view is paced in real time
    QSignalSpy finished(&window, &MainWindow::runFinished);
    QVERIFY(window.startRun(params));
    const pid_t viewer = waitForViewer();
    QVERIFY2(viewer > 0, "ergon-visual was not started");
    QVERIFY(quitViewerWindow());
    QVERIFY2(window.runController()->running(), "the run ended before the viewer was quit");
    QTRY_VERIFY_WITH_TIMEOUT(processState(viewer) == 0, 10000);  // reaped: no /proc entry
    // The run goes on to its end (no longer paced: there is nothing to watch), the viewer's
    // leaving noted.
    if (finished.isEmpty()) QVERIFY(finished.wait(kWaitMs));
    const auto result = window.lastRun();
    QVERIFY(result);
    QCOMPARE(result->run.status, solver::RunStatus::Finished);
    QVERIFY(!result->table.rows.empty());
    QVERIFY(std::abs(result->table.rows.back().front() - 30.0) < 1e-9);  // the whole run
    QStringList notes;
    for (const std::string& note : result->notes)
      notes << QString::fromStdString(note);
    QVERIFY2(notes.join('\n').contains("visualizer said goodbye") &&
                 notes.join('\n').contains("the run goes on"),
             qPrintable(notes.join('\n')));
    // Quit mid-run: the visual tip came back at the start and is empty at the end.
    const auto& columns = result->table.columns;
    const auto pxv = std::find(columns.begin(), columns.end(), "pxv");
    QVERIFY(pxv != columns.end());
    const auto c = static_cast<size_t>(pxv - columns.begin());
    QVERIFY(std::isfinite(result->table.rows.front()[c]));
    QVERIFY(std::isnan(result->table.rows.back()[c]));
    QVERIFY(childrenNamed(QStringLiteral("ergon-visual")).empty());
  }

  // A viewer left open after its run (the window stays for the user) is still running once
  // the run has ended; quitting it then reaps it at once.
  void aViewerLeftOpenIsReapedWhenQuit() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY(w.open(QStringLiteral(ERGON_MODELS_DIR "/robot-rrp/robot.bgm")));
    QSignalSpy finished(&window, &MainWindow::runFinished);
    QVERIFY(window.startRun(robotWithViewer(window.currentSession()->document(), 1.0)));
    const pid_t viewer = waitForViewer();
    QVERIFY2(viewer > 0, "ergon-visual was not started");
    QVERIFY(finished.wait(kWaitMs));
    QCOMPARE(window.lastRun()->run.status, solver::RunStatus::Finished);
    QTest::qWait(500);
    const char state = processState(viewer);
    QVERIFY2(state != 0 && state != 'Z', "the window did not stay open after its run");

    QVERIFY(quitViewerWindow());
    QTRY_VERIFY_WITH_TIMEOUT(processState(viewer) == 0, 10000);
    QVERIFY(childrenNamed(QStringLiteral("ergon-visual")).empty());
    QVERIFY(window.isVisible());  // the editor goes on
  }
};

QTEST_MAIN(WindowViewerTest)
#include "window_viewer_test.moc"
