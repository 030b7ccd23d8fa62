// The ipc block on the canvas: a box labelled "IPC" with its inputs as ports on the left and
// its returns on the right; signal links drawn with the mouse into its inputs and out of its
// returns ("block.name"), checked in the document.

#include <QSignalSpy>
#include <QtTest>
#include <cmath>

#include "canvas/canvas_style.h"
#include "canvas/diagram_scene.h"
#include "canvas/diagram_view.h"
#include "canvas/element_item.h"
#include "canvas/signal_item.h"
#include "canvas_mouse.h"

using namespace ergon;
using namespace ergon::editor;
using namespace ergon::editor::testing;
using model::ElementKind;

namespace {

model::Element gain(const std::string& id, double x, double y) {
  model::Element g = element(id, ElementKind::Gain, x, y);
  g.properties["k"] = 1.0;
  return g;
}

// A document with an ipc block "visual" (inputs theta1, theta2; returns px, py) between
// gains on its left and on its right.
model::Component ipcDocument() {
  model::Component doc;
  model::Element ipc = element("visual", ElementKind::Ipc, 0, 0);
  ipc.inputs = {"theta1", "theta2"};
  ipc.properties["returns"] = model::Value::array({"px", "py"});
  ipc.properties["script"] = "robot.visual";
  doc.elements = {ipc, gain("a", -160, -40), gain("b", -160, 60), gain("x", 160, -40),
                  gain("y", 160, 60)};
  return doc;
}

// Where `port` of `item` is drawn.
QPointF slot(const ElementItem& item, const std::string& port) {
  QPointF p;
  if (!item.slotPosition(port, &p)) qWarning("no slot %s", port.c_str());
  return p;
}

}  // namespace

class CanvasIpcBlockTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void symbolShowsPorts();
  void drawLinksToAndFromPorts();
  void ipcWithoutPorts();
};

void CanvasIpcBlockTest::symbolShowsPorts() {
  edit::Session session(ipcDocument());
  DiagramView view(session, {});
  ElementItem* item = view.diagramScene().elementItem("visual");
  QVERIFY(item != nullptr);

  // A block labelled IPC; inputs on its left side, returns on its right, top to bottom.
  const ElementSymbol& s = item->symbol();
  QVERIFY(s.shape == ElementSymbol::Shape::Block);
  QCOMPARE(s.title, QString("IPC"));
  QVERIFY(s.portMarkers);
  QCOMPARE(s.ports.size(), size_t(4));
  std::vector<std::string> names;
  for (const auto& p : s.ports) names.push_back(p.name);
  QVERIFY(names == (std::vector<std::string>{"theta1", "theta2", "px", "py"}));
  for (size_t i = 0; i < 2; ++i) {
    QVERIFY(s.ports[i].role == PortSlot::Role::SignalIn);
    QCOMPARE(s.ports[i].pos.x(), s.body.left());
    QVERIFY(s.ports[i + 2].role == PortSlot::Role::SignalOut);
    QCOMPARE(s.ports[i + 2].pos.x(), s.body.right());
  }
  QVERIFY(s.ports[0].pos.y() < s.ports[1].pos.y());
  QVERIFY(s.ports[2].pos.y() < s.ports[3].pos.y());
  QVERIFY(s.body.contains(QPointF(0, s.ports[1].pos.y())));

  // A return added in its properties: a new port.
  session.execute(
      edit::setElementProperty({}, "visual", "returns", model::Value::array({"px", "py", "pz"})));
  QCOMPARE(item->symbol().ports.size(), size_t(5));
  QCOMPARE(item->symbol().ports.back().name, std::string("pz"));
}

void CanvasIpcBlockTest::drawLinksToAndFromPorts() {
  edit::Session session(ipcDocument());
  DiagramView view(session, {});
  prepare(view);
  view.setTool(DiagramView::Tool::DrawSignal);
  const ElementItem& ipc = *view.diagramScene().elementItem("visual");
  const auto& signals = session.document().signals;

  // Into an input: the one the mouse is released on.
  drag(view, {-160, 60}, slot(ipc, "theta2"));
  QCOMPARE(signals.size(), size_t(1));
  QCOMPARE(signals[0].from.text(), std::string("b"));
  QCOMPARE(signals[0].to.text(), std::string("visual.theta2"));

  // Onto a taken input: the free one.
  drag(view, {-160, -40}, slot(ipc, "theta2"));
  QCOMPARE(signals.size(), size_t(2));
  QCOMPARE(signals[1].from.text(), std::string("a"));
  QCOMPARE(signals[1].to.text(), std::string("visual.theta1"));

  // Out of a return: the one the mouse is pressed on, each to its own gain.
  drag(view, slot(ipc, "py"), {160, 60});
  drag(view, slot(ipc, "px"), {160, -40});
  QCOMPARE(signals.size(), size_t(4));
  QCOMPARE(signals[2].from.text(), std::string("visual.py"));
  QCOMPARE(signals[2].to.text(), std::string("y"));
  QCOMPARE(signals[3].from.text(), std::string("visual.px"));
  QCOMPARE(signals[3].to.text(), std::string("x"));
  QCOMPARE(session.historySize(), size_t(4));

  // The links attach at the ports' markers.
  DiagramScene& scene = view.diagramScene();
  QCOMPARE(scene.signalItemCount(), 4);
  auto gap = [](QPointF end, QPointF port) { return std::abs(distance(end, port) - kPortRadius); };
  QVERIFY(gap(scene.signalItem(0)->line().back(), slot(ipc, "theta2")) < 1e-9);
  QVERIFY(gap(scene.signalItem(2)->line().front(), slot(ipc, "py")) < 1e-9);

  // Both inputs taken: a third link into the block is refused with a message.
  QSignalSpy messages(&view, &DiagramView::message);
  drag(view, {160, -40}, slot(ipc, "theta1"));
  QCOMPARE(signals.size(), size_t(4));
  QCOMPARE(messages.count(), 1);

  // Each link was one step.
  session.undo();
  QCOMPARE(signals.size(), size_t(3));
  QCOMPARE(scene.signalItemCount(), 3);
}

void CanvasIpcBlockTest::ipcWithoutPorts() {
  model::Component doc;
  doc.elements = {element("peer", ElementKind::Ipc, 0, 0), gain("g", 160, 0)};
  edit::Session session(doc);
  DiagramView view(session, {});
  prepare(view);
  QVERIFY(view.diagramScene().elementItem("peer")->symbol().ports.empty());

  // Nothing to take from or give to: no link, and the tool says why.
  QSignalSpy messages(&view, &DiagramView::message);
  view.setTool(DiagramView::Tool::DrawSignal);
  drag(view, {0, 0}, {160, 0});
  drag(view, {160, 0}, {0, 0});
  QCOMPARE(session.document().signals.size(), size_t(0));
  QCOMPARE(messages.count(), 2);
}

QTEST_MAIN(CanvasIpcBlockTest)
#include "canvas_ipc_block_test.moc"
