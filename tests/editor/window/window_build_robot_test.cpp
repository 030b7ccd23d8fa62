// The RRP robot built in the editor from the mechanics3d library, as a user builds it: the
// components dropped from the library dock onto the canvas, renamed and given their
// overrides in the properties dock, the frames joined by dragging from bundle port to bundle
// port and the drives bonded with the Bond tool, the parameters set as the parameters dialog
// sets them, the outputs declared in the Outputs dock, then Model > Run with the run dialog's
// settings. Its tip and joint efforts are those of the shipped models/robot-rrp/robot.bgm run
// through the core (dae::buildModel, sim::simulate) to 1e-9.

#include <QDropEvent>
#include <QLabel>
#include <QMimeData>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest>
#include <cmath>

#include "../canvas/canvas_mouse.h"
#include "canvas/connection_item.h"
#include "canvas/diagram_scene.h"
#include "canvas/element_item.h"
#include "ergon/dae/model_build.h"
#include "ergon/sim/simulation.h"
#include "run/run_dialog.h"
#include "window/messages_panel.h"
#include "window/outputs_panel.h"
#include "window/value_text.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

const std::string kRobot = ERGON_MODELS_DIR "/robot-rrp/robot.bgm";

// The samples of column `name` of a result table (empty when there is none).
std::vector<double> column(const sim::ResultTable& table, const std::string& name) {
  std::vector<double> values;
  auto it = std::find(table.columns.begin(), table.columns.end(), name);
  if (it == table.columns.end()) return values;
  const auto c = static_cast<size_t>(it - table.columns.begin());
  for (const auto& row : table.rows)
    values.push_back(row[c]);
  return values;
}

// Drops the library dock's entry `text` onto the canvas at `scenePos` (the drag's mime data
// from the dock's model, the drop event handed to the view's drop filter); returns the placed
// element's id.
std::string dropFromLibrary(MainWindow& window, const QString& text, QPointF scenePos) {
  LibraryPanel* library = window.library();
  QTreeWidgetItem* item = library->findItem(text);
  if (item == nullptr) return {};
  library->setCurrentItem(item);
  std::unique_ptr<QMimeData> mime(library->model()->mimeData({library->currentIndex()}));
  if (!mime) return {};
  DiagramView* view = window.currentView();
  const size_t before = view->session().document().elements.size();
  // Qt delivers a drop only inside a platform drag (QDrag::exec), which offscreen tests cannot
  // run: the drop event goes to the viewport's event filters as Qt's dispatch hands it.
  QDropEvent drop(QPointF(view->mapFromScene(scenePos)), Qt::CopyAction, mime.get(), Qt::LeftButton,
                  Qt::NoModifier);
  bool taken = false;
  for (QObject* filter : view->findChildren<QObject*>())
    if (!taken && filter->inherits("ergon::editor::ElementDropFilter"))
      taken = filter->eventFilter(view->viewport(), &drop);
  if (!taken || !drop.isAccepted()) return {};
  const auto& elements = view->session().document().elements;
  return elements.size() == before + 1 ? elements.back().id : std::string();
}

// The scene position of port `port` of element `id` (its marker).
QPointF portOf(DiagramView& view, const std::string& id, const std::string& port) {
  QPointF p;
  ElementItem* item = view.diagramScene().elementItem(id);
  if (item == nullptr || !item->slotPosition(port, &p))
    qWarning("no port %s.%s", id.c_str(), port.c_str());
  return p;
}

}  // namespace

class WindowBuildRobotTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() {
    test::useTestSettings();
    // The library as the editor finds it by itself: an unsaved document's "library:"
    // references resolve where the canvas and the library dock find them.
    qunsetenv("ERGON_LIBRARY_PATH");
  }

  // The library dock lists the frame components with their ports, a bundle's members under it.
  void libraryShowsFramesAndMembers() {
    test::QuietWindow w;
    LibraryPanel* library = w.window.library();
    for (const char* name : {"world.bgm", "body.bgm", "revolute.bgm", "prismatic.bgm", "fixed.bgm",
                             "branch.bgm", "revolute-cut.bgm"})
      QVERIFY2(library->findItem(name) != nullptr, name);
    QTreeWidgetItem* revolute = library->findItem("revolute.bgm");
    QStringList ports;
    for (int i = 0; i < revolute->childCount(); ++i)
      ports << revolute->child(i)->text(0);
    QVERIFY2(ports.contains(QString("a \u2014 frame bundle")), qPrintable(ports.join("; ")));
    QVERIFY(ports.contains(QString("b \u2014 frame bundle")));
    QVERIFY(ports.contains(QString("drive \u2014 power port")));
    QVERIFY(ports.contains(QString("q \u2014 signal output")));
    QTreeWidgetItem* a = revolute->child(ports.indexOf(QString("a \u2014 frame bundle")));
    QStringList members;
    for (int i = 0; i < a->childCount(); ++i)
      members << a->child(i)->text(0);
    QCOMPARE(members, QStringList({"v: a 3-bond, out", "w: a 3-bond, out",
                                   "x: a 3-vector signal, in", "R: a 3x3 matrix signal, in"}));
    QVERIFY(revolute->toolTip(0).contains("b: frame bundle: v (a 3-bond, out)"));
    // Port entries are not elements: they do not drag.
    QVERIFY(!library->elementOf(a));
  }

  void buildsTheRobotAndRunsItAsShipped() {
    const model::Component shipped = model::loadComponentFile(kRobot);
    test::QuietWindow w;
    MainWindow& window = w.window;
    window.resize(1600, 1000);
    window.newDocument();
    DiagramView* view = window.currentView();
    QVERIFY(view != nullptr);
    edit::Session& session = view->session();

    // Every element of the shipped top level but the visual model's ipc block, dropped from
    // the library at its place, then renamed, labelled and set up in the properties dock.
    for (const model::Element& e : shipped.elements) {
      if (e.kind == model::ElementKind::Ipc) continue;
      QString entry;
      if (e.kind == model::ElementKind::Component)
        entry = QString::fromStdString(e.properties.at("ref").get<std::string>()).section('/', -1);
      else
        entry = QString::fromStdString(model::kindName(e.kind));
      const std::string placed =
          dropFromLibrary(window, entry, QPointF(e.position.x, e.position.y));
      QVERIFY2(!placed.empty(), qPrintable(entry));
      QVERIFY(test::setPropertyInDock(window, placed, "id", QString::fromStdString(e.id)));
      QVERIFY(test::setPropertyInDock(window, e.id, "label", QString::fromStdString(e.label)));
      for (const auto& [key, value] : e.properties)
        if (key != "ref")
          QVERIFY(test::setPropertyInDock(window, e.id, QString::fromStdString(key),
                                          valueToText(value)));
      // Overrides: typed into the instance's table, in the row of each parameter.
      if (e.overrides.empty()) continue;
      view->selectElement(QString::fromStdString(e.id));
      for (const auto& [name, value] : e.overrides) {
        // The table is made anew after each edit: looked up each time.
        QTableWidget* table = window.properties()->overridesTable();
        QVERIFY(table != nullptr);
        int row = -1;
        for (int r = 0; r < table->rowCount(); ++r)
          if (table->item(r, 0)->text() == QString::fromStdString(name)) row = r;
        QVERIFY2(row >= 0, name.c_str());
        table->item(row, 3)->setText(valueToText(value));
      }
      QCOMPARE(session.document().findElement(e.id)->overrides, e.overrides);
    }
    QCOMPARE(session.document().elements.size(), shipped.elements.size() - 1);

    // The whole diagram in view, then the frames joined with the Bond tool from port to port.
    view->zoomToFit();
    view->setTool(DiagramView::Tool::DrawBond);
    DiagramScene& scene = view->diagramScene();
    auto connect = [&](const model::Endpoint& from, const model::Endpoint& to) {
      testing::drag(*view, portOf(*view, from.element, from.port),
                    portOf(*view, to.element, to.port));
    };
    // A body's frame b to a joint's frame b (both give the pose) is refused, naming both.
    connect({"link1", "b"}, {"joint2", "b"});
    QCOMPARE(session.document().connections.size(), size_t(0));
    QVERIFY2(window.messages()->messages().join("\n").contains(
                 "member \"x\": both link1.b and joint2.b give it"),
             qPrintable(window.messages()->messages().join("\n")));
    for (const model::Connection& k : shipped.connections)
      connect(k.from, k.to);
    QCOMPARE(session.document().connections.size(), shipped.connections.size());
    for (size_t i = 0; i < shipped.connections.size(); ++i) {
      QCOMPARE(session.document().connections[i].from.text(), shipped.connections[i].from.text());
      QCOMPARE(session.document().connections[i].to.text(), shipped.connections[i].to.text());
    }
    QCOMPARE(scene.connectionItemCount(), 6);
    // The last one is one undo step, and comes back whole.
    const std::string joined = model::serializeComponent(session.document());
    session.undo();
    QCOMPARE(session.document().connections.size(), size_t(5));
    session.redo();
    QCOMPARE(model::serializeComponent(session.document()), joined);

    // The drives: a bond from each Sf to its joint's drive port.
    for (const model::Bond& b : shipped.bonds) {
      ElementItem* source = scene.elementItem(b.from.element);
      QVERIFY(source != nullptr);
      testing::drag(*view, source->scenePos(), portOf(*view, b.to.element, b.to.port));
    }
    QCOMPARE(session.document().bonds.size(), shipped.bonds.size());
    for (size_t i = 0; i < shipped.bonds.size(); ++i) {
      QCOMPARE(session.document().bonds[i].from.text(), shipped.bonds[i].from.text());
      QCOMPARE(session.document().bonds[i].to.text(), shipped.bonds[i].to.text());
    }
    view->setTool(DiagramView::Tool::Select);

    // A connection clicked is selected; its tooltip and the properties dock list the four
    // members it joins.
    ConnectionItem* first = scene.connectionItem(0);
    const std::vector<QPointF>& line = first->line();
    const QPointF middle = (line.front() + line.back()) / 2;
    testing::click(*view, middle);
    QCOMPARE(view->selection().connections, std::vector<int>({0}));
    const QString tip = scene.toolTipAt(middle);
    QVERIFY2(tip.contains("members (4)"), qPrintable(tip));
    QVERIFY(tip.contains(QString("R: a 3x3 matrix signal, base.frame \u2192 joint1.a")));
    QVERIFY(tip.contains(QString("v: a 3-bond, joint1.a \u2192 base.frame")));
    // The properties dock shows the selected connection's ends and members too.
    QVERIFY(window.properties()->elementId().empty());
    auto* members = window.properties()->findChild<QLabel*>("connectionMembers");
    QVERIFY(members != nullptr);
    QVERIFY2(
        members->text().contains(QString("R: a 3x3 matrix signal, base.frame \u2192 joint1.a")),
        qPrintable(members->text()));

    // Parameters as the dialog applies them, the outputs typed into the Outputs dock (the
    // visual model's columns left out), the run settings as the file has them.
    QVERIFY(window.applyParameters(shipped.parameters));
    OutputsPanel* outputs = window.outputs();
    int row = 0;
    for (const model::Output& o : shipped.outputs) {
      if (o.expr.rfind("visual.", 0) == 0) continue;
      QVERIFY(outputs->addOutput());
      QVERIFY(outputs->setCell(row, 0, QString::fromStdString(o.name)));
      QVERIFY(outputs->setCell(row, 1, QString::fromStdString(o.expr)));
      QVERIFY(outputs->setCell(row, 2, QString::fromStdString(o.unit)));
      ++row;
    }
    session.execute(edit::setRunSettings({}, shipped.run));

    // Model > Run with the run dialog's defaults (the model's run settings).
    RunDialog dialog(defaultRunParameters(session.document()));
    QSignalSpy finished(&window, &MainWindow::runFinished);
    QSignalSpy failed(&window, &MainWindow::runFailed);
    QVERIFY(window.startRun(dialog.parameters()));
    while (finished.isEmpty() && failed.isEmpty())
      QVERIFY(finished.wait(120000) || !failed.isEmpty());
    QVERIFY2(failed.isEmpty(),
             failed.isEmpty() ? "" : qPrintable(failed.first().first().toString()));
    QVERIFY(window.lastRun() != nullptr);
    const sim::ResultTable& edited = window.lastRun()->table;

    // The shipped model through the core, and the two runs side by side.
    const dae::BuiltModel model = dae::buildModel(kRobot);
    const sim::SimulationResult core = sim::simulate(model, sim::defaultRequest(model));
    QCOMPARE(core.run.status, solver::RunStatus::Finished);
    QCOMPARE(edited.rows.size(), core.table.rows.size());
    QCOMPARE(edited.rows.size(), size_t(2001));
    for (const char* name :
         {"t", "px", "py", "pz", "tau1", "tau2", "F3", "theta1", "theta2", "d3"}) {
      const std::vector<double> a = column(edited, name), b = column(core.table, name);
      QVERIFY2(a.size() == b.size() && !a.empty(), name);
      double largest = 0.0;
      for (size_t i = 0; i < a.size(); ++i)
        largest = std::max(largest, std::abs(a[i] - b[i]));
      qInfo("[measured] %s: largest difference from the shipped model's run %.3g", name, largest);
      QVERIFY2(largest <= 1e-9, qPrintable(QString("%1: %2").arg(name).arg(largest)));
    }
    // The efforts are not trivially zero: the comparison says something.
    double peak = 0.0;
    for (double tau : column(core.table, "tau1"))
      peak = std::max(peak, std::abs(tau));
    QVERIFY(peak > 1e-3);
  }
};

QTEST_MAIN(WindowBuildRobotTest)
#include "window_build_robot_test.moc"
