// The canvas edit actions on the selection (delete, cut, copy, paste between documents,
// duplicate, rotate, reverse), each one command; view actions (zoom); hover tooltips with the
// variables' hierarchical names; a definition tab.

#include <QClipboard>
#include <QScrollBar>
#include <QtTest>

#include "canvas/bond_item.h"
#include "canvas/diagram_scene.h"
#include "canvas/diagram_view.h"
#include "canvas/element_item.h"
#include "canvas_mouse.h"

#include "ergon/model/bgm_file.h"

using namespace ergon;
using namespace ergon::editor;
using model::ElementKind;

namespace {

const std::string kMassSpringDamper = ERGON_MODELS_DIR "/examples/mass-spring-damper.bgm";

edit::Selection elements(std::vector<std::string> ids) {
  edit::Selection s;
  s.elements = std::move(ids);
  return s;
}

}  // namespace

class CanvasEditTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void deleteAndUndo();
  void deleteKey();
  void copyPasteBetweenSessions();
  void cutAndDuplicate();
  void rotate();
  void reverseSeveralBondsIsOneStep();
  void zoom();
  void tooltipsNameVariables();
  void definitionTab();
  void definitionChangesReachInstances();
};

void CanvasEditTest::deleteAndUndo() {
  edit::Session session(model::loadComponentFile(kMassSpringDamper), kMassSpringDamper);
  DiagramView view(session, {});
  DiagramScene& scene = view.diagramScene();
  QCOMPARE(scene.bondItemCount(), 4);

  // Deleting the junction takes its four bonds along, in one command.
  view.setSelection(elements({"v"}));
  view.deleteSelection();
  QCOMPARE(session.historySize(), size_t(1));
  QVERIFY(session.document().findElement("v") == nullptr);
  QCOMPARE(session.document().bonds.size(), size_t(0));
  QVERIFY(scene.elementItem("v") == nullptr);
  QCOMPARE(scene.bondItemCount(), 0);

  // Undo brings all of it back, items included.
  session.undo();
  QVERIFY(scene.elementItem("v") != nullptr);
  QCOMPARE(scene.bondItemCount(), 4);
  QCOMPARE(session.document().bonds[1].to.element, std::string("mass"));

  // Deleting one bond only.
  edit::Selection bond;
  bond.bonds = {2};
  view.setSelection(bond);
  view.deleteSelection();
  QCOMPARE(session.document().bonds.size(), size_t(3));
  QCOMPARE(scene.bondItemCount(), 3);
  QCOMPARE(session.document().elements.size(), size_t(5));
}

void CanvasEditTest::deleteKey() {
  edit::Session session(model::loadComponentFile(kMassSpringDamper), kMassSpringDamper);
  DiagramView view(session, {});
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  view.setSelection(elements({"damper"}));
  QTest::keyClick(&view, Qt::Key_Delete);
  QVERIFY(session.document().findElement("damper") == nullptr);
  QCOMPARE(session.historySize(), size_t(1));
}

void CanvasEditTest::copyPasteBetweenSessions() {
  edit::Session a(model::loadComponentFile(kMassSpringDamper), kMassSpringDamper);
  edit::Session b;
  DiagramView viewA(a, {});
  DiagramView viewB(b, {});

  // Copy v and mass (and the bond between them) from A ...
  viewA.setSelection(elements({"mass", "v"}));
  viewA.copySelection();
  QVERIFY(!QApplication::clipboard()->text().isEmpty());
  QCOMPARE(a.historySize(), size_t(0));

  // ... paste into B: the elements, the bond between them, selected, one command.
  viewB.paste();
  QCOMPARE(b.historySize(), size_t(1));
  QCOMPARE(b.document().elements.size(), size_t(2));
  QCOMPARE(b.document().bonds.size(), size_t(1));
  QVERIFY(viewB.diagramScene().elementItem("mass") != nullptr);
  QCOMPARE(viewB.diagramScene().bondItemCount(), 1);
  QCOMPARE(viewB.selection().elements.size(), size_t(2));
  const model::Element* pastedMass = b.document().findElement("mass");
  QVERIFY(pastedMass != nullptr);
  QVERIFY(pastedMass->kind == ElementKind::I);

  // Pasting into A again renames the clashing ids.
  viewA.paste();
  QCOMPARE(a.document().elements.size(), size_t(7));
  QCOMPARE(a.document().bonds.size(), size_t(5));
  for (const auto& id : viewA.selection().elements) QVERIFY(id != "mass" && id != "v");
  b.undo();
  QCOMPARE(b.document().elements.size(), size_t(0));
  QCOMPARE(viewB.diagramScene().bondItemCount(), 0);
}

void CanvasEditTest::cutAndDuplicate() {
  edit::Session session(model::loadComponentFile(kMassSpringDamper), kMassSpringDamper);
  DiagramView view(session, {});

  // Cut: gone from the document, on the clipboard; paste brings it back (one step each).
  view.setSelection(elements({"damper"}));
  view.cutSelection();
  QVERIFY(session.document().findElement("damper") == nullptr);
  QCOMPARE(session.historySize(), size_t(1));
  view.paste();
  QVERIFY(session.document().findElement("damper") != nullptr);
  QCOMPARE(session.historySize(), size_t(2));

  // Duplicate: a copy beside the original, selected, clipboard untouched.
  QString clip = QApplication::clipboard()->text();
  view.setSelection(elements({"spring"}));
  view.duplicateSelection();
  QCOMPARE(session.historySize(), size_t(3));
  QCOMPARE(session.document().elements.size(), size_t(6));
  auto selected = view.selection().elements;
  QCOMPARE(selected.size(), size_t(1));
  QVERIFY(selected[0] != "spring");
  const model::Element* copy = session.document().findElement(selected[0]);
  QVERIFY(copy->kind == ElementKind::C);
  QCOMPARE(copy->position.x, 240.0 + 40.0);
  QCOMPARE(QApplication::clipboard()->text(), clip);
}

void CanvasEditTest::rotate() {
  edit::Session session(model::loadComponentFile(kMassSpringDamper), kMassSpringDamper);
  DiagramView view(session, {});
  view.setSelection(elements({"mass", "spring"}));
  view.rotateSelection();
  QCOMPARE(session.historySize(), size_t(1));
  QCOMPARE(session.document().findElement("mass")->rotation, 90.0);
  QCOMPARE(view.diagramScene().elementItem("mass")->rotation(), 90.0);
  session.undo();
  QCOMPARE(view.diagramScene().elementItem("spring")->rotation(), 0.0);
}

void CanvasEditTest::reverseSeveralBondsIsOneStep() {
  edit::Session session(model::loadComponentFile(kMassSpringDamper), kMassSpringDamper);
  DiagramView view(session, {});
  edit::Selection s;
  s.bonds = {1, 3};
  view.setSelection(s);
  view.reverseSelectedBonds();
  QCOMPARE(session.historySize(), size_t(1));
  QCOMPARE(session.document().bonds[1].from.element, std::string("mass"));
  QCOMPARE(session.document().bonds[3].from.element, std::string("damper"));
  QCOMPARE(session.document().bonds[2].from.element, std::string("v"));
  session.undo();
  QCOMPARE(session.document().bonds[1].from.element, std::string("v"));
  QCOMPARE(session.document().bonds[3].from.element, std::string("v"));
}

void CanvasEditTest::zoom() {
  edit::Session session(model::loadComponentFile(kMassSpringDamper), kMassSpringDamper);
  DiagramView view(session, {});
  view.resize(600, 400);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  double s0 = view.transform().m11();
  view.zoomIn();
  QVERIFY(view.transform().m11() > s0);
  view.zoomOut();
  view.zoomOut();
  QVERIFY(view.transform().m11() < s0);

  // Zoom to fit shows every item.
  view.zoomToFit();
  QRect shown = view.mapFromScene(view.diagramScene().itemsBoundingRect()).boundingRect();
  QVERIFY(view.viewport()->rect().contains(shown));

  // The wheel zooms too.
  double s1 = view.transform().m11();
  QWheelEvent wheel(QPointF(300, 200), view.viewport()->mapToGlobal(QPoint(300, 200)), QPoint(),
                    QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(view.viewport(), &wheel);
  QVERIFY(view.transform().m11() > s1);
}

void CanvasEditTest::tooltipsNameVariables() {
  edit::Session session(model::loadComponentFile(kMassSpringDamper), kMassSpringDamper);
  DiagramView view(session, {});
  view.updateCausalityNow();
  DiagramScene& scene = view.diagramScene();

  // A one-port: its port and its bond's variables.
  QString mass = scene.toolTipAt({120, 0});
  QVERIFY2(mass.contains("mass.p: mass.e, mass.f"), qPrintable(mass));

  // A bond: its ends and variables.
  BondItem* bond = scene.bondItem(0);
  QPointF middle = (bond->line().front() + bond->line().back()) / 2;
  QString text = scene.toolTipAt(middle);
  QVERIFY2(text.contains("force") && text.contains("force.e, force.f"), qPrintable(text));

  // A junction lists its bonds.
  QString v = scene.toolTipAt({120, 100});
  QVERIFY2(v.contains("to spring: spring.e, spring.f"), qPrintable(v));
  QVERIFY(scene.toolTipAt({-300, -300}).isEmpty());
}

void CanvasEditTest::definitionTab() {
  // A definition with a port, a junction, a C and a TF.
  auto cell = std::make_shared<model::Component>();
  auto add = [&](const std::string& id, ElementKind kind, double x) {
    model::Element e;
    e.id = id;
    e.kind = kind;
    e.position = {x, 0};
    cell->elements.push_back(e);
  };
  add("a", ElementKind::PowerPort, 0);
  add("tf", ElementKind::TF, 100);
  add("c", ElementKind::C, 200);
  cell->elements[1].properties["m"] = 2.0;
  cell->bonds.push_back({{"a", ""}, {"tf", "p1"}, {}});
  cell->bonds.push_back({{"tf", "p2"}, {"c", ""}, {}});
  model::Component top;
  top.definitions["Cell"] = cell;
  edit::Session session(top);
  DiagramView view(session, {"Cell"});
  view.updateCausalityNow();
  DiagramScene& scene = view.diagramScene();

  // The items of the definition; two-port ends at its sides; no strokes.
  QVERIFY(scene.elementItem("tf") != nullptr);
  QCOMPARE(scene.bondItemCount(), 2);
  QVERIFY(scene.bondItem(0)->line().back().x() < 100.0);
  QVERIFY(scene.bondItem(1)->line().front().x() > 100.0);
  QVERIFY(scene.bondItem(0)->causalStroke().isNull());
  QString text = scene.toolTipAt({200, 0});
  // Named as the flattening names it: after the first non-junction end (tf, port 2).
  QVERIFY2(text.contains("c.p: tf.e2, tf.f2") && text.contains("Cell"), qPrintable(text));
  QVERIFY2(scene.portVariables("tf", "p2").startsWith("tf.e2, tf.f2"),
           qPrintable(scene.portVariables("tf", "p2")));

  // Edits go to the definition.
  view.setSelection(elements({"c"}));
  view.deleteSelection();
  QCOMPARE(session.component({"Cell"}).elements.size(), size_t(2));
  QVERIFY(scene.elementItem("c") == nullptr);
}

void CanvasEditTest::definitionChangesReachInstances() {
  auto cell = std::make_shared<model::Component>();
  model::Element a;
  a.id = "a";
  a.kind = ElementKind::PowerPort;
  cell->elements.push_back(a);
  model::Component top;
  top.definitions["Cell"] = cell;
  model::Element instance;
  instance.id = "cell1";
  instance.kind = ElementKind::Component;
  instance.properties["ref"] = "#Cell";
  top.elements.push_back(instance);
  edit::Session session(top);
  DiagramView view(session, {});
  DiagramView inside(session, {"Cell"});
  view.updateCausalityNow();
  ElementItem* item = view.diagramScene().elementItem("cell1");
  QCOMPARE(item->symbol().ports.size(), size_t(1));

  // A port added inside the definition shows on the instance at once.
  model::Element b = a;
  b.id = "b";
  b.position = {0, 60};
  session.execute(edit::addElement({"Cell"}, b));
  QCOMPARE(item->symbol().ports.size(), size_t(2));
  QVERIFY(inside.diagramScene().elementItem("b") != nullptr);
  QVERIFY(view.causalityPending());
  view.updateCausalityNow();

  // Moving it inside the definition changes no ports and needs no new analysis.
  session.execute(edit::moveElements({"Cell"}, {"b"}, {20, 0}, 5));
  QVERIFY(!view.causalityPending());
  QCOMPARE(view.diagramScene().elementItem("cell1"), item);
  QCOMPARE(item->symbol().ports.size(), size_t(2));
}

QTEST_MAIN(CanvasEditTest)
#include "canvas_edit_test.moc"
