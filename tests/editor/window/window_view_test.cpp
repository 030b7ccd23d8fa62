// How a diagram is shown and selected through the window: a large diagram opens fitted (the
// robot), a small one at scale 1 and whole; Ctrl+A selects everything of the tab; the view
// stays where it is through drops, moves and a dock's resize; zoom to selection; the tool
// bar's buttons keep their places when the Undo entry names a step.

#include <QDockWidget>
#include <QToolBar>
#include <QToolButton>
#include <QtTest>

#include "../canvas/canvas_mouse.h"
#include "canvas/canvas_style.h"
#include "canvas/diagram_scene.h"
#include "canvas/element_item.h"
#include "canvas/symbol_fonts.h"
#include "window/messages_panel.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

// True when every item of the view's scene is inside what the viewport shows.
bool showsEverything(DiagramView& view) {
  const QRectF shown = view.mapToScene(view.viewport()->rect()).boundingRect();
  const QRectF items = view.diagramScene().itemsBoundingRect();
  if (!shown.adjusted(-1, -1, 1, 1).contains(items))
    qInfo("shown %g %g %g %g items %g %g %g %g", shown.left(), shown.top(), shown.right(),
          shown.bottom(), items.left(), items.top(), items.right(), items.bottom());
  return shown.adjusted(-1, -1, 1, 1).contains(items);
}

// Where the centre of element `id` is drawn in the viewport [pixels].
QPointF drawnAt(DiagramView& view, const std::string& id) {
  ElementItem* item = view.diagramScene().elementItem(id);
  return item ? QPointF(view.mapFromScene(item->sceneBoundingRect().center())) : QPointF(-1e9, 0);
}

// The robot opened in `window`, shown at `size` with its docks as they open: the view of its
// tab (null when the window did not show or the file did not open: window.lastError()).
DiagramView* openRobot(MainWindow& window, QSize size) {
  window.resize(size);
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) return nullptr;
  if (!window.openFile(QString(ERGON_MODELS_DIR) + "/robot-rrp/robot.bgm")) return nullptr;
  QCoreApplication::processEvents();
  return window.currentView();
}

// The tool bar's button of the action whose text starts with `text`.
QWidget* toolButton(MainWindow& window, const QString& text) {
  auto* bar = window.findChild<QToolBar*>("toolsBar");
  for (QAction* a : bar->actions())
    if (QString(a->text()).remove('&').startsWith(text)) return bar->widgetForAction(a);
  return nullptr;
}

}  // namespace

class WindowViewTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { test::useTestSettings(); }

  void largeDiagramOpensFitted() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    DiagramView* view = openRobot(window, QSize(1000, 700));
    QVERIFY2(view, qPrintable(window.lastError()));
    QVERIFY(view->transform().m11() < 1.0);  // the robot does not fit at scale 1
    QVERIFY(showsEverything(*view));
  }

  // The robot opened in a window of a laptop's size (1280 x 800, the docks as they open):
  // fitted, what names each element (an instance's id, a bond-graph symbol, a block's id) is
  // drawn, in the symbol font at no less than kMinLabelPixels on screen, and no two elements
  // overlap.
  void largeDiagramIsReadableWhenFitted() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    DiagramView* view = openRobot(window, QSize(1280, 800));
    QVERIFY2(view, qPrintable(window.lastError()));
    QVERIFY(showsEverything(*view));
    const double scale = view->transform().m11();
    const double pixels = screenPixelSize(symbolFont(), scale);
    qInfo("robot fitted at %.3f pixels per unit: titles %.1f pixels high", scale, pixels);
    QVERIFY2(pixels >= kMinLabelPixels, qPrintable(QString::number(pixels)));
    view->viewport()->grab();
    std::vector<std::pair<QString, QRect>> titles;
    for (QGraphicsItem* item : view->diagramScene().items()) {
      auto* element = dynamic_cast<ElementItem*>(item);
      if (!element) continue;
      // What names the element, in the symbol font: a block's id (under its small kind),
      // else the title.
      const ElementSymbol& symbol = element->symbol();
      const QString& title =
          symbol.shape == ElementSymbol::Shape::Block ? symbol.detail : symbol.title;
      if (title.isEmpty()) continue;
      QVERIFY2(element->drawnTexts().contains(title), qPrintable(title));
      titles.emplace_back(title, view->mapFromScene(element->sceneBoundingRect()).boundingRect());
    }
    QVERIFY(titles.size() >= 10);
    for (std::size_t i = 0; i < titles.size(); ++i)
      for (std::size_t j = i + 1; j < titles.size(); ++j)
        QVERIFY2(!titles[i].second.intersects(titles[j].second),
                 qPrintable(titles[i].first + " and " + titles[j].first + " overlap"));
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

  // Drops, a drag and a wider dock do not move what the view shows: the mass stays on the
  // same pixels (the view used to re-centre the grown diagram after each).
  void theViewStaysWhereItIs() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    window.resize(1400, 900);
    QVERIFY(window.openFile(test::massSpringDamperExample()));
    QCoreApplication::processEvents();
    DiagramView* view = window.currentView();
    const QPointF before = drawnAt(*view, "mass");

    // Two drops right of and below the diagram, as the library's drops place them.
    const std::string added =
        view->placeElement(test::libraryElement(window, "C"), QPointF(700, 300));
    QVERIFY(!added.empty());
    view->placeElement(test::libraryElement(window, "R"), QPointF(-400, 500));
    QCoreApplication::processEvents();
    QCOMPARE(drawnAt(*view, "mass"), before);

    // A drag of the new element with the select tool.
    const QPointF from = view->diagramScene().elementItem(added)->sceneBoundingRect().center();
    testing::drag(*view, from, from + QPointF(120, 80));
    QCoreApplication::processEvents();
    const model::Element* moved = window.currentSession()->document().findElement(added);
    QVERIFY(moved && moved->position.x > 750);
    QCOMPARE(drawnAt(*view, "mass"), before);

    // The properties dock made 200 pixels wider: the canvas narrows on its right.
    auto* dock = window.findChild<QDockWidget*>("propertiesDock");
    const int width = dock->width();
    window.resizeDocks({dock}, {width + 200}, Qt::Horizontal);
    QCoreApplication::processEvents();
    QVERIFY(dock->width() > width);
    QCOMPARE(drawnAt(*view, "mass"), before);
  }

  // View > Zoom to selection (Ctrl+9, with the focus in a dock too): the selected element
  // fills the view, whole.
  void zoomToSelection() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY(window.openFile(QString(ERGON_MODELS_DIR) + "/robot-rrp/robot.bgm"));
    QCoreApplication::processEvents();
    DiagramView* view = window.currentView();
    const double fitted = view->transform().m11();
    view->selectElement("link2");
    window.messages()->setFocus();
    QTest::keyClick(window.messages(), Qt::Key_9, Qt::ControlModifier);
    const QRectF element = view->diagramScene().elementItem("link2")->sceneBoundingRect();
    const QRectF shown = view->mapToScene(view->viewport()->rect()).boundingRect();
    QVERIFY(view->transform().m11() > 2 * fitted);
    QVERIFY(shown.contains(element));
    QVERIFY(element.width() > shown.width() / 4 || element.height() > shown.height() / 4);
  }

  // The plots get real room: the bottom docks take two fifths of the window's height when it
  // is first shown (a plot was about 50 pixels tall).
  void plotsHaveRoom() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    window.resize(1280, 860);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCoreApplication::processEvents();
    auto* plots = window.findChild<QDockWidget*>("plotsDock");
    QVERIFY(plots);
    plots->raise();  // as a run does
    QTRY_VERIFY2(plots->height() >= window.height() / 3,
                 qPrintable(QString::number(plots->height())));
  }

  // The Undo button says "Undo" whatever step it undoes (the menu entry and its tooltip name
  // the step), so the buttons after it keep their places.
  void toolBarButtonsKeepTheirPlaces() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QWidget* run = toolButton(window, "Run");
    QVERIFY(run);
    const QRect before = run->geometry();
    DiagramView* view = window.currentView();
    QVERIFY(!view->placeElement(test::libraryElement(window, "C"), QPointF(0, 0)).empty());
    QCoreApplication::processEvents();
    auto* undo = qobject_cast<QToolButton*>(toolButton(window, "Undo"));
    QVERIFY(undo);
    QCOMPARE(undo->text(), QString("Undo"));
    QVERIFY2(undo->toolTip().startsWith("Undo ") && undo->toolTip().size() > 5,
             qPrintable(undo->toolTip()));
    QCOMPARE(run->geometry(), before);
  }
};

QTEST_MAIN(WindowViewTest)
#include "window_view_test.moc"
