// Bend points of bonds, signal links and connections edited with the Select tool and the
// mouse: a double-click on a selected line inserts one, dragging its handle moves it
// (previewed, one undo step, snapped to the grid unless snapping is off), a double-click on the
// handle removes it; each undoes and redoes as one step.

#include <QtTest>
#include <cmath>

#include "canvas/bond_item.h"
#include "canvas/connection_item.h"
#include "canvas/diagram_scene.h"
#include "canvas/diagram_view.h"
#include "canvas/element_item.h"
#include "canvas/link_points.h"
#include "canvas/signal_item.h"
#include "canvas_mouse.h"

using namespace ergon;
using namespace ergon::editor;
using namespace ergon::editor::testing;
using model::ElementKind;

namespace {

// The document's bend points of `link`.
std::vector<model::Point> pointsOf(const edit::Session& session, LinkRef link) {
  const std::vector<model::Point>* points = linkPoints(session.document(), link);
  return points ? *points : std::vector<model::Point>();
}

bool near(const model::Point& p, QPointF q, double tolerance = 1.0) {
  return std::abs(p.x - q.x()) <= tolerance && std::abs(p.y - q.y()) <= tolerance;
}

// The whole sequence on one link running from about (0, 0) to (200, 0) with no bend points.
void editBendPoints(edit::Session& session, DiagramView& view, LinkRef link) {
  DiagramScene& scene = view.diagramScene();
  QGraphicsItem* item = scene.linkItem(link);
  QVERIFY(item != nullptr);
  const std::vector<QPointF>& line = *drawnLine(item);
  QCOMPARE(line.size(), size_t(2));

  // Selected by a click, a double-click on its line inserts a bend point there: one command.
  click(view, {100, 0});
  QVERIFY(item->isSelected());
  QCOMPARE(session.historySize(), size_t(0));
  doubleClick(view, {100, 0});
  QCOMPARE(session.historySize(), size_t(1));
  auto points = pointsOf(session, link);
  QCOMPARE(points.size(), size_t(1));
  QVERIFY(near(points[0], {100, 0}));
  QCOMPARE(line.size(), size_t(3));
  QVERIFY(near(points[0], line[1], 1e-9));
  const model::Point inserted = points[0];

  // Dragging its handle previews the move without touching the document...
  press(view, {100, 0});
  moveTo(view, {120, 30});
  moveTo(view, {135, 55});
  QVERIFY(pointsOf(session, link)[0] == inserted);
  QCOMPARE(session.historySize(), size_t(1));
  QVERIFY(std::abs(line[1].x() - 140) < 1e-9 && std::abs(line[1].y() - 60) < 1e-9);

  // ... and the release makes one command; the point lands on the grid.
  moveTo(view, {141, 58});
  release(view, {143, 61});
  QCOMPARE(session.historySize(), size_t(2));
  points = pointsOf(session, link);
  QCOMPARE(points.size(), size_t(1));
  QCOMPARE(points[0].x, 140.0);
  QCOMPARE(points[0].y, 60.0);
  QCOMPARE(line[1], QPointF(140, 60));
  QVERIFY(item->isSelected());

  // Undo and redo the drag, then the insertion, one step each.
  session.undo();
  QVERIFY(pointsOf(session, link)[0] == inserted);
  QVERIFY(near(inserted, line[1], 1e-9));
  session.undo();
  QVERIFY(pointsOf(session, link).empty());
  QCOMPARE(line.size(), size_t(2));
  session.redo();
  QVERIFY(pointsOf(session, link)[0] == inserted);
  session.redo();
  QCOMPARE(pointsOf(session, link)[0].x, 140.0);
  QCOMPARE(line[1], QPointF(140, 60));

  // Without snapping the point follows the mouse exactly; many moves, still one step.
  view.setSnapToGrid(false);
  drag(view, {140, 60}, {153, 77}, 8);
  QCOMPARE(session.historySize(), size_t(3));
  QCOMPARE(pointsOf(session, link)[0].x, 153.0);
  QCOMPARE(pointsOf(session, link)[0].y, 77.0);
  view.setSnapToGrid(true);

  // Pressing the handle without moving changes nothing.
  click(view, {153, 77});
  QCOMPARE(session.historySize(), size_t(3));

  // A second bend point on the first segment comes before the first one.
  QPointF onFirst = (line[0] + line[1]) / 2;
  doubleClick(view, onFirst);
  QCOMPARE(session.historySize(), size_t(4));
  points = pointsOf(session, link);
  QCOMPARE(points.size(), size_t(2));
  QVERIFY(near(points[0], onFirst));
  QCOMPARE(points[1].x, 153.0);
  session.undo();
  QCOMPARE(pointsOf(session, link).size(), size_t(1));

  // A double-click on the handle removes the point: one command, undone and redone.
  doubleClick(view, {153, 77});
  QCOMPARE(session.historySize(), size_t(4));
  QVERIFY(pointsOf(session, link).empty());
  QCOMPARE(line.size(), size_t(2));
  session.undo();
  QCOMPARE(pointsOf(session, link).size(), size_t(1));
  QCOMPARE(pointsOf(session, link)[0].y, 77.0);
  session.redo();
  QVERIFY(pointsOf(session, link).empty());
}

// An effort source at (0, 0) bonded to a 0-junction at (200, 0) through `bends`.
model::Component bondDocument(const std::vector<model::Point>& bends) {
  model::Component doc;
  doc.elements = {element("se", ElementKind::Se, 0, 0),
                  element("j", ElementKind::ZeroJunction, 200, 0)};
  doc.bonds.push_back({{"se", ""}, {"j", ""}, bends});
  return doc;
}

// Two instances joined by a connection from the right side of "l" (its bundle port at
// (0, 0)) to the left side of "r" (at (200, 0)).
model::Component connectionDocument() {
  auto bundle = [](const std::string& id) {
    model::Element b = element(id, ElementKind::Bundle, 0, 0);
    b.properties["members"] =
        model::Value::parse(R"([{"name": "f", "bond": 1, "direction": "in"}])");
    return b;
  };
  auto left = std::make_shared<model::Component>();
  left->elements = {element("p", ElementKind::PowerPort, 0, 0), bundle("b")};
  auto right = std::make_shared<model::Component>();
  right->elements = {bundle("a")};
  model::Component doc;
  doc.definitions["L"] = left;
  doc.definitions["R"] = right;
  model::Element l = element("l", ElementKind::Component, -20, 0);
  l.properties["ref"] = "#L";
  model::Element r = element("r", ElementKind::Component, 220, 0);
  r.properties["ref"] = "#R";
  doc.elements = {l, r};
  doc.connections.push_back({{"l", "b"}, {"r", "a"}, {}});
  return doc;
}

}  // namespace

class CanvasBendPointsTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void bondBendPoints();
  void signalBendPoints();
  void connectionBendPoints();
  void handlesOnlyOnSelectedLinks();
  void handleDrawnAndEscapeAbandonsDrag();
};

void CanvasBendPointsTest::bondBendPoints() {
  const model::Component doc = bondDocument({});
  edit::Session session(doc);
  DiagramView view(session, {});
  prepare(view);
  editBendPoints(session, view, {LinkRef::Kind::Bond, 0});
}

void CanvasBendPointsTest::signalBendPoints() {
  model::Component doc;
  model::Element a = element("a", ElementKind::Gain, 0, 0);
  model::Element b = element("b", ElementKind::Gain, 200, 0);
  a.properties["k"] = 2.0;
  b.properties["k"] = 3.0;
  doc.elements = {a, b};
  doc.signals.push_back({{"a", ""}, {"b", ""}, {}});
  edit::Session session(doc);
  DiagramView view(session, {});
  prepare(view);
  editBendPoints(session, view, {LinkRef::Kind::Signal, 0});
}

void CanvasBendPointsTest::connectionBendPoints() {
  const model::Component doc = connectionDocument();
  edit::Session session(doc);
  DiagramView view(session, {});
  prepare(view);
  QPointF from, to;
  QVERIFY(view.diagramScene().elementItem("l")->slotPosition("b", &from));
  QVERIFY(view.diagramScene().elementItem("r")->slotPosition("a", &to));
  QCOMPARE(from.y(), 0.0);
  QCOMPARE(to.y(), 0.0);
  editBendPoints(session, view, {LinkRef::Kind::Connection, 0});
}

void CanvasBendPointsTest::handlesOnlyOnSelectedLinks() {
  const model::Component doc = bondDocument({{100, 40}});
  edit::Session session(doc);
  DiagramView view(session, {});
  prepare(view);

  // Nothing selected: a drag from the bend point selects the bond and moves nothing.
  drag(view, {100, 40}, {160, 100}, 6);
  QCOMPARE(session.historySize(), size_t(0));
  QVERIFY(view.selection().bonds == std::vector<int>{0});

  // Selected, its handle drags; moving both end elements takes the point along.
  drag(view, {100, 40}, {160, 100}, 6);
  QCOMPARE(session.historySize(), size_t(1));
  QVERIFY(session.document().bonds[0].points[0] == (model::Point{160, 100}));
  view.setSelection({{"se", "j"}, {}, {}, {}});
  drag(view, {0, 0}, {20, 20}, 4);
  QVERIFY(session.document().bonds[0].points[0] == (model::Point{180, 120}));
  QCOMPARE(view.diagramScene().bondItem(0)->line()[1], QPointF(180, 120));

  // A double-click on an unselected bond's line only selects it (its first click does).
  view.setSelection({});
  doubleClick(view, {100, 70});
  QVERIFY(view.selection().bonds == std::vector<int>{0});
  QCOMPARE(session.historySize(), size_t(2));
  QCOMPARE(session.document().bonds[0].points.size(), size_t(1));
}

void CanvasBendPointsTest::handleDrawnAndEscapeAbandonsDrag() {
  const model::Component doc = bondDocument({{100, 40}});
  edit::Session session(doc);
  DiagramView view(session, {});
  prepare(view);
  BondItem* bond = view.diagramScene().bondItem(0);

  // Selected, the bond draws a white handle over its bend point (the line's ink otherwise).
  view.setGridVisible(false);
  auto lightnessAtBend = [&] {
    QImage image(view.viewport()->size(), QImage::Format_ARGB32);
    image.fill(Qt::black);
    view.viewport()->render(&image);
    return image.pixelColor(view.mapFromScene(QPointF(100, 40))).lightness();
  };
  int unselected = lightnessAtBend();
  view.setSelection({{}, {0}, {}, {}});
  int selected = lightnessAtBend();
  QVERIFY2(unselected < 200 && selected > 245,
           qPrintable(QString("%1 %2").arg(unselected).arg(selected)));

  // Escape during the drag: the preview goes, no command, the release does nothing.
  press(view, {100, 40});
  moveTo(view, {140, 80});
  QCOMPARE(bond->line()[1], QPointF(140, 80));
  QTest::keyClick(&view, Qt::Key_Escape);
  QCOMPARE(bond->line()[1], QPointF(100, 40));
  release(view, {140, 80});
  QCOMPARE(session.historySize(), size_t(0));
  QVERIFY(session.document().bonds[0].points[0] == (model::Point{100, 40}));
}

QTEST_MAIN(CanvasBendPointsTest)
#include "canvas_bend_points_test.moc"
