// Orthogonal routing of bonds, signal links and connections: every drawn segment is horizontal
// or vertical, each end sits on its port (a side of the symbol, or a port marker's rim) and
// leaves it perpendicular to that side, routes go round element boxes, the user's bend points
// are vertices of the route and survive moves; moves and bend-point edits undo. Each check is
// computed here from the symbols' boxes and slots, not from the router.

#include <QtTest>
#include <cmath>

#include "canvas/bond_item.h"
#include "canvas/canvas_style.h"
#include "canvas/connection_item.h"
#include "canvas/diagram_scene.h"
#include "canvas/diagram_view.h"
#include "canvas/element_item.h"
#include "canvas/link_points.h"
#include "canvas/signal_item.h"
#include "canvas_mouse.h"
#include "ergon/model/bgm_file.h"

using namespace ergon;
using namespace ergon::editor;
using namespace ergon::editor::testing;
using model::ElementKind;

namespace {

constexpr double kTight = 1e-9;

// True when every segment of `line` is horizontal or vertical.
bool allAxisAligned(const std::vector<QPointF>& line) {
  for (size_t i = 1; i < line.size(); ++i) {
    const QPointF d = line[i] - line[i - 1];
    if (std::abs(d.x()) > kTight && std::abs(d.y()) > kTight) return false;
  }
  return true;
}

// True when [a1, a2] and the open interval (b1, b2) overlap in more than a point (a single
// point when a1 == a2: inside the interval).
bool overlaps(double a1, double a2, double b1, double b2) {
  if (a1 == a2) return a1 > b1 && a1 < b2;
  return std::max(a1, b1) < std::min(a2, b2);
}

// True when the axis-aligned segment a-b passes through the inside of `box`.
bool crossesInside(QPointF a, QPointF b, const QRectF& box) {
  return overlaps(std::min(a.x(), b.x()), std::max(a.x(), b.x()), box.left(), box.right()) &&
         overlaps(std::min(a.y(), b.y()), std::max(a.y(), b.y()), box.top(), box.bottom());
}

// `end` (with `next` the following vertex of the route) sits on element `id`'s port `port`
// and leaves it perpendicular to its side: at a slot, a marker radius out from the slot
// along the line; else on a side of the symbol's box, going outward from that side.
QString endProblem(const DiagramScene& scene, const std::string& id, const std::string& port,
                   QPointF end, QPointF next) {
  const ElementItem* item = scene.elementItem(id);
  if (item == nullptr) return QString("no element %1").arg(QString::fromStdString(id));
  const QPointF out = next - end;
  QPointF slot;
  if (item->slotPosition(port, &slot)) {
    const QPointF radial = end - slot;
    if (std::abs(distance(end, slot) - kPortRadius) > 1e-6)
      return QString("%1.%2: end %3 from its slot")
          .arg(QString::fromStdString(id), QString::fromStdString(port))
          .arg(distance(end, slot));
    // Outward along the marker's radius, which is perpendicular to the side.
    if (std::abs(radial.x() * out.y() - radial.y() * out.x()) > 1e-6 ||
        radial.x() * out.x() + radial.y() * out.y() <= 0)
      return QString("%1.%2 not left outward")
          .arg(QString::fromStdString(id), QString::fromStdString(port));
    return {};
  }
  const QRectF box = item->mapRectToScene(item->symbol().body.adjusted(-1, -1, 1, 1));
  const bool left =
      std::abs(end.x() - box.left()) < 1e-6 && out.x() < 0 && std::abs(out.y()) < kTight;
  const bool right =
      std::abs(end.x() - box.right()) < 1e-6 && out.x() > 0 && std::abs(out.y()) < kTight;
  const bool top =
      std::abs(end.y() - box.top()) < 1e-6 && out.y() < 0 && std::abs(out.x()) < kTight;
  const bool bottom =
      std::abs(end.y() - box.bottom()) < 1e-6 && out.y() > 0 && std::abs(out.x()) < kTight;
  const bool onBox = end.x() >= box.left() - 1e-6 && end.x() <= box.right() + 1e-6 &&
                     end.y() >= box.top() - 1e-6 && end.y() <= box.bottom() + 1e-6;
  if (!onBox || !(left || right || top || bottom))
    return QString("%1: end (%2, %3) is not on a side of its box leaving it outward")
        .arg(QString::fromStdString(id))
        .arg(end.x())
        .arg(end.y());
  return {};
}

// Every bond, link and connection of the scene routed as it should be; "" when so.
QString routingProblems(const DiagramScene& scene, const model::Component& c) {
  QStringList problems;
  auto check = [&](const QString& what, const std::vector<QPointF>& line,
                   const std::vector<QPointF>& route, const model::Endpoint& from,
                   const model::Endpoint& to, const std::vector<model::Point>& bends) {
    if (route.size() < 2) {
      problems << what + ": not drawn";
      return;
    }
    if (!allAxisAligned(route)) problems << what + ": a segment is neither horizontal nor vertical";
    if (distance(route.front(), line.front()) > kTight ||
        distance(route.back(), line.back()) > kTight)
      problems << what + ": the route's ends are not the line's";
    const QString a = endProblem(scene, from.element, from.port, route.front(), route[1]);
    const QString b = endProblem(scene, to.element, to.port, route.back(), route[route.size() - 2]);
    if (!a.isEmpty()) problems << what + ": " + a;
    if (!b.isEmpty()) problems << what + ": " + b;
    // The bend points, in order, are vertices of the route.
    size_t at = 0;
    for (const model::Point& p : bends) {
      while (at < route.size() && distance(route[at], QPointF(p.x, p.y)) > kTight)
        ++at;
      if (at == route.size()) problems << what + ": a bend point is not on the route";
    }
  };
  for (size_t i = 0; i < c.bonds.size(); ++i) {
    const BondItem* item = scene.bondItem(static_cast<int>(i));
    check(QString("bond %1").arg(i), item->line(), item->route(), c.bonds[i].from, c.bonds[i].to,
          c.bonds[i].points);
  }
  for (size_t i = 0; i < c.signals.size(); ++i) {
    const SignalItem* item = scene.signalItem(static_cast<int>(i));
    check(QString("signal %1").arg(i), item->line(), item->route(), c.signals[i].from,
          c.signals[i].to, c.signals[i].points);
  }
  for (size_t i = 0; i < c.connections.size(); ++i) {
    const ConnectionItem* item = scene.connectionItem(static_cast<int>(i));
    check(QString("connection %1").arg(i), item->line(), item->route(), c.connections[i].from,
          c.connections[i].to, c.connections[i].points);
  }
  return problems.join("; ");
}

// A bundle port element with one bond member.
model::Element bundle(const std::string& id, double x, double y) {
  model::Element b = element(id, ElementKind::Bundle, x, y);
  b.properties["members"] = model::Value::parse(R"([{"name": "f", "bond": 1, "direction": "in"}])");
  return b;
}

// Bonds (one with a bend point), a signal link and a connection between two instances'
// bundles, spread so that the routes must turn.
model::Component mixedDocument() {
  model::Component doc;
  auto left = std::make_shared<model::Component>();
  left->elements = {bundle("b", 0, 0)};
  auto right = std::make_shared<model::Component>();
  right->elements = {bundle("a", 0, 0)};
  doc.definitions["L"] = left;
  doc.definitions["R"] = right;
  model::Element l = element("l", ElementKind::Component, -200, 160);
  l.properties["ref"] = "#L";
  model::Element r = element("r", ElementKind::Component, 60, 240);
  r.properties["ref"] = "#R";
  model::Element c = element("c", ElementKind::C, 200, 140);
  c.properties["C"] = 1.0;
  model::Element i = element("i", ElementKind::I, 320, -60);
  i.properties["I"] = 1.0;
  model::Element g = element("g", ElementKind::Gain, 340, 160);
  g.properties["k"] = 2.0;
  doc.elements = {element("se", ElementKind::Se, -100, -40),
                  element("j", ElementKind::OneJunction, 100, 20),
                  c,
                  i,
                  g,
                  l,
                  r};
  doc.bonds.push_back({{"se", ""}, {"j", ""}, {}});
  doc.bonds.push_back({{"j", ""}, {"c", ""}, {}});
  doc.bonds.push_back({{"j", ""}, {"i", ""}, {{220, -100}}});
  doc.signals.push_back({{"c", "q"}, {"g", ""}, {}});
  doc.connections.push_back({{"l", "b"}, {"r", "a"}, {}});
  return doc;
}

}  // namespace

class CanvasRoutingTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void straightByDefaultOrthogonalOnRequest();
  void routesStayOrthogonalWhenElementsMove();
  void routesGoRoundBoxes();
  void bendPointsSurviveMovesAndEdits();
  void theRobotRoutesWhole();
};

void CanvasRoutingTest::straightByDefaultOrthogonalOnRequest() {
  edit::Session session(mixedDocument());
  DiagramView view(session, {});
  prepare(view);
  DiagramScene& scene = view.diagramScene();

  // Straight: the drawn polyline is the line itself (ends and bend points).
  QVERIFY(!view.orthogonalRouting());
  QVERIFY(scene.bondItem(1)->route() == scene.bondItem(1)->line());
  QVERIFY(!allAxisAligned(scene.bondItem(0)->route()));

  // Orthogonal: every line routed; back to straight draws the lines again.
  view.setOrthogonalRouting(true);
  QVERIFY(view.orthogonalRouting());
  const QString problems = routingProblems(scene, session.document());
  QVERIFY2(problems.isEmpty(), qPrintable(problems));
  view.setOrthogonalRouting(false);
  QVERIFY(scene.bondItem(0)->route() == scene.bondItem(0)->line());
  QCOMPARE(scene.bondItem(0)->line().size(), size_t(2));
}

void CanvasRoutingTest::routesStayOrthogonalWhenElementsMove() {
  edit::Session session(mixedDocument());
  DiagramView view(session, {});
  prepare(view);
  view.setOrthogonalRouting(true);
  DiagramScene& scene = view.diagramScene();
  const std::vector<QPointF> before = scene.bondItem(1)->route();

  // Drag the junction (three bonds on it) and an instance (its connection) with the mouse.
  drag(view, {100, 20}, {180, -120}, 8);
  QCOMPARE(session.historySize(), size_t(1));
  QVERIFY(session.document().findElement("j")->position == (model::Point{180, -120}));
  QString problems = routingProblems(scene, session.document());
  QVERIFY2(problems.isEmpty(), qPrintable(problems));
  QVERIFY(scene.bondItem(1)->route() != before);
  drag(view, {60, 240}, {-100, 60}, 8);
  QCOMPARE(session.historySize(), size_t(2));
  problems = routingProblems(scene, session.document());
  QVERIFY2(problems.isEmpty(), qPrintable(problems));

  // Rotated, the ports' sides turn and the routes follow.
  view.setSelection({{"c", "g"}, {}, {}, {}});
  view.rotateSelection(90);
  problems = routingProblems(scene, session.document());
  QVERIFY2(problems.isEmpty(), qPrintable(problems));

  // Undo restores the positions and the routes as they were drawn before the moves.
  session.undo();
  session.undo();
  session.undo();
  QVERIFY(session.document().findElement("j")->position == (model::Point{100, 20}));
  QVERIFY(scene.bondItem(1)->route() == before);
  problems = routingProblems(scene, session.document());
  QVERIFY2(problems.isEmpty(), qPrintable(problems));
}

void CanvasRoutingTest::routesGoRoundBoxes() {
  // A C between a source and a junction on one line: the bond goes round it.
  model::Component doc;
  model::Element block = element("block", ElementKind::C, 150, 0);
  block.properties["C"] = 1.0;
  doc.elements = {element("se", ElementKind::Se, 0, 0), block,
                  element("j", ElementKind::ZeroJunction, 300, 0)};
  doc.bonds.push_back({{"se", ""}, {"j", ""}, {}});
  edit::Session session(doc);
  DiagramView view(session, {});
  prepare(view);
  DiagramScene& scene = view.diagramScene();
  const QRectF box =
      scene.elementItem("block")->mapRectToScene(scene.elementItem("block")->symbol().body);
  const std::vector<QPointF>& straight = scene.bondItem(0)->route();
  QVERIFY(crossesInside(straight.front(), straight.back(), box));

  view.setOrthogonalRouting(true);
  const std::vector<QPointF>& route = scene.bondItem(0)->route();
  const QString problems = routingProblems(scene, session.document());
  QVERIFY2(problems.isEmpty(), qPrintable(problems));
  for (size_t i = 1; i < route.size(); ++i)
    QVERIFY2(!crossesInside(route[i - 1], route[i], box), qPrintable(QString("segment %1").arg(i)));
  // Nor through the boxes of its own two ends.
  for (const char* id : {"se", "j"}) {
    const ElementItem* end = scene.elementItem(id);
    const QRectF own = end->mapRectToScene(end->symbol().body);
    for (size_t i = 1; i < route.size(); ++i)
      QVERIFY2(!crossesInside(route[i - 1], route[i], own), id);
  }
}

void CanvasRoutingTest::bendPointsSurviveMovesAndEdits() {
  model::Component doc;
  doc.elements = {element("se", ElementKind::Se, 0, 0),
                  element("j", ElementKind::ZeroJunction, 200, 0)};
  doc.bonds.push_back({{"se", ""}, {"j", ""}, {{100, 80}}});
  edit::Session session(doc);
  DiagramView view(session, {});
  prepare(view);
  view.setOrthogonalRouting(true);
  DiagramScene& scene = view.diagramScene();
  QString problems = routingProblems(scene, session.document());
  QVERIFY2(problems.isEmpty(), qPrintable(problems));

  // Moving one end keeps the bend point, and the route still passes it.
  drag(view, {200, 0}, {260, -60}, 6);
  QCOMPARE(session.historySize(), size_t(1));
  QVERIFY(session.document().bonds[0].points == (std::vector<model::Point>{{100, 80}}));
  problems = routingProblems(scene, session.document());
  QVERIFY2(problems.isEmpty(), qPrintable(problems));

  // The bend point's handle drags (one step), the route follows it.
  view.setSelection({{}, {0}, {}, {}});
  drag(view, {100, 80}, {120, 140}, 6);
  QCOMPARE(session.historySize(), size_t(2));
  QVERIFY(session.document().bonds[0].points == (std::vector<model::Point>{{120, 140}}));
  problems = routingProblems(scene, session.document());
  QVERIFY2(problems.isEmpty(), qPrintable(problems));

  // A double-click on the route's last segment adds a bend point after the first one.
  const std::vector<QPointF> route = scene.bondItem(0)->route();
  const QPointF onLast = (route[route.size() - 2] + route.back()) / 2;
  doubleClick(view, onLast);
  QCOMPARE(session.historySize(), size_t(3));
  const std::vector<model::Point>& points = session.document().bonds[0].points;
  QCOMPARE(points.size(), size_t(2));
  QVERIFY(points[0] == (model::Point{120, 140}));
  QVERIFY(distance(QPointF(points[1].x, points[1].y), onLast) < 1.0);
  problems = routingProblems(scene, session.document());
  QVERIFY2(problems.isEmpty(), qPrintable(problems));

  // Undo all: the bend point where it was, the end back, still routed.
  session.undo();
  session.undo();
  session.undo();
  QVERIFY(session.document().bonds[0].points == (std::vector<model::Point>{{100, 80}}));
  QVERIFY(session.document().findElement("j")->position == (model::Point{200, 0}));
  problems = routingProblems(scene, session.document());
  QVERIFY2(problems.isEmpty(), qPrintable(problems));
}

void CanvasRoutingTest::theRobotRoutesWhole() {
  // The shipped robot (instances of the mechanics3d library, frame connections, signal links
  // to its ipc block): every line routed, ends on their ports.
  const std::string file = ERGON_MODELS_DIR "/robot-rrp/robot.bgm";
  edit::Session session(model::loadComponentFile(file), file);
  DiagramView view(session, {});
  prepare(view);
  view.setOrthogonalRouting(true);
  const model::Component& robot = session.document();
  QVERIFY(!robot.connections.empty());
  const QString problems = routingProblems(view.diagramScene(), robot);
  QVERIFY2(problems.isEmpty(), qPrintable(problems));
}

QTEST_MAIN(CanvasRoutingTest)
#include "canvas_routing_test.moc"
