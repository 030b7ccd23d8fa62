// The main window edits a model: the mass-spring-damper built through the window's tools
// and commands, saved, reopened and compared; undone back to empty and redone, the saved
// files compared; run, the plotted series compared with the run's table.

#include "window_test_support.h"

#include <QAction>
#include <QDropEvent>
#include <QMimeData>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTimer>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "ergon/edit/commands.h"
#include "run/run_dialog.h"
#include "window/element_mime.h"
#include "window/equations_window.h"
#include "window/messages_panel.h"
#include "window/model_tree.h"
#include "window/parameters_dialog.h"
#include "window/plot_area.h"

using namespace ergon;
using namespace ergon::editor;

class WindowEditingTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { test::useTestSettings(); }

  // Built through the window, saved, reopened: the same document, the title follows.
  void buildSaveReopen() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    test::buildMassSpringDamper(window);
    QVERIFY(window.currentSession()->modified());
    QCOMPARE(window.windowTitle(), QString("untitled* — Ergon"));

    const QString file = dir.filePath("msd.bgm");
    QVERIFY(window.saveAs(file));
    QCOMPARE(window.windowTitle(), QString("msd.bgm — Ergon"));
    QVERIFY(!window.currentSession()->modified());
    const std::string saved = model::serializeComponent(window.currentSession()->document());
    QCOMPARE(test::fileText(file).toStdString(), saved);

    // Another window opens the file: the same canonical document.
    MainWindow other(test::quietOptions(dir.filePath("recovery")));
    QVERIFY(other.openFile(file));
    QCOMPARE(other.tabCount(), 1);
    QCOMPARE(model::serializeComponent(other.currentSession()->document()), saved);
    QCOMPARE(other.windowTitle(), QString("msd.bgm — Ergon"));

    // Byte for byte the example model the construction follows.
    QCOMPARE(test::fileText(file), test::fileText(test::massSpringDamperExample()));
  }

  // Undo everything back to the empty document and redo it all: the same saved file.
  void undoRedoEverything() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    edit::Session& session = *window.currentSession();
    const std::string empty = model::serializeComponent(session.document());
    test::buildMassSpringDamper(window);
    const QString first = dir.filePath("first.bgm");
    QVERIFY(window.saveAs(first));

    // The Edit menu's entries name the command; undo them all.
    QAction* undo = nullptr;
    for (QAction* a : window.findChildren<QAction*>())
      if (a->text().startsWith("&Undo")) undo = a;
    QVERIFY(undo);
    const size_t commands = session.historySize();
    QVERIFY(commands >= 15);
    QCOMPARE(undo->text(), QString("&Undo %1").arg(QString::fromStdString(session.undoText())));
    while (session.canUndo())
      undo->trigger();
    QCOMPARE(model::serializeComponent(session.document()), empty);
    QVERIFY(window.windowTitle().contains('*'));
    QVERIFY(!undo->isEnabled());

    // Redo them all and save again: byte for byte the first file.
    while (session.canRedo())
      session.redo();
    QCOMPARE(session.historyIndex(), commands);
    QVERIFY(!session.modified());
    const QString second = dir.filePath("second.bgm");
    QVERIFY(window.saveAs(second));
    QCOMPARE(test::fileText(second), test::fileText(first));
  }

  // A first run that records every variable: the automatic plot still draws only the
  // model's three declared outputs, not every column of the table.
  void automaticPlotDrawsTheOutputsOfARunWithEveryVariable() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    test::buildMassSpringDamper(window);
    RunParameters params;
    params.tEnd = 2.0;
    params.step = 0.05;
    params.variables = true;
    QSignalSpy finished(&window, &MainWindow::runFinished);
    QVERIFY(window.startRun(params));
    QVERIFY(finished.wait(60000));
    auto result = window.lastRun();
    QVERIFY(result);
    const auto& document = window.currentSession()->document();
    QCOMPARE(document.outputs.size(), size_t(3));
    QVERIFY(result->table.columns.size() > 1 + document.outputs.size());
    PlotWidget* outputs = window.plotArea()->plot("outputs");
    QVERIFY(outputs);
    QCOMPARE(outputs->graphCount(), 3);
    for (size_t k = 0; k < document.outputs.size(); ++k)
      QCOMPARE(outputs->spec().series[k].y, document.outputs[k].name);
  }

  // A run: the plot of the document's plot spec draws the table's columns; a second run
  // is overlaid.
  void runAndPlot() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    test::buildMassSpringDamper(window);
    QVERIFY(window.saveAs(dir.filePath("msd.bgm")));
    PlotArea* plots = window.plotArea();
    QVERIFY(plots);

    RunParameters params;
    params.tEnd = 20.0;
    params.step = 0.05;
    params.rtol = 1e-8;
    params.atol = 1e-10;
    QSignalSpy finished(&window, &MainWindow::runFinished);
    QVERIFY(window.startRun(params));
    QVERIFY(finished.wait(60000));
    auto result = window.lastRun();
    QVERIFY(result);
    QCOMPARE(result->run.status, solver::RunStatus::Finished);

    // Without plots of its own, the model gets one of every output; it draws the table's
    // (t, x), sample for sample.
    PlotWidget* position = plots->plot("outputs");
    QVERIFY(position);
    const auto& table = result->table;
    const auto xColumn = std::find(table.columns.begin(), table.columns.end(), "x");
    QVERIFY(xColumn != table.columns.end());
    const size_t c = static_cast<size_t>(xColumn - table.columns.begin());
    QCOMPARE(position->graphCount(), 3);
    const auto data = position->graphData(0);
    QCOMPARE(data.size(), table.rows.size());
    for (size_t i = 0; i < data.size(); ++i) {
      QCOMPARE(data[i].first, table.rows[i][0]);
      QCOMPARE(data[i].second, table.rows[i][c]);
    }
    // The step response settles towards F0/k = 0.5 m.
    QVERIFY(std::abs(table.rows.back()[c] - 0.5) < 0.05);

    // A second run overlays the first; a user plot of p against x shows both runs.
    QVERIFY(window.startRun(params));
    QVERIFY(finished.wait(60000));
    QCOMPARE(position->graphCount(), 6);
    QCOMPARE(plots->runs().size(), size_t(2));
    model::PlotSpec phase;
    phase.name = "phase";
    phase.series = {{"velocity", "x", ""}};
    PlotWidget* user = plots->addPlot(phase);
    QCOMPARE(user->graphCount(), 2);
    const auto curve = user->graphData(0);
    const size_t v = static_cast<size_t>(
        std::find(table.columns.begin(), table.columns.end(), "velocity") - table.columns.begin());
    QCOMPARE(curve.size(), table.rows.size());
    QCOMPARE(curve[7].first, table.rows[7][c]);
    QCOMPARE(curve[7].second, table.rows[7][v]);
    QVERIFY(plots->columns().contains("velocity"));

    // A document plot spec (one command) becomes a plot with the runs so far.
    model::PlotSpec spec;
    spec.name = "position";
    spec.title = "Position";
    spec.series = {{"x", "t", "x"}};
    window.currentSession()->execute(edit::setPlots({}, {spec}));
    QVERIFY(plots->plot("position"));
    QCOMPARE(plots->plot("position")->graphCount(), 2);
    QCOMPARE(plots->plot("position")->graphData(1), position->graphData(3));

    // The build reports counts in the messages dock; the equations window shows them.
    QSignalSpy built(&window, &MainWindow::buildFinished);
    window.showEquations();
    QVERIFY(built.wait(30000));
    QCOMPARE(built.front().front().toBool(), true);
    QVERIFY(window.equationsWindow());
    QVERIFY(window.equationsWindow()->listing().contains("spring"));
    QVERIFY(window.messages()->messages().contains("elements: 5 (5 bond-graph nodes, 4 bonds)"));
  }

  // The Parameters… and Run… dialogs of the window; Cancel stops a run.
  void windowDialogs() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    window.show();
    test::buildMassSpringDamper(window);
    edit::Session& session = *window.currentSession();

    // Parameters…: an edit in the dialog, OK: one command.
    const size_t before = session.historySize();
    QTimer::singleShot(0, &window, [&window] {
      auto* dialog = window.findChild<ParametersDialog*>();
      QVERIFY(dialog);
      QCOMPARE(dialog->nameField(1)->text(), QString("k"));
      dialog->valueField(1)->setText("9");
      dialog->accept();
    });
    window.editParameters();
    QCOMPARE(session.historySize(), before + 1);
    QCOMPARE(session.document().findParameter("k")->value, model::Value(9));

    // Run…: the model's run settings as defaults; a shorter run accepted.
    QSignalSpy finished(&window, &MainWindow::runFinished);
    QTimer::singleShot(0, &window, [&window] {
      auto* dialog = window.findChild<RunDialog*>();
      QVERIFY(dialog);
      RunParameters params = dialog->parameters();
      QCOMPARE(params.tEnd, 20.0);
      params.tEnd = 2.0;
      dialog->setParameters(params);
      dialog->accept();
    });
    window.runWithDialog();
    QVERIFY(finished.wait(60000));
    QCOMPARE(window.lastRun()->table.rows.back()[0], 2.0);

    // A long run, cancelled: it ends early, keeping what it computed; the window is idle.
    RunParameters longRun;
    longRun.tEnd = 1e4;
    longRun.step = 0.01;
    QVERIFY(window.startRun(longRun));
    QVERIFY(window.runController()->running());
    QTest::qWait(100);
    window.cancelRun();
    QVERIFY(finished.wait(60000));
    QVERIFY(window.lastRun()->table.rows.back()[0] < longRun.tEnd);
    QVERIFY(!window.runController()->running());
  }

  // A library drop on the canvas places the element; a message naming it selects it.
  void dropAndSelectFromMessage() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    window.show();
    DiagramView* view = window.currentView();
    QMimeData mime;
    mime.setData(kElementMimeType, elementToJson(test::libraryElement(window, "C")));
    const QPoint at = view->viewport()->rect().center();
    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(view->viewport(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(view->viewport(), &drop);
    const auto& elements = window.currentSession()->document().elements;
    QCOMPARE(elements.size(), size_t(1));
    QCOMPARE(elements.front().kind, model::ElementKind::C);
    const QString id = QString::fromStdString(elements.front().id);

    // Clicking a message that names the element selects it.
    view->setSelection({});
    window.messages()->addMessage(QString("model.bgm: element '%1': something to see").arg(id));
    QListWidgetItem* item = window.messages()->item(window.messages()->count() - 1);
    Q_EMIT window.messages()->itemClicked(item);
    QCOMPARE(view->selection().elements, std::vector<std::string>{id.toStdString()});
  }

  // A "#Name" instance opens its definition as a tab on the same session; the model tree
  // lists the instance; library references open their file as a document of its own.
  void openComponents() {
    QTemporaryDir dir;
    const QString file = dir.filePath("nested.bgm");
    QFile out(file);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(
        "{\"format\": \"ergon-bgm\", \"version\": 1, \"name\": \"nested\", "
        "\"elements\": [ "
        "{\"id\": \"cell\", \"kind\": \"component\", \"ref\": \"#Cell\", \"position\": [0, 0]}, "
        "{\"id\": \"lib\", \"kind\": \"component\", "
        "\"ref\": \"library:mechanics1d/mass-spring-cell.bgm\", \"position\": [200, 0]}], "
        "\"definitions\": {\"Cell\": {\"name\": \"Cell\", \"elements\": [ "
        "{\"id\": \"spring\", \"kind\": \"C\", \"C\": 1.0, \"position\": [0, 0]}]}}} ");
    out.close();

    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    QVERIFY2(window.openFile(file), qPrintable(window.lastError()));
    QCOMPARE(window.tabCount(), 1);
    QVERIFY(window.modelTree()->findItem("cell"));
    QVERIFY(window.modelTree()->findItem("lib"));

    // Double-click in the model tree opens the definition (the canvas asks the same).
    DiagramView* top = window.currentView();
    Q_EMIT window.modelTree()->itemActivated(window.modelTree()->findItem("cell"), 0);
    QCOMPARE(window.tabCount(), 2);
    QCOMPARE(window.currentView()->component(), edit::ComponentPath{"Cell"});
    QVERIFY(window.openComponent(top, "cell", "#Cell"));
    QCOMPARE(window.tabCount(), 2);
    QCOMPARE(&window.currentView()->session(), &top->session());
    QCOMPARE(window.currentView()->component(), edit::ComponentPath{"Cell"});

    // An edit in the definition's tab is one document's change.
    window.currentView()->placeElement(test::libraryElement(window, "R"), QPointF(50, 50));
    QCOMPARE(top->session().document().definitions.at("Cell")->elements.size(), size_t(2));
    QVERIFY(window.windowTitle().startsWith("nested.bgm*"));

    QVERIFY(window.openComponent(top, "lib", "library:mechanics1d/mass-spring-cell.bgm"));
    QCOMPARE(window.tabCount(), 3);
    QVERIFY(&window.currentView()->session() != &top->session());
    QVERIFY(window.windowTitle().startsWith("mass-spring-cell.bgm"));
  }

  // A definition made from the selection opens in a tab; undoing it closes the tab.
  void definitionTabFollowsUndo() {
    QTemporaryDir dir;
    MainWindow window(test::quietOptions(dir.filePath("recovery")));
    DiagramView* top = window.currentView();
    edit::Session& session = top->session();
    const std::string c = top->placeElement(test::libraryElement(window, "C"), QPointF(0, 0));
    const std::string r = top->placeElement(test::libraryElement(window, "R"), QPointF(100, 0));
    edit::Selection selection;
    selection.elements = {c, r};
    session.execute(edit::makeComponent({}, selection, "Pair", "pair"));
    QVERIFY(window.modelTree()->findItem("pair"));
    QVERIFY(window.openComponent(top, "pair", "#Pair"));
    QCOMPARE(window.tabCount(), 2);
    session.undo();
    QTRY_COMPARE(window.tabCount(), 1);
    QVERIFY(!window.modelTree()->findItem("pair"));
  }
};

QTEST_MAIN(WindowEditingTest)
#include "window_editing_test.moc"
