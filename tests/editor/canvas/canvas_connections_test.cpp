// Connections between bundle ports on the canvas: the robot's links and joints meet at frame
// bundles, each joined by one connection drawn as one line from port to port; the bundles
// show as square port markers on the instances; moving an instance moves its connections.

#include <QtTest>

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
};

QTEST_MAIN(CanvasConnectionsTest)
#include "canvas_connections_test.moc"
