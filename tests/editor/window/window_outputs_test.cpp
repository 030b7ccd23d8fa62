// Outputs and variables through the window: an output declared from the canvas's context
// menu, saved, and written by `ergon run`; a variable plotted from the variables dock and
// recorded by the next run; Make output with the unit the variables dock shows; the outputs dock's
// edits as undo steps; a plot whose column no run has says so; an `output` block placed in the top
// component is warned about.

#include <QApplication>
#include <QContextMenuEvent>
#include <QMenu>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTreeWidget>
#include <QtTest>
#include <cmath>
#include <map>

#include "canvas/diagram_scene.h"
#include "canvas/element_item.h"
#include "ergon/base/file_io.h"
#include "ergon_process.h"
#include "window/messages_panel.h"
#include "window/outputs_panel.h"
#include "window/plot_area.h"
#include "window/variables_panel.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

// The mass-spring-damper example's step response.
const editor::test::StepResponse kExample;

// Opens the context menu at the centre of element `id` as a right click does, and
// triggers its entry starting with `entry`. False when the menu or the entry is missing.
bool triggerContextEntry(DiagramView& view, const std::string& id, const QString& entry) {
  ElementItem* item = view.diagramScene().elementItem(id);
  if (!item) return false;
  view.centerOn(item);
  const QPoint at = view.mapFromScene(item->sceneBoundingRect().center());
  QContextMenuEvent event(QContextMenuEvent::Mouse, at, view.viewport()->mapToGlobal(at));
  QApplication::sendEvent(view.viewport(), &event);
  QAction* chosen = nullptr;
  QMenu* shown = nullptr;
  for (QMenu* menu : view.findChildren<QMenu*>()) {
    for (QAction* a : menu->actions())
      if (a->text().startsWith(entry)) {
        chosen = a;
        shown = menu;
      }
  }
  if (!chosen) return false;
  chosen->trigger();
  shown->close();
  return true;
}

}  // namespace

class WindowOutputsTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { editor::test::useTestSettings(); }

  // The example without outputs: `ergon run` refuses it. "Make output of flow" on the mass
  // declares mass.f; saved, `ergon run` writes its column, the analytic velocity.
  void outputByContextMenuThenErgonRun() {
    QTemporaryDir dir;
    MainWindow window(editor::test::quietOptions(dir.filePath("recovery")));
    window.show();
    QVERIFY2(window.openFile(editor::test::massSpringDamperExample()),
             qPrintable(window.lastError()));
    DiagramView* view = window.currentView();
    edit::Session& session = view->session();

    // Remove the three outputs in the outputs dock (one undo step each).
    OutputsPanel* outputs = window.outputs();
    QCOMPARE(outputs->table()->rowCount(), 3);
    const size_t history = session.historySize();
    while (outputs->table()->rowCount() > 0)
      QVERIFY(outputs->removeOutput(0));
    QCOMPARE(session.historySize(), history + 3);
    const QString bare = dir.filePath("bare.bgm");
    QVERIFY(window.saveAs(bare));
    ergon::test::ProcessResult refused =
        ergon::test::runErgon({"run", bare.toStdString(), "--t-end", "1"});
    QVERIFY(refused.status != 0);

    // The context menu on the mass: plot and output entries for its bond's flow and its state.
    QVERIFY(triggerContextEntry(*view, "mass", "Make output of flow (mass.f)"));
    const model::Output* declared = editor::test::outputNamed(session.document(), "mass_f");
    QVERIFY(declared);
    QCOMPARE(QString::fromStdString(declared->expr), QString("mass.f"));
    QCOMPARE(session.undoText(), std::string("Add output 'mass_f'"));
    QCOMPARE(outputs->table()->rowCount(), 1);
    QCOMPARE(outputs->table()->item(0, 1)->text(), QString("mass.f"));

    // Saved and run by the command line: a column mass_f with the analytic velocity.
    const QString file = dir.filePath("declared.bgm");
    QVERIFY(window.saveAs(file));
    const std::string csv = dir.filePath("out.csv").toStdString();
    ergon::test::ProcessResult run = ergon::test::runErgon(
        {"run", file.toStdString(), "--t-end", "5", "--step", "0.5", "--out", csv});
    QVERIFY2(run.status == 0, run.err.c_str());
    const QStringList lines = QString::fromStdString(readFile(csv)).trimmed().split('\n');
    QCOMPARE(lines.size(), 1 + 11);
    QCOMPARE(lines[0], QString("t,mass_f"));
    for (int i = 1; i < lines.size(); ++i) {
      const QStringList cells = lines[i].split(',');
      QCOMPARE(cells.size(), 2);
      const double t = cells[0].toDouble(), v = cells[1].toDouble();
      QVERIFY2(std::abs(v - kExample.velocity(t)) < 1e-5,
               qPrintable(QString("t = %1: %2 vs %3").arg(t).arg(v).arg(kExample.velocity(t))));
    }
  }

  // Build, find spring.q in the variables dock, press Plot: a plot that says no run is
  // there yet; the run records the variable for it (the analytic position); Make output from
  // the dock declares mass.p.
  void plotFromTheVariablesDock() {
    QTemporaryDir dir;
    MainWindow window(editor::test::quietOptions(dir.filePath("recovery")));
    window.show();
    QVERIFY2(window.openFile(editor::test::massSpringDamperExample()),
             qPrintable(window.lastError()));
    edit::Session& session = *window.currentSession();
    VariablesPanel* variables = window.variables();
    QVERIFY(variables->visibleVariables().isEmpty());

    // Build: every variable of the flat model, the outputs first; the search narrows.
    QSignalSpy built(&window, &MainWindow::buildFinished);
    QVERIFY(window.buildModel());
    QVERIFY(built.wait(60000));
    QCOMPARE(built.first().first().toBool(), true);
    const QStringList all = variables->visibleVariables();
    for (const char* name : {"x", "velocity", "energy", "spring.q", "mass.p", "mass.f", "force.e"})
      QVERIFY2(all.contains(name), name);
    QCOMPARE(variables->findVariable("spring.q")->text(1), QString("state"));
    QCOMPARE(variables->findVariable("mass.f")->text(1), QString("flow"));
    QCOMPARE(variables->findVariable("spring.q")->text(2), QString("m"));  // output x's unit
    variables->setFilter("SPRING");
    const QStringList found = variables->visibleVariables();
    QVERIFY(found.contains("spring.q"));
    QVERIFY(!found.contains("mass.p"));
    for (const QString& name : found)
      QVERIFY2(name.contains("spring"), qPrintable(name));

    // Plot it with the dock's button: one undo step, a plot waiting for a run.
    QVERIFY(variables->selectVariable("spring.q"));
    const size_t history = session.historySize();
    QTest::mouseClick(variables->findChild<QPushButton*>("plotVariableButton"), Qt::LeftButton);
    QCOMPARE(session.historySize(), history + 1);
    PlotArea* plots = window.plotArea();
    PlotWidget* plot = plots->plot("plot_spring_q");
    QVERIFY(plot);
    QCOMPARE(plots->currentPlot(), plot);
    QVERIFY(plot->message().contains("No run yet"));

    // A run records it: the analytic position.
    RunParameters params = defaultRunParameters(session.document());
    params.tEnd = 5.0;
    params.step = 0.05;
    QSignalSpy finished(&window, &MainWindow::runFinished);
    QVERIFY(window.startRun(params));
    QVERIFY(finished.wait(60000));
    QCOMPARE(plot->graphCount(), 1);
    QVERIFY(plot->message().isEmpty());
    const auto points = plot->graphData(0);
    QCOMPARE(points.size(), size_t(101));
    for (const auto& [t, x] : points)
      QVERIFY2(std::abs(x - kExample.position(t)) < 1e-5, qPrintable(QString::number(t)));

    // Make output from the dock.
    variables->setFilter("");
    QVERIFY(variables->selectVariable("mass.p"));
    QTest::mouseClick(variables->findChild<QPushButton*>("makeOutputButton"), Qt::LeftButton);
    QVERIFY(editor::test::outputNamed(session.document(), "mass_p"));
  }

  // Make output carries the unit the variables dock shows, and none where it shows none:
  // from the dock, mass.f (the unit of the file's output of exactly it, velocity's) and the
  // parameter k (the file's unit of k), mass.p without one (nothing in the file gives it one);
  // from the context menu on the spring, spring.q (output x's unit). The units are read from
  // the file on its own. Saved, the file's outputs have those units, and `ergon run` writes
  // their columns: the analytic position and velocity, the momentum m v, the value of k.
  void makeOutputCarriesTheDocksUnit() {
    QTemporaryDir dir;
    MainWindow window(editor::test::quietOptions(dir.filePath("recovery")));
    window.show();
    const QString example = editor::test::massSpringDamperExample();
    QVERIFY2(window.openFile(example), qPrintable(window.lastError()));
    edit::Session& session = *window.currentSession();
    QSignalSpy built(&window, &MainWindow::buildFinished);
    QVERIFY(window.buildModel());
    QVERIFY(built.wait(60000));
    QCOMPARE(built.first().first().toBool(), true);

    // The oracle: what the file says, read on its own.
    const model::Component file = model::loadComponentFile(example.toStdString());
    const auto outputUnit = [&file](const std::string& expr) {
      for (const model::Output& o : file.outputs)
        if (o.expr == expr) return o.unit;
      return std::string();
    };
    std::string unitOfK;
    double k = 0.0;
    for (const model::Parameter& p : file.parameters)
      if (p.name == "k") {
        unitOfK = p.unit;
        k = p.value.get<double>();
      }
    QVERIFY(!outputUnit("mass.f").empty() && !outputUnit("spring.q").empty());
    QVERIFY(!unitOfK.empty());
    QVERIFY(outputUnit("mass.p").empty());

    // The output of `expr` Make output added (not one of the file's), or null.
    const auto added = [&session, &file](const std::string& expr) -> const model::Output* {
      for (const model::Output& o : session.document().outputs)
        if (o.expr == expr && !editor::test::outputNamed(file, o.name)) return &o;
      return nullptr;
    };

    // From the dock, with its button.
    VariablesPanel* variables = window.variables();
    auto* button = variables->findChild<QPushButton*>("makeOutputButton");
    for (const char* name : {"mass.f", "k", "mass.p"}) {
      QVERIFY2(variables->selectVariable(name), name);
      QTest::mouseClick(button, Qt::LeftButton);
      QVERIFY2(added(name), name);
    }
    QCOMPARE(added("mass.f")->unit, outputUnit("mass.f"));
    QCOMPARE(added("k")->unit, unitOfK);
    QCOMPARE(added("mass.p")->unit, std::string());

    // From the context menu on the spring: its state.
    QVERIFY(
        triggerContextEntry(*window.currentView(), "spring", "Make output of state (spring.q)"));
    QVERIFY(added("spring.q"));
    QCOMPARE(added("spring.q")->unit, outputUnit("spring.q"));

    // Saved: the file's outputs with those units.
    const QString saved = dir.filePath("units.bgm");
    QVERIFY(window.saveAs(saved));
    const model::Component reread = model::loadComponentFile(saved.toStdString());
    std::map<std::string, std::string> names;  // expression -> the added output's name
    for (const char* expr : {"mass.f", "k", "mass.p", "spring.q"}) {
      const model::Output* o = added(expr);
      const model::Output* back = editor::test::outputNamed(reread, o->name);
      QVERIFY2(back, o->name.c_str());
      QCOMPARE(back->expr, std::string(expr));
      QCOMPARE(back->unit, o->unit);
      names[expr] = o->name;
    }

    // `ergon run` of the saved file writes their columns.
    const std::string csv = dir.filePath("units.csv").toStdString();
    ergon::test::ProcessResult run = ergon::test::runErgon(
        {"run", saved.toStdString(), "--t-end", "5", "--step", "0.5", "--out", csv});
    QVERIFY2(run.status == 0, run.err.c_str());
    const QStringList lines = QString::fromStdString(readFile(csv)).trimmed().split('\n');
    QCOMPARE(lines.size(), 1 + 11);
    const QStringList header = lines[0].split(',');
    std::map<std::string, int> column;
    for (const auto& [expr, name] : names) {
      column[expr] = static_cast<int>(header.indexOf(QString::fromStdString(name)));
      QVERIFY2(column[expr] > 0, qPrintable(lines[0]));
    }
    for (int i = 1; i < lines.size(); ++i) {
      const QStringList cells = lines[i].split(',');
      QCOMPARE(cells.size(), header.size());
      const double t = cells[0].toDouble();
      const auto at = [&](const char* expr) { return cells[column[expr]].toDouble(); };
      QVERIFY2(std::abs(at("mass.f") - kExample.velocity(t)) < 1e-5, qPrintable(lines[i]));
      QVERIFY2(std::abs(at("spring.q") - kExample.position(t)) < 1e-5, qPrintable(lines[i]));
      QVERIFY2(std::abs(at("mass.p") - kExample.m * kExample.velocity(t)) < 1e-5,
               qPrintable(lines[i]));
      QCOMPARE(at("k"), k);
    }
  }

  // The outputs dock: a rename is one step and the plots follow; an invalid name is
  // refused with a message and makes no step. A plot of a column no run has says so.
  void outputsDockAndMissingColumns() {
    QTemporaryDir dir;
    MainWindow window(editor::test::quietOptions(dir.filePath("recovery")));
    QVERIFY2(window.openFile(editor::test::massSpringDamperExample()),
             qPrintable(window.lastError()));
    edit::Session& session = *window.currentSession();
    session.execute(edit::setPlots({}, {{"motion", "", "", "", {{"x", "t", ""}}},
                                        {"ghost", "", "", "", {{"nothing.here", "t", ""}}}}));
    OutputsPanel* outputs = window.outputs();

    const size_t history = session.historySize();
    QVERIFY(outputs->setCell(0, 0, "position"));
    QCOMPARE(session.historySize(), history + 1);
    QCOMPARE(session.document().plots[0].series[0].y, std::string("position"));
    QVERIFY(!outputs->setCell(0, 0, "not a name"));
    QCOMPARE(session.historySize(), history + 1);
    QCOMPARE(session.document().outputs[0].name, std::string("position"));
    // (the refused text stays in its red cell, with the message; window_outputs_validation_test)
    QCOMPARE(outputs->table()->item(0, 0)->text(), QString("not a name"));
    QVERIFY(outputs->cellProblem(0, 0).contains("is not an identifier"));
    QVERIFY(window.messages()->messages().last().contains("is not an identifier"));

    // The run records every variable (the ghost plot asks for one); the ghost's is not there.
    RunParameters params = defaultRunParameters(session.document());
    params.tEnd = 1.0;
    params.step = 0.1;
    QSignalSpy finished(&window, &MainWindow::runFinished);
    QVERIFY(window.startRun(params));
    QVERIFY(finished.wait(60000));
    PlotWidget* motion = window.plotArea()->plot("motion");
    PlotWidget* ghost = window.plotArea()->plot("ghost");
    QVERIFY(motion && ghost);
    QCOMPARE(motion->graphCount(), 1);
    QVERIFY(motion->message().isEmpty());
    QCOMPARE(ghost->graphCount(), 0);
    QVERIFY2(ghost->message().contains("no column \"nothing.here\""), qPrintable(ghost->message()));
  }
  // An `output` block placed in the model's top component declares no model output: the
  // messages warn once per block (naming it, so that the canvas marks it), a move does not
  // warn again, an undo that brings one back does, a build clears the list and warns again; a
  // component with ports (a library file opened for editing) is not warned about.
  void outputBlockInTheTopComponentIsWarned() {
    editor::test::QuietWindow w;
    MainWindow& window = w.window;
    window.newDocument();
    editor::test::buildMassSpringDamper(window);
    DiagramView* view = window.currentView();
    auto warnings = [&window] {
      QStringList found;
      for (const QString& m : window.messages()->messages())
        if (m.contains("output block in the model's top component has no effect")) found << m;
      return found;
    };
    QVERIFY(warnings().isEmpty());
    const std::string out =
        view->placeElement(editor::test::libraryElement(window, "output"), QPointF(300, 0));
    QCOMPARE(warnings().size(), 1);
    QVERIFY2(warnings().front().contains(QString("element '%1'").arg(QString::fromStdString(out))),
             qPrintable(warnings().front()));
    QVERIFY(warnings().front().contains("Outputs dock"));
    ElementItem* item = view->diagramScene().elementItem(out);
    QVERIFY(item != nullptr);
    QCOMPARE(item->problems().size(), 1);
    // Moved: still one warning.
    window.currentSession()->execute(edit::moveElements({}, {out}, model::Point{20.0, 0.0}));
    QCOMPARE(warnings().size(), 1);
    // A second block: its own warning.
    const std::string second =
        view->placeElement(editor::test::libraryElement(window, "output"), QPointF(300, 100));
    QCOMPARE(warnings().size(), 2);
    QVERIFY(
        warnings().last().contains(QString("element '%1'").arg(QString::fromStdString(second))));
    // A build starts the list afresh and warns of both again, once each.
    QSignalSpy built(&window, &MainWindow::buildFinished);
    window.buildModel();
    QVERIFY(built.wait(30000));
    QCOMPARE(warnings().size(), 2);
    // Removed: no warning at the next build.
    edit::Selection both;
    both.elements = {out, second};
    window.currentSession()->execute(edit::removeItems({}, both));
    // Brought back by undo: named again (the build's two warnings are still listed).
    window.currentSession()->undo();
    QCOMPARE(warnings().size(), 4);
    window.currentSession()->redo();
    window.buildModel();
    QVERIFY(built.wait(30000));
    QVERIFY(warnings().isEmpty());

    // A library component opened for editing has ports: its output blocks are not warned.
    QVERIFY(w.open(QString(ERGON_MODELS_DIR) + "/library/mechanics3d/revolute.bgm"));
    QVERIFY(warnings().isEmpty());
  }
};

QTEST_MAIN(WindowOutputsTest)
#include "window_outputs_test.moc"
