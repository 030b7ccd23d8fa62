// Replaying a run in the 3D view: the model's visual script is found from its ipc block, the
// action is offered after a run of a model that has one, and without a display (these tests
// run offscreen) it says so instead of starting a window.

#include <QAction>
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "window/main_window.h"
#include "window/replay_command.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

const QString kRobot = QString(ERGON_MODELS_DIR) + "/robot-rrp/robot.bgm";

}  // namespace

class WindowReplayTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { test::useTestSettings(); }

  // The script is the ipc block's, relative to the model file; none for a model without one.
  void scriptComesFromTheIpcBlock() {
    const model::Component robot = model::loadComponentFile(kRobot.toStdString());
    QCOMPARE(visualScriptOf(robot, kRobot),
             QDir::cleanPath(QString(ERGON_MODELS_DIR) + "/robot-rrp/robot.visual"));
    const QString msd = QString(ERGON_MODELS_DIR) + "/examples/mass-spring-damper.bgm";
    QVERIFY(visualScriptOf(model::loadComponentFile(msd.toStdString()), msd).isEmpty());
  }

  // After a run of the robot the action is on; without a display it reports why and writes
  // nothing; a model without a script is refused by name.
  void replayIsOfferedAfterARunAndNeedsADisplay() {
    qunsetenv("DISPLAY");
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    QVERIFY2(window.openFile(kRobot), qPrintable(window.lastError()));
    auto* replay = window.findChild<QAction*>("replayAction");
    QVERIFY(replay);
    QVERIFY(!replay->isEnabled());

    RunParameters params = defaultRunParameters(model::loadComponentFile(kRobot.toStdString()));
    params.tEnd = 1.0;
    QSignalSpy finished(&window, &MainWindow::runFinished);
    QVERIFY(window.startRun(params));
    QVERIFY(finished.wait(60000));
    QVERIFY(window.lastRun());
    QVERIFY(replay->isEnabled());

    QString error;
    const QString csv = dir.filePath("replay.csv");
    const model::Component robot = model::loadComponentFile(kRobot.toStdString());
    QVERIFY(!replayInVisualizer(robot, kRobot, window.lastRun()->table, csv, &error));
    QCOMPARE(error, QString("replay in the 3D view needs a display"));
    QVERIFY(!QFile::exists(csv));

    const QString msd = QString(ERGON_MODELS_DIR) + "/examples/mass-spring-damper.bgm";
    QVERIFY(!replayInVisualizer(model::loadComponentFile(msd.toStdString()), msd,
                                window.lastRun()->table, csv, &error));
    QCOMPARE(error, QString("the model has no ipc block with a visual script"));
  }
};

QTEST_MAIN(WindowReplayTest)
#include "window_replay_test.moc"
