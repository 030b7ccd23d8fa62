// The canvas's context menu on a bond and on a port, as a user opens it (a right click on
// the viewport) and picks its entries: "Plot effort" and "Plot flow" add a plot of the
// variable the built model gives that bond (and a run draws it: the mass-spring-damper's
// analytic solution), "Make output of ..." declares it as an output in one undo step that
// undo takes back. The oracle of each name is the flat model of dae::buildModel: the
// effort and flow unknowns of the flat bond drawn as that bond of the document.

#include <QApplication>
#include <QContextMenuEvent>
#include <QMenu>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest>
#include <cmath>

#include "canvas/bond_item.h"
#include "canvas/diagram_scene.h"
#include "canvas/element_item.h"
#include "ergon/dae/model_build.h"
#include "window/outputs_panel.h"
#include "window/plot_area.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

// The mass-spring-damper example's step response (the spring's effort is k x).
const test::StepResponse kExample;

// The texts of the entries of the context menu a right click at scene point `at` opens.
// With `trigger`, the entry whose text is exactly that is triggered (false when there is
// none). The menu is closed afterwards.
bool contextMenuAt(DiagramView& view, QPointF at, QStringList* entries, const QString& trigger) {
  view.centerOn(at);
  const QPoint pos = view.mapFromScene(at);
  QContextMenuEvent event(QContextMenuEvent::Mouse, pos, view.viewport()->mapToGlobal(pos));
  QApplication::sendEvent(view.viewport(), &event);
  QMenu* menu = nullptr;
  for (QMenu* m : view.findChildren<QMenu*>())
    if (m->isVisible()) menu = m;
  if (!menu) return false;
  QAction* chosen = nullptr;
  for (QAction* a : menu->actions()) {
    if (a->isSeparator()) continue;
    if (entries) *entries << a->text();
    if (a->text() == trigger) chosen = a;
  }
  if (chosen) chosen->trigger();
  menu->close();
  QCoreApplication::processEvents();
  return trigger.isEmpty() || chosen;
}

// The index of the document's bond between `from` and `to` (ends as written: "motor.p2").
int bondIndex(const model::Component& c, const std::string& from, const std::string& to) {
  for (size_t i = 0; i < c.bonds.size(); ++i)
    if (c.bonds[i].from.text() == from && c.bonds[i].to.text() == to) return static_cast<int>(i);
  return -1;
}

// {effort, flow} of the top component's bond `index` in the flat model of `top`: the names
// of the unknowns of the flat bond drawn as that bond.
std::pair<QString, QString> builtBondVariables(const model::Component& top, const std::string& file,
                                               int index) {
  const dae::BuiltModel built = dae::buildModel(top, file, {});
  for (const dae::FlatBond& b : built.flat.graph.bonds)
    if (b.owner.empty() && b.documentBond == index)
      return {QString::fromStdString(built.flat.system.nameOf(b.effort)),
              QString::fromStdString(built.flat.system.nameOf(b.flow))};
  return {};
}

// The middle of bond `index`'s drawn line, in the scene.
QPointF bondMiddle(DiagramView& view, int index) {
  const std::vector<QPointF>& line = view.diagramScene().bondItem(index)->route();
  return (line.front() + line.back()) / 2.0;
}

// The plot of the document whose only series is `column` against t, or null.
const model::PlotSpec* plotOf(const model::Component& c, const QString& column) {
  for (const model::PlotSpec& p : c.plots)
    if (p.series.size() == 1 && p.series[0].y == column.toStdString() && p.series[0].x == "t")
      return &p;
  return nullptr;
}

}  // namespace

class WindowContextMenuTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { test::useTestSettings(); }

  // On the bond from the junction to the spring: its effort and flow, named as the built
  // model names them, plotted (one undo step each) and drawn by a run as k x(t) and v(t).
  void plotEffortAndFlowOfABond() {
    test::QuietWindow w;
    QVERIFY(w.open(test::massSpringDamperExample()));
    MainWindow& window = w.window;
    DiagramView* view = window.currentView();
    edit::Session& session = view->session();
    const int bond = bondIndex(session.document(), "v", "spring");
    QVERIFY(bond >= 0);
    const auto [effort, flow] = builtBondVariables(session.document(), session.file(), bond);
    QVERIFY(!effort.isEmpty() && !flow.isEmpty());

    // The menu holds the bond's entries, with the built model's names.
    QStringList entries;
    QVERIFY(contextMenuAt(*view, bondMiddle(*view, bond), &entries, {}));
    for (const QString& entry :
         {QString("Plot effort (%1)").arg(effort), QString("Plot flow (%1)").arg(flow),
          QString("Make output of effort (%1)").arg(effort),
          QString("Make output of flow (%1)").arg(flow)})
      QVERIFY2(entries.contains(entry), qPrintable(entry + " not in: " + entries.join(" | ")));
    QCOMPARE(view->selection().bonds, std::vector<int>{bond});

    // Plot effort, then Plot flow: a plot of each, one undo step each, shown at once.
    size_t history = session.historySize();
    const size_t plots = session.document().plots.size();
    QVERIFY(contextMenuAt(*view, bondMiddle(*view, bond), nullptr,
                          QString("Plot effort (%1)").arg(effort)));
    QCOMPARE(session.historySize(), history + 1);
    const model::PlotSpec* effortPlot = plotOf(session.document(), effort);
    QVERIFY2(effortPlot, qPrintable(effort));
    const QString effortName = QString::fromStdString(effortPlot->name);
    QVERIFY(contextMenuAt(*view, bondMiddle(*view, bond), nullptr,
                          QString("Plot flow (%1)").arg(flow)));
    QCOMPARE(session.historySize(), history + 2);
    QCOMPARE(session.document().plots.size(), plots + 2);
    const model::PlotSpec* flowPlot = plotOf(session.document(), flow);
    QVERIFY2(flowPlot, qPrintable(flow));
    PlotWidget* flowWidget = window.plotArea()->plot(QString::fromStdString(flowPlot->name));
    QVERIFY(flowWidget);
    QCOMPARE(window.plotArea()->currentPlot(), flowWidget);

    // A run draws them: the spring's force k x and the velocity of the mass.
    RunParameters params = defaultRunParameters(session.document());
    params.tEnd = 5.0;
    params.step = 0.05;
    QSignalSpy finished(&window, &MainWindow::runFinished);
    QVERIFY(window.startRun(params));
    QVERIFY(finished.wait(60000));
    PlotWidget* effortWidget = window.plotArea()->plot(effortName);
    QVERIFY(effortWidget);
    QCOMPARE(effortWidget->graphCount(), 1);
    QCOMPARE(flowWidget->graphCount(), 1);
    const auto forces = effortWidget->graphData(0);
    const auto speeds = flowWidget->graphData(0);
    QCOMPARE(forces.size(), size_t(101));
    QCOMPARE(speeds.size(), size_t(101));
    for (const auto& [t, e] : forces)
      QVERIFY2(
          std::abs(e - kExample.k * kExample.position(t)) < 1e-5,
          qPrintable(
              QString("t = %1: %2 vs %3").arg(t).arg(e).arg(kExample.k * kExample.position(t))));
    for (const auto& [t, f] : speeds)
      QVERIFY2(std::abs(f - kExample.velocity(t)) < 1e-5,
               qPrintable(QString("t = %1: %2 vs %3").arg(t).arg(f).arg(kExample.velocity(t))));

    // Undo takes the flow's plot back.
    session.undo();
    QVERIFY(!plotOf(session.document(), flow));
    QVERIFY(plotOf(session.document(), effort));
  }

  // Make output of the bond's flow: one output, named after the variable, with the built
  // model's name as its expression; undo removes it.
  void makeOutputOfABond() {
    test::QuietWindow w;
    QVERIFY(w.open(test::massSpringDamperExample()));
    DiagramView* view = w.window.currentView();
    edit::Session& session = view->session();
    const int bond = bondIndex(session.document(), "v", "damper");
    QVERIFY(bond >= 0);
    const auto [effort, flow] = builtBondVariables(session.document(), session.file(), bond);
    QVERIFY(!flow.isEmpty());
    const std::vector<model::Output> before = session.document().outputs;
    const size_t history = session.historySize();

    QVERIFY(contextMenuAt(*view, bondMiddle(*view, bond), nullptr,
                          QString("Make output of flow (%1)").arg(flow)));
    QCOMPARE(session.historySize(), history + 1);
    QCOMPARE(session.document().outputs.size(), before.size() + 1);
    const model::Output& added = session.document().outputs.back();
    QCOMPARE(QString::fromStdString(added.expr), flow);
    QCOMPARE(QString::fromStdString(added.name), QString(flow).replace('.', '_'));
    QCOMPARE(session.undoText(), "Add output '" + added.name + "'");
    QCOMPARE(w.window.outputs()->table()->rowCount(), static_cast<int>(before.size()) + 1);

    session.undo();
    QCOMPARE(session.document().outputs.size(), before.size());
    for (size_t i = 0; i < before.size(); ++i)
      QCOMPARE(session.document().outputs[i].name, before[i].name);
    QCOMPARE(w.window.outputs()->table()->rowCount(), static_cast<int>(before.size()));
  }

  // On a port: of a two-port (the DC motor's gyrator, p2 toward the mechanical side) and of
  // an instance (the chain's middle cell, its left port): the entries name the bond on that
  // port (not the element's other bond), though the bond is drawn over the port; Plot flow
  // and Make output of effort act on it.
  void portEntries_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("element");
    QTest::addColumn<QString>("port");
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QString>("otherFrom");
    QTest::addColumn<QString>("otherTo");
    QTest::newRow("two-port") << "examples/dc-motor.bgm"
                              << "motor"
                              << "p2"
                              << "motor.p2"
                              << "wm"
                              << "i"
                              << "motor.p1";
    QTest::newRow("instance") << "examples/hierarchical-chain.bgm"
                              << "cell2"
                              << "left"
                              << "cell1.right"
                              << "cell2.left"
                              << "cell2.right"
                              << "cell3.left";
  }
  void portEntries() {
    QFETCH(QString, file);
    QFETCH(QString, element);
    QFETCH(QString, port);
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QString, otherFrom);
    QFETCH(QString, otherTo);
    test::QuietWindow w;
    QVERIFY(w.open(QString(ERGON_MODELS_DIR) + "/" + file));
    MainWindow& window = w.window;
    DiagramView* view = window.currentView();
    edit::Session& session = view->session();
    const int bond = bondIndex(session.document(), from.toStdString(), to.toStdString());
    const int other = bondIndex(session.document(), otherFrom.toStdString(), otherTo.toStdString());
    QVERIFY(bond >= 0 && other >= 0);
    const auto [effort, flow] = builtBondVariables(session.document(), session.file(), bond);
    const auto [otherEffort, otherFlow] =
        builtBondVariables(session.document(), session.file(), other);
    QVERIFY(!effort.isEmpty() && !otherEffort.isEmpty() && effort != otherEffort);

    // The port's place on the canvas.
    ElementItem* owner = view->diagramScene().elementItem(element.toStdString());
    QVERIFY(owner);
    QPointF at;
    QVERIFY(owner->slotPosition(port.toStdString(), &at));
    QCOMPARE(QString::fromStdString(owner->portAt(at)), port);

    // Only the bond on that port: not the element's other one.
    const QString where = " at " + port;
    QStringList entries;
    QVERIFY(contextMenuAt(*view, at, &entries, {}));
    for (const QString& entry : {QString("Plot effort%1 (%2)").arg(where, effort),
                                 QString("Plot flow%1 (%2)").arg(where, flow),
                                 QString("Make output of effort%1 (%2)").arg(where, effort),
                                 QString("Make output of flow%1 (%2)").arg(where, flow)})
      QVERIFY2(entries.contains(entry), qPrintable(entry + " not in: " + entries.join(" | ")));
    for (const QString& entry : entries)
      QVERIFY2(!entry.contains(otherEffort) && !entry.contains(otherFlow), qPrintable(entry));

    // Plot flow at the port: a plot of it.
    size_t history = session.historySize();
    QVERIFY(contextMenuAt(*view, at, nullptr, QString("Plot flow%1 (%2)").arg(where, flow)));
    QCOMPARE(session.historySize(), history + 1);
    QVERIFY2(plotOf(session.document(), flow), qPrintable(flow));

    // Make output of its effort: one step, the built model's name; undo removes it.
    history = session.historySize();
    const size_t outputs = session.document().outputs.size();
    QVERIFY(contextMenuAt(*view, at, nullptr,
                          QString("Make output of effort%1 (%2)").arg(where, effort)));
    QCOMPARE(session.historySize(), history + 1);
    QCOMPARE(session.document().outputs.size(), outputs + 1);
    const model::Output* added = &session.document().outputs.back();
    QCOMPARE(QString::fromStdString(added->expr), effort);
    const std::string name = added->name;
    QCOMPARE(session.undoText(), "Add output '" + name + "'");
    session.undo();
    QCOMPARE(session.document().outputs.size(), outputs);
    QVERIFY(!test::outputNamed(session.document(), name));
  }
};

QTEST_MAIN(WindowContextMenuTest)
#include "window_context_menu_test.moc"
