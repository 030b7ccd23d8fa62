// The RRP robot built in the editor from the mechanics3d library, as a user builds it: the
// components and the visual model's ipc block dropped from the library dock onto the canvas,
// renamed and given their properties, inputs and overrides in the properties dock, the frames
// joined by dragging from bundle port to bundle port, the drives bonded with the Bond tool and
// the ipc block's inputs linked with the Signal tool, the parameters typed into the
// Parameters dialog (Model > Parameters…, its Add parameter and OK buttons), the outputs
// declared in the Outputs dock, then the tool bar's Run with the settings typed into the run
// dialog. The run's tip is checked against Eq. 2 of the reference page, its joints against
// Eq. 3 and its efforts against the Newton-Euler model of tests/robot/rnea.h; the saved file
// against the shipped models/robot-rrp/robot.bgm, element by element.

#include <QApplication>
#include <QCheckBox>
#include <QDialog>
#include <QDropEvent>
#include <QLabel>
#include <QMimeData>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolBar>
#include <QtTest>
#include <cmath>
#include <functional>
#include <set>

#include "../../robot/rnea.h"
#include "../canvas/canvas_mouse.h"
#include "canvas/connection_item.h"
#include "canvas/diagram_scene.h"
#include "canvas/element_item.h"
#include "ergon/sim/simulation.h"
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

// Calls `open`, which shows a modal dialog and returns when it is closed, and `drive` on the
// dialog once it is up (found as the application's active modal widget); a dialog that
// `drive` left open is rejected so that the test goes on. False when no dialog came.
bool withModalDialog(const std::function<void()>& open,
                     const std::function<void(QDialog&)>& drive) {
  bool seen = false;
  QTimer poll;
  poll.setInterval(20);
  QObject::connect(&poll, &QTimer::timeout, [&] {
    auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
    if (dialog == nullptr || seen) return;
    seen = true;
    poll.stop();
    drive(*dialog);
    if (dialog->isVisible()) dialog->reject();
  });
  poll.start();
  open();
  return seen;
}

// Replaces the text of `field` by typing `text` into it, as a user does.
void typeInto(QLineEdit* field, const QString& text) {
  field->setFocus();
  field->selectAll();
  QTest::keyClick(field, Qt::Key_Backspace);
  QTest::keyClicks(field, text);
}

// "from -> to" of each bond, signal link or connection, in no particular order.
template <typename Line>
std::multiset<std::string> lineTexts(const std::vector<Line>& lines) {
  std::multiset<std::string> texts;
  for (const Line& line : lines)
    texts.insert(line.from.text() + " -> " + line.to.text());
  return texts;
}

// Whether `saved` is the model `shipped` is: every element with its kind, properties,
// inputs, overrides, label, place and turn; the same bonds, signal links and connections;
// the parameters, outputs and run settings.
void expectSameModel(const model::Component& saved, const model::Component& shipped) {
  QCOMPARE(saved.elements.size(), shipped.elements.size());
  for (const model::Element& e : shipped.elements) {
    const model::Element* s = saved.findElement(e.id);
    QVERIFY2(s != nullptr, e.id.c_str());
    QVERIFY2(s->kind == e.kind, e.id.c_str());
    QVERIFY2(s->properties == e.properties, e.id.c_str());
    QVERIFY2(s->inputs == e.inputs, e.id.c_str());
    QVERIFY2(s->overrides == e.overrides, e.id.c_str());
    QCOMPARE(s->label, e.label);
    QVERIFY2(s->position == e.position, e.id.c_str());
    QCOMPARE(s->rotation, e.rotation);
    QCOMPARE(s->dim, e.dim);
  }
  QVERIFY(lineTexts(saved.bonds) == lineTexts(shipped.bonds));
  QVERIFY(lineTexts(saved.signals) == lineTexts(shipped.signals));
  QVERIFY(lineTexts(saved.connections) == lineTexts(shipped.connections));
  QCOMPARE(saved.parameters.size(), shipped.parameters.size());
  for (size_t i = 0; i < shipped.parameters.size(); ++i) {
    const model::Parameter &a = saved.parameters[i], &b = shipped.parameters[i];
    QCOMPARE(a.name, b.name);
    QVERIFY2(a.value == b.value, b.name.c_str());
    QCOMPARE(a.unit, b.unit);
    QCOMPARE(a.description, b.description);
  }
  QCOMPARE(saved.outputs.size(), shipped.outputs.size());
  for (size_t i = 0; i < shipped.outputs.size(); ++i) {
    QCOMPARE(saved.outputs[i].name, shipped.outputs[i].name);
    QCOMPARE(saved.outputs[i].expr, shipped.outputs[i].expr);
    QCOMPARE(saved.outputs[i].unit, shipped.outputs[i].unit);
  }
  QCOMPARE(saved.run.tEnd, shipped.run.tEnd);
  QCOMPARE(saved.run.step, shipped.run.step);
  QCOMPARE(saved.run.rtol, shipped.run.rtol);
  QCOMPARE(saved.run.atol, shipped.run.atol);
  QVERIFY(saved.run.maxStep == shipped.run.maxStep);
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

    // View > Snap to grid off: the shipped places are not on the 20-unit grid.
    auto* snap = window.findChild<QAction*>("snapAction");
    QVERIFY(snap != nullptr && snap->isChecked());
    snap->trigger();
    QVERIFY(!snap->isChecked());

    // Every element of the shipped top level, the visual model's ipc block too, dropped from
    // the library at its place, then renamed, labelled and set up in the properties dock.
    for (const model::Element& e : shipped.elements) {
      QString entry;
      if (e.kind == model::ElementKind::Component)
        entry = QString::fromStdString(e.properties.at("ref").get<std::string>()).section('/', -1);
      else
        entry = QString::fromStdString(model::kindName(e.kind));
      const std::string placed =
          dropFromLibrary(window, entry, QPointF(e.position.x, e.position.y));
      QVERIFY2(!placed.empty(),
               qPrintable(entry + ": " + window.messages()->messages().join("; ")));
      QVERIFY(test::setPropertyInDock(window, placed, "id", QString::fromStdString(e.id)));
      QVERIFY(test::setPropertyInDock(window, e.id, "label", QString::fromStdString(e.label)));
      for (const auto& [key, value] : e.properties)
        if (key != "ref")
          QVERIFY(test::setPropertyInDock(window, e.id, QString::fromStdString(key),
                                          valueToText(value)));
      QStringList inputs;
      for (const std::string& input : e.inputs)
        inputs << QString::fromStdString(input);
      if (!inputs.isEmpty())
        QVERIFY(test::setPropertyInDock(window, e.id, "inputs", inputs.join(", ")));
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
    QCOMPARE(session.document().elements.size(), shipped.elements.size());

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

    // The ipc block's inputs: a signal link from each joint's q, drawn with the Signal tool.
    view->setTool(DiagramView::Tool::DrawSignal);
    for (const model::SignalLink& link : shipped.signals)
      testing::drag(*view, portOf(*view, link.from.element, link.from.port),
                    portOf(*view, link.to.element, link.to.port));
    view->setTool(DiagramView::Tool::Select);
    QCOMPARE(session.document().signals.size(), shipped.signals.size());

    // Model > Parameters…: a row added with its button for each parameter, its four fields
    // typed, then OK.
    QAction* parametersAction = window.findChild<QAction*>("parametersAction");
    QVERIFY(parametersAction != nullptr);
    QString problem;
    const bool parametersShown = withModalDialog(
        [&] { parametersAction->trigger(); },
        [&](QDialog& dialog) {
          auto* add = dialog.findChild<QPushButton*>("addParameter");
          auto* ok = dialog.findChild<QPushButton*>("ok");
          if (add == nullptr || ok == nullptr) {
            problem = "the parameters dialog has no addParameter or ok button";
            return;
          }
          for (size_t i = 0; i < shipped.parameters.size(); ++i) {
            const model::Parameter& p = shipped.parameters[i];
            QTest::mouseClick(add, Qt::LeftButton);
            const QString row = QString::number(i);
            const std::pair<const char*, QString> fields[] = {
                {"name_", QString::fromStdString(p.name)},
                {"value_", valueToText(p.value)},
                {"unit_", QString::fromStdString(p.unit)},
                {"description_", QString::fromStdString(p.description)}};
            for (const auto& [field, text] : fields) {
              auto* edit = dialog.findChild<QLineEdit*>(QString(field) + row);
              if (edit == nullptr) {
                problem = QString("no field %1%2").arg(field, row);
                return;
              }
              typeInto(edit, text);
            }
          }
          if (!ok->isEnabled())
            problem = "OK is disabled: " + dialog.findChild<QLabel*>("error")->text();
          QTest::mouseClick(ok, Qt::LeftButton);
        });
    QVERIFY(parametersShown);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QCOMPARE(session.document().parameters.size(), shipped.parameters.size());

    // The outputs typed into the Outputs dock, the visual model's columns among them.
    OutputsPanel* outputs = window.outputs();
    for (size_t row = 0; row < shipped.outputs.size(); ++row) {
      const model::Output& o = shipped.outputs[row];
      const int r = static_cast<int>(row);
      QVERIFY(outputs->addOutput());
      QVERIFY(outputs->setCell(r, 0, QString::fromStdString(o.name)));
      QVERIFY(outputs->setCell(r, 1, QString::fromStdString(o.expr)));
      QVERIFY(outputs->setCell(r, 2, QString::fromStdString(o.unit)));
    }

    // Model > Run… from the tool bar's button: the settings typed into the run dialog, kept
    // with the model, and Run.
    QSignalSpy finished(&window, &MainWindow::runFinished);
    QSignalSpy failed(&window, &MainWindow::runFailed);
    auto* bar = window.findChild<QToolBar*>("toolsBar");
    auto* runAction = window.findChild<QAction*>("runAction");
    QVERIFY(bar != nullptr && runAction != nullptr);
    QWidget* runButton = bar->widgetForAction(runAction);
    QVERIFY(runButton != nullptr);
    const bool runShown = withModalDialog(
        [&] { QTest::mouseClick(runButton, Qt::LeftButton); },
        [&](QDialog& dialog) {
          const std::pair<const char*, double> fields[] = {{"tEnd", shipped.run.tEnd},
                                                           {"step", shipped.run.step},
                                                           {"rtol", shipped.run.rtol},
                                                           {"atol", shipped.run.atol}};
          for (const auto& [name, value] : fields) {
            auto* edit = dialog.findChild<QLineEdit*>(name);
            if (edit == nullptr) {
              problem = QString("the run dialog has no field %1").arg(name);
              return;
            }
            typeInto(edit, QString::number(value, 'g', 17));
          }
          auto* keep = dialog.findChild<QCheckBox*>("keep");
          auto* run = dialog.findChild<QPushButton*>("run");
          if (keep == nullptr || run == nullptr) {
            problem = "the run dialog has no keep box or run button";
            return;
          }
          QTest::mouseClick(keep, Qt::LeftButton);
          QTest::mouseClick(run, Qt::LeftButton);
        });
    QVERIFY(runShown);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    while (finished.isEmpty() && failed.isEmpty())
      QVERIFY(finished.wait(120000) || !failed.isEmpty());
    QVERIFY2(failed.isEmpty(),
             failed.isEmpty() ? "" : qPrintable(failed.first().first().toString()));
    QVERIFY(window.lastRun() != nullptr);
    QCOMPARE(window.lastRun()->run.status, solver::RunStatus::Finished);
    const sim::ResultTable& table = window.lastRun()->table;
    QCOMPARE(table.rows.size(), size_t(2001));
    // Without the 3D view the visual model's columns are left out, with a note.
    QVERIFY(column(table, "pxv").empty());

    // The run against the reference page: the tip against Eq. 2 at the joint values of Eq. 3,
    // the joints against Eq. 3, the efforts against the Newton-Euler model (tests/robot/rnea.h),
    // within the bounds tests/robot holds the shipped model to at its settings.
    const std::vector<double> t = column(table, "t");
    const std::vector<double> px = column(table, "px"), py = column(table, "py"),
                              pz = column(table, "pz");
    const char* const joints[3] = {"theta1", "theta2", "d3"};
    const char* const efforts[3] = {"tau1", "tau2", "F3"};
    double tipError = 0.0;
    double jointError = 0.0;  // relative to each joint's amplitude
    double effortPeak[3] = {0.0, 0.0, 0.0};
    double effortError[3] = {0.0, 0.0, 0.0};
    QCOMPARE(px.size(), t.size());
    for (int j = 0; j < 3; ++j) {
      QCOMPARE(column(table, joints[j]).size(), t.size());
      QCOMPARE(column(table, efforts[j]).size(), t.size());
    }
    for (size_t i = 0; i < t.size(); ++i) {
      const robot_test::JointState s = robot_test::trajectory(t[i]);
      const Eigen::Vector3d exact = robot_test::tipEq2(s.q);
      tipError = std::max(tipError, (Eigen::Vector3d(px[i], py[i], pz[i]) - exact).norm());
      const Eigen::Vector3d reference = robot_test::rnea(s.q, s.qd, s.qdd);
      for (int j = 0; j < 3; ++j) {
        jointError = std::max(jointError, std::abs(column(table, joints[j])[i] - s.q(j)) /
                                              std::abs(robot_test::kAmplitude[j]));
        const double effort = column(table, efforts[j])[i];
        effortPeak[j] = std::max(effortPeak[j], std::abs(effort));
        effortError[j] = std::max(effortError[j], std::abs(effort - reference(j)));
      }
    }
    qInfo("[measured] tip |p - p_Eq2| max %.3g m, joints - Eq. 3 max / amplitude %.3g", tipError,
          jointError);
    QVERIFY2(tipError <= 1e-8, qPrintable(QString::number(tipError)));
    QVERIFY2(jointError <= 2.0 * shipped.run.rtol, qPrintable(QString::number(jointError)));
    for (int j = 0; j < 3; ++j) {
      qInfo("[measured] %s |model - RNEA| max / peak %.3g", efforts[j],
            effortError[j] / effortPeak[j]);
      QVERIFY(effortPeak[j] > 1e-4);
      QVERIFY2(effortError[j] <= 1e-6 * effortPeak[j], efforts[j]);
    }

    // Saved, the file is the shipped robot's model: the same elements, bonds, signal links,
    // connections, parameters, outputs and run settings (its name, description and plots are
    // not built here).
    QTemporaryDir dir;
    const QString file = dir.filePath("robot.bgm");
    QVERIFY(window.saveAs(file));
    expectSameModel(model::loadComponentFile(file.toStdString()), shipped);
  }
};

QTEST_MAIN(WindowBuildRobotTest)
#include "window_build_robot_test.moc"
