// The variables dock's watched values and a definition tab's variables: a watched output or
// variable shows its value in the document's last run, at the last sample or at the dock's
// time cursor (against the mass-spring-damper's analytic solution), is recorded by runs,
// follows a new run and belongs to its document; a definition's tab lists the definition's
// own variables when it builds alone, else says why; the canvas's tooltips name an element's
// law and give its variables' values in the last run.

#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTreeWidget>
#include <QtTest>
#include <cmath>

#include "canvas/diagram_scene.h"
#include "canvas/element_item.h"
#include "run/run_parameters.h"
#include "window/library_panel.h"
#include "window/variables_panel.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

const QString kMassSpringDamper = ERGON_MODELS_DIR "/examples/mass-spring-damper.bgm";

// The mass-spring-damper (m = 1, b = 0.4, F0 = 2 from t = 0, at rest at the start) with
// stiffness k: position and momentum (p = m v) at t.
struct Exact {
  double k = 4.0;
  double a() const { return 0.4 / 2.0; }
  double wd() const { return std::sqrt(k - a() * a()); }
  double x(double t) const {
    return 2.0 / k *
           (1.0 - std::exp(-a() * t) * (std::cos(wd() * t) + a() / wd() * std::sin(wd() * t)));
  }
  double p(double t) const { return 2.0 / wd() * std::exp(-a() * t) * std::sin(wd() * t); }
};

bool build(MainWindow& window) {
  QSignalSpy built(&window, &MainWindow::buildFinished);
  window.buildModel();
  return built.wait(30000) && built.front().front().toBool();
}

bool run(MainWindow& window, double tEnd, double step) {
  RunParameters params = defaultRunParameters(window.currentSession()->document());
  params.tEnd = tEnd;
  params.step = step;
  QSignalSpy finished(&window, &MainWindow::runFinished);
  return window.startRun(params) && finished.wait(60000);
}

// The watched value of `column` as a number (NaN when it is not one).
double watched(VariablesPanel* panel, const QString& column) {
  bool ok = false;
  const double v = panel->watchedValue(column).toDouble(&ok);
  return ok ? v : std::nan("");
}

}  // namespace

class WindowWatchTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { test::useTestSettings(); }

  // Hovering the mass: its id, kind, law and the property that sets it; its bond's effort and
  // flow, the flow with its value in the last run (the output "velocity" is mass.f) against
  // the closed form. Before a run the names alone.
  void tooltipsNameTheLawAndTheLastRunsValues() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY(w.open(kMassSpringDamper));
    DiagramScene& scene = window.currentView()->diagramScene();
    const QPointF mass = scene.elementItem("mass")->sceneBoundingRect().center();
    const QString before = scene.toolTipAt(mass);
    QVERIFY2(before.startsWith("mass (I): inertia: p' = e; f = p/I"), qPrintable(before));
    QVERIFY2(before.contains("\nI = m"), qPrintable(before));
    QVERIFY2(before.contains("mass.f") && !before.contains("mass.f ="), qPrintable(before));

    QVERIFY(run(window, 2.0, 0.01));
    const QString after = scene.toolTipAt(mass);
    const QRegularExpression flow("mass\\.f = ([-+0-9.e]+) \\(run 1, t = 2 s\\)");
    const QRegularExpressionMatch m = flow.match(after);
    QVERIFY2(m.hasMatch(), qPrintable(after));
    const double v = m.captured(1).toDouble();
    const double exact = Exact{}.p(2.0);  // m = 1: v = p
    QVERIFY2(std::abs(v - exact) < 1e-5 * std::abs(exact), qPrintable(after));
    QVERIFY2(!after.contains("mass.e ="), qPrintable(after));  // not recorded: no value

    // The library's entries say what each kind is; its `output` that it is no model output.
    QVERIFY(window.library()->findItem("I")->toolTip(0).contains("inertia: p' = e"));
    QVERIFY(window.library()->findItem("output")->toolTip(0).contains("not a model output"));
  }

  void watchedValuesFollowRunsAndTheCursor() {
    test::QuietWindow w;
    MainWindow& window = w.window;
    QVERIFY(w.open(kMassSpringDamper));
    DiagramView* model = window.currentView();
    VariablesPanel* panel = window.variables();
    QVERIFY(build(window));
    auto* watchButton = panel->findChild<QPushButton*>("watchVariableButton");
    QVERIFY(watchButton != nullptr);

    // Watch the output x and the variable mass.p (not an output) with the button.
    QVERIFY(panel->selectVariable("x"));
    QTest::mouseClick(watchButton, Qt::LeftButton);
    QVERIFY(panel->selectVariable("mass.p"));
    QTest::mouseClick(watchButton, Qt::LeftButton);
    QCOMPARE(panel->watched(), (QStringList{"x", "mass.p"}));
    QCOMPARE(panel->watchedValue("x"), QString("no run yet"));

    // A run: the last sample (t = 5) of both, mass.p recorded because it is watched.
    QVERIFY(run(window, 5.0, 0.05));
    const Exact exact;
    QVERIFY2(std::abs(watched(panel, "x") - exact.x(5.0)) < 1e-5,
             qPrintable(panel->watchedValue("x")));
    QVERIFY2(std::abs(watched(panel, "mass.p") - exact.p(5.0)) < 1e-5,
             qPrintable(panel->watchedValue("mass.p")));

    // The time cursor: at a sample, and between two (linear between the exact values there).
    auto* cursor = panel->findChild<QLineEdit*>("watchTimeField");
    QVERIFY(cursor != nullptr);
    cursor->setText("2.5");
    Q_EMIT cursor->editingFinished();
    QCOMPARE(panel->cursorTime(), std::optional<double>(2.5));
    QVERIFY(std::abs(watched(panel, "x") - exact.x(2.5)) < 1e-5);
    cursor->setText("2.51");
    Q_EMIT cursor->editingFinished();
    const double between = exact.x(2.5) + (exact.x(2.55) - exact.x(2.5)) * (0.01 / 0.05);
    QVERIFY2(std::abs(watched(panel, "x") - between) < 1e-5, qPrintable(panel->watchedValue("x")));
    // Text that is no time is refused (the cursor stays); empty goes back to the last sample.
    cursor->setText("soon");
    Q_EMIT cursor->editingFinished();
    QCOMPARE(panel->cursorTime(), std::optional<double>(2.51));
    cursor->clear();
    Q_EMIT cursor->editingFinished();
    QVERIFY(!panel->cursorTime());

    // A new run with k = 9 updates the values when it finishes.
    std::vector<model::Parameter> parameters = window.currentSession()->document().parameters;
    for (auto& p : parameters)
      if (p.name == "k") p.value = 9.0;
    QVERIFY(window.applyParameters(parameters));
    QVERIFY(run(window, 4.0, 0.05));
    Exact stiffer;
    stiffer.k = 9.0;
    QVERIFY2(std::abs(watched(panel, "x") - stiffer.x(4.0)) < 1e-5,
             qPrintable(panel->watchedValue("x")));

    // The watch list belongs to the document: another has none; back, it is there again.
    window.newDocument();
    QVERIFY(panel->watched().isEmpty());
    window.findChild<QTabWidget*>()->setCurrentWidget(model);
    QCOMPARE(panel->watched(), (QStringList{"x", "mass.p"}));
    QVERIFY(std::abs(watched(panel, "mass.p") - stiffer.p(4.0)) < 1e-5);

    // The button again stops watching.
    QVERIFY(panel->selectVariable("x"));
    QTest::mouseClick(watchButton, Qt::LeftButton);
    QCOMPARE(panel->watched(), QStringList{"mass.p"});
    QVERIFY(panel->watchedValue("x").isEmpty());
  }

  // A definition's tab lists the definition's own variables when it builds alone (a source
  // and a mass); one with a power port does not, and the dock says why.
  void definitionTabsListTheirOwnVariables() {
    test::QuietWindow w;
    const QString file = w.dir.filePath("definitions.bgm");
    QFile out(file);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(
        "{\"format\": \"ergon-bgm\", \"version\": 1, \"name\": \"definitions\", \"elements\": ["
        " {\"id\": \"f\", \"kind\": \"Se\", \"e\": 1.0, \"position\": [-100, 0]},"
        " {\"id\": \"cell\", \"kind\": \"component\", \"ref\": \"#Spring\", \"position\": [0, 0]},"
        " {\"id\": \"alone\", \"kind\": \"component\", \"ref\": \"#Pushed\", \"position\": [0, "
        "100]}],"
        " \"bonds\": [{\"from\": \"f\", \"to\": \"cell.p\"}],"
        " \"definitions\": {"
        " \"Spring\": {\"name\": \"Spring\", \"elements\": ["
        " {\"id\": \"p\", \"kind\": \"port\", \"position\": [-100, 0]},"
        " {\"id\": \"spring\", \"kind\": \"C\", \"C\": 1.0, \"position\": [0, 0]}],"
        " \"bonds\": [{\"from\": \"p\", \"to\": \"spring\"}]},"
        " \"Pushed\": {\"name\": \"Pushed\", \"elements\": ["
        " {\"id\": \"push\", \"kind\": \"Se\", \"e\": 1.0, \"position\": [-100, 0]},"
        " {\"id\": \"mass\", \"kind\": \"I\", \"I\": 2.0, \"position\": [0, 0]}],"
        " \"bonds\": [{\"from\": \"push\", \"to\": \"mass\"}]}}}");
    out.close();
    QVERIFY(w.open(file));
    MainWindow& window = w.window;
    DiagramView* top = window.currentView();
    VariablesPanel* panel = window.variables();
    edit::Session& session = *window.currentSession();

    // The definition that builds alone: its variables by their names inside it.
    QVERIFY(window.showComponent(session, {"Pushed"}) != nullptr);
    QTRY_VERIFY2(panel->summary().startsWith("#Pushed (on its own)"), qPrintable(panel->summary()));
    QVERIFY(panel->findVariable("mass.p") != nullptr);
    QVERIFY(panel->findVariable("alone.mass.p") == nullptr);

    // The one with a port: the message, no variables.
    QVERIFY(window.showComponent(session, {"Spring"}) != nullptr);
    QTRY_VERIFY2(panel->summary().contains("does not build on its own"),
                 qPrintable(panel->summary()));
    QVERIFY(panel->summary().contains("#Spring"));
    QVERIFY(panel->findVariable("spring.q") == nullptr);

    // The top tab: the document's build, every instance's variables by hierarchical name.
    window.findChild<QTabWidget*>()->setCurrentWidget(top);
    QVERIFY(build(window));
    QVERIFY(panel->findVariable("alone.mass.p") != nullptr);
    QVERIFY(panel->findVariable("cell.spring.q") != nullptr);
  }
};

QTEST_MAIN(WindowWatchTest)
#include "window_watch_test.moc"
