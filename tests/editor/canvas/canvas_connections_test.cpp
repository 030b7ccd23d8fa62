// Connections between bundle ports on the canvas: the robot's links and joints meet at frame
// bundles, each joined by one connection drawn as one line from port to port; the bundles
// show as square port markers on the instances; moving an instance moves its connections.
// Dragging from a bundle port to another draws one (one undo step); a mismatch is refused with
// the build's message; a connection is selected by a click, shows its members in its tooltip
// and is deleted with the selection.

#include <QSignalSpy>
#include <QtTest>

#include "canvas_mouse.h"

#include "canvas/connection_item.h"
#include "canvas/diagram_scene.h"
#include "canvas/diagram_view.h"
#include "canvas/element_item.h"
#include "ergon/edit/commands.h"
#include "ergon/model/bgm_file.h"

using namespace ergon;
using namespace ergon::editor;

namespace {
const std::string kRobot = ERGON_MODELS_DIR "/robot-rrp/robot.bgm";

// The robot without its connections, in a view that shows all of it.
model::Component robotWithoutConnections() {
  model::Component c = model::loadComponentFile(kRobot);
  c.connections.clear();
  return c;
}
void showAll(DiagramView& view) {
  view.resize(1000, 600);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  view.zoomToFit();
}

// The scene position of bundle port `port` of instance `id`.
QPointF portOf(DiagramView& view, const std::string& id, const std::string& port) {
  QPointF p;
  ElementItem* item = view.diagramScene().elementItem(id);
  if (item == nullptr || !item->slotPosition(port, &p))
    qWarning("no port %s.%s", id.c_str(), port.c_str());
  return p;
}
}  // namespace

class CanvasConnectionsTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  // Six connections, each a line between the two bundle ports it names.
  void robotConnectionsAreLinesBetweenBundlePorts() {
    edit::Session session(model::loadComponentFile(kRobot), kRobot);
    DiagramView view(session, {});
    DiagramScene& scene = view.diagramScene();
    const auto& connections = session.document().connections;
    QCOMPARE(scene.connectionItemCount(), 6);
    QCOMPARE(connections.size(), size_t(6));
    for (int i = 0; i < scene.connectionItemCount(); ++i) {
      const model::Connection& k = connections[static_cast<size_t>(i)];
      ConnectionItem* item = scene.connectionItem(i);
      QVERIFY(item != nullptr);
      QVERIFY(item->line().size() >= 2);
      // Each end is at the bundle's port marker of its instance (within the marker's rim).
      for (const auto* end : {&k.from, &k.to}) {
        ElementItem* instance = scene.elementItem(end->element);
        QVERIFY(instance != nullptr);
        QPointF slot;
        QVERIFY2(instance->slotPosition(end->port, &slot), end->text().c_str());
        const QPointF drawn = end == &k.from ? item->line().front() : item->line().back();
        QVERIFY(QLineF(drawn, slot).length() < 6.0);
      }
      QVERIFY(item->toolTip().contains(QString::fromStdString(k.from.text())));
    }
    // The bundles are square markers: the ports of role Bundle.
    const ElementItem* link1 = scene.elementItem("link1");
    int bundles = 0;
    for (const auto& p : link1->symbol().ports)
      bundles += p.role == PortSlot::Role::Bundle;
    QCOMPARE(bundles, 2);
  }

  // Moving an instance redraws the connections at its bundles.
  void movingAnInstanceMovesItsConnections() {
    edit::Session session(model::loadComponentFile(kRobot), kRobot);
    DiagramView view(session, {});
    DiagramScene& scene = view.diagramScene();
    int index = -1;
    const auto& connections = session.document().connections;
    for (size_t i = 0; i < connections.size(); ++i)
      if (connections[i].to.element == "link1") index = static_cast<int>(i);
    QVERIFY(index >= 0);
    const std::string port = connections[static_cast<size_t>(index)].to.port;
    QPointF before;
    QVERIFY(scene.elementItem("link1")->slotPosition(port, &before));
    session.execute(edit::moveElements({}, {"link1"}, {0.0, 200.0}));
    QPointF after;
    QVERIFY(scene.elementItem("link1")->slotPosition(port, &after));
    QVERIFY(std::abs(after.y() - before.y() - 200.0) < 1e-9);
    // The line still ends at the moved port marker.
    QVERIFY(QLineF(scene.connectionItem(index)->line().back(), after).length() < 6.0);
  }

  // A drag with the Bond tool from a bundle port to another makes one connection; undo takes
  // it away and redo brings the same document back.
  void draggingBetweenBundlePortsConnects() {
    edit::Session session(robotWithoutConnections(), kRobot);
    DiagramView view(session, {});
    showAll(view);
    view.setTool(DiagramView::Tool::DrawBond);
    testing::drag(view, portOf(view, "base", "frame"), portOf(view, "joint1", "a"));
    QCOMPARE(session.document().connections.size(), size_t(1));
    QCOMPARE(session.document().connections[0].from.text(), std::string("base.frame"));
    QCOMPARE(session.document().connections[0].to.text(), std::string("joint1.a"));
    QCOMPARE(session.document().bonds.size(), size_t(3));  // no bond was drawn
    QCOMPARE(session.historySize(), size_t(1));
    QCOMPARE(view.diagramScene().connectionItemCount(), 1);
    const std::string after = model::serializeComponent(session.document());
    session.undo();
    QCOMPARE(session.document().connections.size(), size_t(0));
    QCOMPARE(view.diagramScene().connectionItemCount(), 0);
    session.redo();
    QCOMPARE(model::serializeComponent(session.document()), after);
    // The Signal tool draws one the same way (frame b of joint 1 to frame a of link 1).
    view.setTool(DiagramView::Tool::DrawSignal);
    testing::drag(view, portOf(view, "joint1", "b"), portOf(view, "link1", "a"));
    QCOMPARE(session.document().connections.size(), size_t(2));
  }

  // Frames that do not fit are refused with the build's message naming both ends; a drag
  // that ends on an element without bundles says so; the document stays as it was.
  void mismatchesAreRefusedNamingBothEnds() {
    edit::Session session(robotWithoutConnections(), kRobot);
    DiagramView view(session, {});
    showAll(view);
    view.setTool(DiagramView::Tool::DrawBond);
    QSignalSpy messages(&view, &DiagramView::message);
    testing::drag(view, portOf(view, "joint2", "a"), portOf(view, "link2", "a"));
    QCOMPARE(session.document().connections.size(), size_t(0));
    QCOMPARE(messages.count(), 1);
    QVERIFY2(
        messages.last().first().toString().contains(
            "connection joint2.a -> link2.a: member \"x\": both joint2.a and link2.a take it in"),
        qPrintable(messages.last().first().toString()));
    ElementItem* drive = view.diagramScene().elementItem("drive1");
    testing::drag(view, portOf(view, "joint1", "b"), drive->scenePos());
    QCOMPARE(messages.count(), 2);
    QVERIFY(messages.last().first().toString().contains("drive1 has none"));
    QCOMPARE(session.historySize(), size_t(0));
  }

  // A click selects a connection; its tooltip lists the members it joins with their
  // directions; Delete removes it (one undo step).
  void aSelectedConnectionShowsItsMembers() {
    edit::Session session(model::loadComponentFile(kRobot), kRobot);
    DiagramView view(session, {});
    showAll(view);
    DiagramScene& scene = view.diagramScene();
    int index = -1;
    for (size_t i = 0; i < session.document().connections.size(); ++i)
      if (session.document().connections[i].from.text() == "link1.b") index = static_cast<int>(i);
    QVERIFY(index >= 0);
    const std::vector<QPointF>& line = scene.connectionItem(index)->line();
    const QPointF middle = (line.front() + line.back()) / 2;
    testing::click(view, middle);
    QCOMPARE(view.selection().connections, std::vector<int>({index}));
    const QString tip = scene.toolTipAt(middle);
    QVERIFY2(tip.contains("members (4)"), qPrintable(tip));
    QVERIFY(tip.contains(QString("v: a 3-bond, joint2.a \u2192 link1.b")));
    QVERIFY(tip.contains(QString("w: a 3-bond, joint2.a \u2192 link1.b")));
    QVERIFY(tip.contains(QString("x: a 3-vector signal, link1.b \u2192 joint2.a")));
    QVERIFY(tip.contains(QString("R: a 3x3 matrix signal, link1.b \u2192 joint2.a")));
    // A bundle port's tooltip lists its members too.
    const QString port = scene.toolTipAt(portOf(view, "link1", "b"));
    QVERIFY2(port.contains("link1.b: frame bundle: v (a 3-bond, in)"), qPrintable(port));
    view.deleteSelection();
    QCOMPARE(session.document().connections.size(), size_t(5));
    session.undo();
    QCOMPARE(session.document().connections.size(), size_t(6));
  }
};

QTEST_MAIN(CanvasConnectionsTest)
#include "canvas_connections_test.moc"
