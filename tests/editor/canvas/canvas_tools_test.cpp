// The canvas tools driven with simulated mouse events: placing elements, drawing bonds and
// signal links, moving with a drag (one undo step), rubber-band selection, double-click on
// an instance, panning.

#include <QScrollBar>
#include <QSignalSpy>
#include <QtTest>
#include <cmath>

#include "canvas/bond_item.h"
#include "canvas/canvas_style.h"
#include "canvas/diagram_scene.h"
#include "canvas/diagram_view.h"
#include "canvas/element_item.h"
#include "canvas_mouse.h"

using namespace ergon;
using namespace ergon::editor;
using namespace ergon::editor::testing;
using model::ElementKind;

class CanvasToolsTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void placeAndDrawBonds();
  void dragIsOneUndoStep();
  void snapAndGridCanBeTurnedOff();
  void rubberBandSelects();
  void clickSelectsBondAndReverses();
  void drawSignal();
  void doubleClickOpensInstance();
  void middleButtonPans();
};

void CanvasToolsTest::placeAndDrawBonds() {
  edit::Session session;
  DiagramView view(session, {});
  prepare(view);

  // Place an Se, a 1-junction and a C with the PlaceElement tool.
  view.setTool(DiagramView::Tool::PlaceElement);
  model::Element proto;
  proto.kind = ElementKind::Se;
  view.setPlacementPrototype(proto);
  click(view, {0, 100});
  proto.kind = ElementKind::OneJunction;
  view.setPlacementPrototype(proto);
  click(view, {100, 100});
  proto.kind = ElementKind::C;
  view.setPlacementPrototype(proto);
  click(view, {200, 100});
  const auto& doc = session.document();
  QCOMPARE(doc.elements.size(), size_t(3));
  QCOMPARE(session.historySize(), size_t(3));
  QVERIFY(doc.elements[0].kind == ElementKind::Se);
  QVERIFY(doc.elements[2].kind == ElementKind::C);
  QCOMPARE(doc.elements[1].position.x, 100.0);
  QCOMPARE(doc.elements[1].position.y, 100.0);
  const std::string se = doc.elements[0].id, j = doc.elements[1].id, c = doc.elements[2].id;
  QVERIFY(view.diagramScene().elementItem(c) != nullptr);

  // Drag bonds Se -> 1 and 1 -> C: each one command.
  view.setTool(DiagramView::Tool::DrawBond);
  drag(view, {0, 100}, {100, 100});
  QCOMPARE(session.historySize(), size_t(4));
  drag(view, {100, 100}, {200, 100});
  QCOMPARE(session.historySize(), size_t(5));
  QCOMPARE(doc.bonds.size(), size_t(2));
  QCOMPARE(doc.bonds[0].from.element, se);
  QCOMPARE(doc.bonds[0].to.element, j);
  QCOMPARE(doc.bonds[1].from.element, j);
  QCOMPARE(doc.bonds[1].to.element, c);

  // The half-arrows point at the `to` ends, the barb behind the tip on its left (up here).
  for (int b = 0; b < 2; ++b) {
    BondItem* item = view.diagramScene().bondItem(b);
    QVERIFY(item != nullptr);
    QPointF from = b == 0 ? QPointF(0, 100) : QPointF(100, 100);
    QPointF to = b == 0 ? QPointF(100, 100) : QPointF(200, 100);
    QVERIFY(distance(item->halfArrowTip(), to) < distance(item->halfArrowTip(), from));
    QVERIFY(item->halfArrowBarb().x() < item->halfArrowTip().x());
    QVERIFY(item->halfArrowBarb().y() < item->halfArrowTip().y());
    // The line ends at the symbols' outlines, not at their centres.
    QVERIFY(distance(item->line().back(), to) > 3.0);
    QVERIFY(distance(item->line().back(), to) < 40.0);
  }

  // A drag onto empty space or onto the same element adds nothing.
  drag(view, {200, 100}, {300, 250});
  drag(view, {100, 100}, {104, 104});
  QCOMPARE(doc.bonds.size(), size_t(2));
  QCOMPARE(session.historySize(), size_t(5));
}

void CanvasToolsTest::dragIsOneUndoStep() {
  model::Component doc;
  doc.elements = {element("j", ElementKind::OneJunction, 0, 0), element("c", ElementKind::C, 100, 0)};
  doc.bonds.push_back({{"j", ""}, {"c", ""}, {}});
  edit::Session session(doc);
  DiagramView view(session, {});
  prepare(view);
  ElementItem* item = view.diagramScene().elementItem("c");
  BondItem* bond = view.diagramScene().bondItem(0);
  QPointF endBefore = bond->line().back();

  // Ten mouse moves, one command; the element lands on the grid.
  drag(view, {100, 0}, {163, 41}, 10);
  const model::Element* c = session.document().findElement("c");
  QCOMPARE(c->position.x, 160.0);
  QCOMPARE(c->position.y, 40.0);
  QCOMPARE(session.historySize(), size_t(1));
  QVERIFY(view.selection().elements == std::vector<std::string>{"c"});

  // The same items, redrawn (no rebuild per mouse move); the bond follows.
  QCOMPARE(view.diagramScene().elementItem("c"), item);
  QCOMPARE(view.diagramScene().bondItem(0), bond);
  QCOMPARE(item->pos(), QPointF(160, 40));
  QVERIFY(distance(bond->line().back(), endBefore) > 50.0);

  // Undo puts it back in one step; a second drag is a second step.
  session.undo();
  QCOMPARE(session.document().findElement("c")->position.x, 100.0);
  QCOMPARE(item->pos(), QPointF(100, 0));
  drag(view, {100, 0}, {100, 60}, 5);
  drag(view, {100, 60}, {100, 120}, 5);
  QCOMPARE(session.historySize(), size_t(2));
  QCOMPARE(session.document().findElement("c")->position.y, 120.0);

  // A plain click moves nothing.
  click(view, {100, 120});
  QCOMPARE(session.historySize(), size_t(2));
}

void CanvasToolsTest::snapAndGridCanBeTurnedOff() {
  model::Component doc;
  doc.elements = {element("c", ElementKind::C, 0, 0)};
  edit::Session session(doc);
  DiagramView view(session, {});
  prepare(view);

  // Without snapping the element follows the mouse exactly (one pixel = one unit here).
  view.setSnapToGrid(false);
  drag(view, {0, 0}, {33, 17}, 5);
  QCOMPARE(session.document().findElement("c")->position.x, 33.0);
  QCOMPARE(session.document().findElement("c")->position.y, 17.0);

  // The grid is drawn behind the items, and not when turned off.
  auto gridPixels = [&] {
    QImage image(view.viewport()->size(), QImage::Format_ARGB32);
    image.fill(Qt::black);
    view.viewport()->render(&image);
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        int l = image.pixelColor(x, y).lightness();
        if (l > 180 && l < 250) ++n;  // light grey: grid lines, not ink, not paper
      }
    return n;
  };
  int withGrid = gridPixels();
  view.setGridVisible(false);
  int without = gridPixels();  // only the text's antialiased edges
  QVERIFY2(withGrid > 5000 && without < 1000, qPrintable(QString("%1 %2").arg(withGrid).arg(without)));
}

void CanvasToolsTest::rubberBandSelects() {
  model::Component doc;
  doc.elements = {element("a", ElementKind::C, 0, 0), element("b", ElementKind::R, 60, 0),
                  element("far", ElementKind::I, 200, 200)};
  edit::Session session(doc);
  DiagramView view(session, {});
  prepare(view);

  // A band over a and b selects them and nothing else; no command.
  drag(view, {-40, -40}, {100, 40}, 6);
  QVERIFY(view.selection().elements == (std::vector<std::string>{"a", "b"}));
  QCOMPARE(session.historySize(), size_t(0));

  // Ctrl-click adds far; a click on empty space clears the selection.
  click(view, {200, 200}, Qt::ControlModifier);
  QCOMPARE(view.selection().elements.size(), size_t(3));
  click(view, {-200, -200});
  QVERIFY(view.selection().empty());

  // Dragging a multi-selection moves all of it in one command.
  drag(view, {-40, -40}, {100, 40}, 6);
  drag(view, {0, 0}, {40, 40}, 4);
  QCOMPARE(session.document().findElement("a")->position.x, 40.0);
  QCOMPARE(session.document().findElement("b")->position.x, 100.0);
  QCOMPARE(session.document().findElement("far")->position.x, 200.0);
  QCOMPARE(session.historySize(), size_t(1));
}

void CanvasToolsTest::clickSelectsBondAndReverses() {
  model::Component doc;
  doc.elements = {element("se", ElementKind::Se, 0, 0), element("j", ElementKind::ZeroJunction, 100, 0)};
  doc.bonds.push_back({{"se", ""}, {"j", ""}, {}});
  edit::Session session(doc);
  DiagramView view(session, {});
  prepare(view);

  // Click on the bond's middle selects it.
  click(view, {50, 0});
  QVERIFY(view.selection().bonds == std::vector<int>{0});
  QVERIFY(view.selection().elements.empty());

  // Reverse: the half-arrow now points at the source.
  view.reverseSelectedBonds();
  QCOMPARE(session.document().bonds[0].from.element, std::string("j"));
  QCOMPARE(session.document().bonds[0].to.element, std::string("se"));
  BondItem* bond = view.diagramScene().bondItem(0);
  QVERIFY(distance(bond->halfArrowTip(), {0, 0}) < distance(bond->halfArrowTip(), {100, 0}));
  QVERIFY(bond->halfArrowBarb().x() > bond->halfArrowTip().x());
  QVERIFY(view.selection().bonds == std::vector<int>{0});  // still selected
  session.undo();
  QCOMPARE(session.document().bonds[0].to.element, std::string("j"));
  QVERIFY(distance(bond->halfArrowTip(), {100, 0}) < distance(bond->halfArrowTip(), {0, 0}));
}

void CanvasToolsTest::drawSignal() {
  model::Component doc;
  model::Element gain = element("g", ElementKind::Gain, 100, 0);
  gain.properties["k"] = 2.0;
  doc.elements = {element("c1", ElementKind::C, 0, 0), gain};
  edit::Session session(doc);
  DiagramView view(session, {});
  prepare(view);

  // From the C (its charge q) to the gain: one signal link with a full arrowhead.
  view.setTool(DiagramView::Tool::DrawSignal);
  drag(view, {0, 0}, {100, 0});
  QCOMPARE(session.document().signals.size(), size_t(1));
  QCOMPARE(session.document().signals[0].from.text(), std::string("c1.q"));
  QCOMPARE(session.document().signals[0].to.text(), std::string("g"));
  QCOMPARE(view.diagramScene().signalItemCount(), 1);

  // A bond cannot end at a signal block: nothing is added, the tool says why.
  QSignalSpy messages(&view, &DiagramView::message);
  view.setTool(DiagramView::Tool::DrawBond);
  drag(view, {0, 0}, {100, 0});
  QCOMPARE(session.document().bonds.size(), size_t(0));
  QCOMPARE(messages.count(), 1);
}

void CanvasToolsTest::doubleClickOpensInstance() {
  model::Component doc;
  auto cell = std::make_shared<model::Component>();
  cell->elements = {element("a", ElementKind::PowerPort, 0, 0), element("c", ElementKind::C, 100, 0)};
  cell->bonds.push_back({{"a", ""}, {"c", ""}, {}});
  doc.definitions["Cell"] = cell;
  model::Element instance = element("cell1", ElementKind::Component, 0, 0);
  instance.properties["ref"] = "#Cell";
  doc.elements = {instance, element("j", ElementKind::OneJunction, -120, 0)};
  doc.bonds.push_back({{"j", ""}, {"cell1", "a"}, {}});
  edit::Session session(doc);
  DiagramView view(session, {});
  prepare(view);

  // The instance shows the port of its definition; the bond attaches there.
  ElementItem* item = view.diagramScene().elementItem("cell1");
  QVERIFY(item != nullptr);
  QCOMPARE(item->symbol().ports.size(), size_t(1));
  QCOMPARE(item->symbol().ports[0].name, std::string("a"));
  QPointF slot;
  QVERIFY(item->slotPosition("a", &slot));
  QVERIFY(std::abs(distance(view.diagramScene().bondItem(0)->line().back(), slot) - kPortRadius) < 1e-9);

  // Double-click asks to open its component.
  QSignalSpy open(&view, &DiagramView::openComponentRequested);
  doubleClick(view, {0, 0});
  QCOMPARE(open.count(), 1);
  QCOMPARE(open.at(0).at(0).toString(), QString("cell1"));
  QCOMPARE(open.at(0).at(1).toString(), QString("#Cell"));
}

void CanvasToolsTest::middleButtonPans() {
  model::Component doc;
  doc.elements = {element("c", ElementKind::C, 0, 0)};
  edit::Session session(doc);
  DiagramView view(session, {});
  view.resize(400, 300);
  view.setSceneRect(-5000, -5000, 10000, 10000);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  int h = view.horizontalScrollBar()->value(), v = view.verticalScrollBar()->value();

  // Middle drag by (-100, -50) pixels scrolls by as much; no command.
  auto at = [&](QEvent::Type type, QPoint p, Qt::MouseButtons buttons) {
    QMouseEvent e(type, QPointF(p), QPointF(view.viewport()->mapToGlobal(p)),
                  type == QEvent::MouseMove ? Qt::NoButton : Qt::MiddleButton, buttons, Qt::NoModifier);
    QApplication::sendEvent(view.viewport(), &e);
  };
  at(QEvent::MouseButtonPress, {200, 150}, Qt::MiddleButton);
  at(QEvent::MouseMove, {150, 125}, Qt::MiddleButton);
  at(QEvent::MouseMove, {100, 100}, Qt::MiddleButton);
  at(QEvent::MouseButtonRelease, {100, 100}, Qt::NoButton);
  QCOMPARE(view.horizontalScrollBar()->value(), h + 100);
  QCOMPARE(view.verticalScrollBar()->value(), v + 50);
  QCOMPARE(session.historySize(), size_t(0));

  // The Pan tool does the same with the left button.
  view.setTool(DiagramView::Tool::Pan);
  drag(view, view.mapToScene(QPoint(200, 150)), view.mapToScene(QPoint(180, 150)), 1);
  QVERIFY(view.horizontalScrollBar()->value() != h + 100);
}

QTEST_MAIN(CanvasToolsTest)
#include "canvas_tools_test.moc"
