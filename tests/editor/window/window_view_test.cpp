// How a diagram is shown and selected through the window: a large diagram opens fitted (the
// robot), a small one at scale 1 and whole; Ctrl+A selects everything of the tab.

#include <QtTest>

#include "canvas/diagram_scene.h"
#include "window/messages_panel.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

// True when every item of the view's scene is inside what the viewport shows.
bool showsEverything(DiagramView& view) {
  const QRectF shown = view.mapToScene(view.viewport()->rect()).boundingRect();
  const QRectF items = view.diagramScene().itemsBoundingRect();
  return shown.adjusted(-1, -1, 1, 1).contains(items);
}

}  // namespace

class WindowViewTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { test::useTestSettings(); }

  void largeDiagramOpensFitted() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    window.resize(1000, 700);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY2(window.openFile(QString(ERGON_MODELS_DIR) + "/robot-rrp/robot.bgm"),
             qPrintable(window.lastError()));
    QCoreApplication::processEvents();
    DiagramView* view = window.currentView();
    QVERIFY(view);
    QVERIFY(view->transform().m11() < 1.0);  // the robot does not fit at scale 1
    QVERIFY(showsEverything(*view));
  }

  void smallDiagramOpensWholeAtScaleOne() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openFile(test::massSpringDamperExample()));
    QCoreApplication::processEvents();
    DiagramView* view = window.currentView();
    QCOMPARE(view->transform().m11(), 1.0);
    QVERIFY(showsEverything(*view));
  }

  // Ctrl+A on the canvas: the five elements and four bonds of the mass-spring-damper.
  void selectAllWithCtrlA() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY(window.openFile(test::massSpringDamperExample()));
    DiagramView* view = window.currentView();
    view->setFocus();
    QTest::keyClick(view, Qt::Key_A, Qt::ControlModifier);
    const edit::Selection s = view->selection();
    QCOMPARE(s.elements.size(), size_t(5));
    QCOMPARE(s.bonds.size(), size_t(4));

    // With the focus in a dock (the messages list) the shortcut still selects the diagram.
    view->setSelection({});
    QVERIFY(view->selection().empty());
    QWidget* messages = window.messages();
    messages->setFocus();
    QTest::keyClick(messages, Qt::Key_A, Qt::ControlModifier);
    QCOMPARE(view->selection().elements.size(), size_t(5));
  }
};

QTEST_MAIN(WindowViewTest)
#include "window_view_test.moc"
