// Problems on the canvas are problems only: after a good run of the robot its notes (the
// start values the constraints fix, naming link1's states; the outputs that need the ipc
// block 'visual' connected) are listed but mark nothing, while a warning of the same run
// (an output block in the top component) outlines the element it names, the message in its
// tooltip. That the notes name those elements is checked with the window's own reading of
// a message (messageTargets, as a click on the message selects), so they would be marked
// if they counted as problems.

#include <QSignalSpy>
#include <QtTest>

#include "canvas/diagram_scene.h"
#include "canvas/element_item.h"
#include "window/message_targets.h"
#include "window/messages_panel.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

// The messages of the shown document that contain `text`.
QStringList messagesWith(MainWindow& window, const QString& text) {
  QStringList found;
  for (const QString& m : window.messages()->messages())
    if (m.contains(text)) found << m;
  return found;
}

}  // namespace

class WindowProblemMarksTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { test::useTestSettings(); }

  void notesAreNotMarkedWarningsAre() {
    test::QuietWindow w;
    QVERIFY(w.open(QString(ERGON_MODELS_DIR) + "/robot-rrp/robot.bgm"));
    MainWindow& window = w.window;
    DiagramView* view = window.currentView();
    DiagramScene& scene = view->diagramScene();

    // An output block in the top component: a warning that names it.
    const std::string block =
        view->placeElement(test::libraryElement(window, "output"), QPointF(600, 400));
    QVERIFY(!block.empty());

    // A short run, not coupled to the 3D view.
    RunParameters params = defaultRunParameters(window.currentSession()->document());
    params.tEnd = 0.5;
    params.step = 0.05;
    QSignalSpy finished(&window, &MainWindow::runFinished);
    QVERIFY(window.startRun(params));
    QVERIFY(finished.wait(120000));
    QVERIFY2(!messagesWith(window, "run 1 finished").isEmpty(),
             qPrintable(window.messages()->messages().join('\n')));

    // The notes are there, once each, and name link1 and the ipc block.
    const QStringList fixed = messagesWith(window, "the constraints fix the start of");
    const QStringList ipc = messagesWith(window, "need ipc block 'visual'");
    QCOMPARE(fixed.size(), 1);
    QCOMPARE(ipc.size(), 1);
    QVERIFY2(messageTargets(fixed.front()).front().startsWith("link1."),
             qPrintable(messageTargets(fixed.front()).join(", ")));
    QVERIFY2(messageTargets(ipc.front()).contains("visual"),
             qPrintable(messageTargets(ipc.front()).join(", ")));

    // Notes are no problems: neither is marked, nor any element but the block.
    const QStringList problems = window.messages()->problems(window.messages()->shownDocument());
    QVERIFY2(!problems.contains(fixed.front()) && !problems.contains(ipc.front()),
             qPrintable(problems.join('\n')));
    for (const auto& element : window.currentSession()->document().elements) {
      ElementItem* item = scene.elementItem(element.id);
      QVERIFY(item);
      if (element.id == block) continue;
      QVERIFY2(item->problems().isEmpty(),
               qPrintable(QString::fromStdString(element.id) + ": " + item->problems().join('\n')));
    }
    QVERIFY(scene.problems().count("link1") == 0 && scene.problems().count("visual") == 0);

    // The warning is: the block is outlined, the message in its tooltip.
    ElementItem* marked = scene.elementItem(block);
    QCOMPARE(marked->problems().size(), 1);
    QVERIFY2(marked->problems().front().contains("has no effect"),
             qPrintable(marked->problems().front()));
    QVERIFY(problems.contains(marked->problems().front()));
    QVERIFY2(scene.toolTipAt(marked->scenePos()).contains("has no effect"),
             qPrintable(scene.toolTipAt(marked->scenePos())));
  }
};

QTEST_MAIN(WindowProblemMarksTest)
#include "window_problem_marks_test.moc"
