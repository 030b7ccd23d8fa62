// The new user's loop of issue 14 in one test, through the window (offscreen): from an empty
// document, place Se, I, C, R and a 1-junction from the library, bond them, set the
// parameters and the elements' laws, make an output in the variables dock and plot it, run,
// check the plot's curve against the closed form of the mass-spring-damper, change the
// stiffness, run again and check the new curve, save, close, reopen, check that the outputs,
// the plot and the parameters came back, and run once more.

#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>
#include <cmath>

#include "window/plot_area.h"
#include "window/variables_panel.h"
#include "window_test_support.h"

using namespace ergon;
using namespace ergon::editor;

namespace {

constexpr double kMass = 1.0, kDamping = 0.4, kForce = 2.0;  // [kg], [N s/m], [N]
// The runs' tolerances and the largest difference from the closed form they are held to
// [m]: IDA's global error stays within a few hundred times the local tolerance here.
constexpr double kRtol = 1e-8, kAtol = 1e-10, kPositionTolerance = 1e-6;

// The largest |x - closed form| of the curve `points` for stiffness `k` [m].
double largestError(const std::vector<std::pair<double, double>>& points, double k) {
  double worst = 0.0;
  for (const auto& [t, x] : points)
    worst =
        std::max(worst, std::abs(x - test::StepResponse{kMass, k, kDamping, kForce}.position(t)));
  return worst;
}

std::vector<model::Parameter> parameters(double k) {
  return {{"m", kMass, "kg", "mass"},
          {"k", k, "N/m", "spring stiffness"},
          {"b", kDamping, "N*s/m", "damping coefficient"},
          {"F0", kForce, "N", "force after the step"}};
}

// Runs the current document with the loop's settings and waits for the end.
bool runAndWait(MainWindow& window) {
  RunParameters params = defaultRunParameters(window.currentSession()->document());
  params.tEnd = 10.0;
  params.step = 0.05;
  params.rtol = kRtol;
  params.atol = kAtol;
  QSignalSpy finished(&window, &MainWindow::runFinished);
  return window.startRun(params) && finished.wait(60000);
}

}  // namespace

class WindowNewUserLoopTest : public QObject {
  Q_OBJECT
 private Q_SLOTS:
  void initTestCase() { editor::test::useTestSettings(); }

  void modelChooseRunLookChangeRunSaveReopenRun() {
    auto w = std::make_unique<editor::test::QuietWindow>();
    MainWindow& window = w->window;
    window.newDocument();
    DiagramView* view = window.currentView();
    QVERIFY(view);
    edit::Session& session = view->session();
    QVERIFY(session.document().elements.empty());

    // Model: the parameters, five elements from the library, four bonds, the laws and ids
    // typed into the properties dock.
    QVERIFY(window.applyParameters(parameters(4.0)));
    using editor::test::libraryElement;
    const std::string force = view->placeElement(libraryElement(window, "Se"), QPointF(0, 100));
    const std::string v = view->placeElement(libraryElement(window, "1"), QPointF(120, 100));
    const std::string mass = view->placeElement(libraryElement(window, "I"), QPointF(120, 0));
    const std::string spring = view->placeElement(libraryElement(window, "C"), QPointF(240, 100));
    const std::string damper = view->placeElement(libraryElement(window, "R"), QPointF(120, 200));
    for (const std::string& to : {mass, spring, damper}) {
      model::Bond b;
      b.from.element = v;
      b.to.element = to;
      session.execute(edit::addBond(view->component(), b));
    }
    model::Bond in;
    in.from.element = force;
    in.to.element = v;
    session.execute(edit::addBond(view->component(), in));
    const std::pair<std::string, std::pair<QString, QString>> laws[] = {
        {force, {"e", "F0"}}, {mass, {"I", "m"}}, {spring, {"C", "1/k"}}, {damper, {"R", "b"}}};
    for (const auto& [id, law] : laws)
      QVERIFY(editor::test::setPropertyInDock(window, id, law.first, law.second));
    QVERIFY(editor::test::setPropertyInDock(window, spring, "id", "spring"));
    QCOMPARE(session.document().elements.size(), size_t(5));
    QCOMPARE(session.document().bonds.size(), size_t(4));

    // Choose what to see: build, make the spring's displacement an output in the variables
    // dock, build again (Refresh) and plot the output from the dock.
    VariablesPanel* variables = window.variables();
    QSignalSpy built(&window, &MainWindow::buildFinished);
    QVERIFY(window.buildModel());
    QVERIFY(built.wait(60000));
    QVERIFY(built.takeFirst().first().toBool());
    QVERIFY(variables->selectVariable("spring.q"));
    QTest::mouseClick(variables->findChild<QPushButton*>("makeOutputButton"), Qt::LeftButton);
    QCOMPARE(session.document().outputs.size(), size_t(1));
    QCOMPARE(session.document().outputs[0].name, std::string("spring_q"));
    QCOMPARE(session.document().outputs[0].expr, std::string("spring.q"));
    QTest::mouseClick(variables->findChild<QPushButton*>("refreshVariablesButton"), Qt::LeftButton);
    QVERIFY(built.wait(60000));
    QVERIFY(variables->selectVariable("spring_q"));
    QCOMPARE(variables->selectedColumn(), QString("spring_q"));
    QTest::mouseClick(variables->findChild<QPushButton*>("plotVariableButton"), Qt::LeftButton);
    PlotWidget* plot = window.plotArea()->currentPlot();
    QVERIFY(plot);
    const QString plotName = QString::fromStdString(plot->spec().name);
    QCOMPARE(plot->spec().series.size(), size_t(1));
    QCOMPARE(plot->spec().series[0].y, std::string("spring_q"));

    // Run, look: the curve is the closed form's.
    QVERIFY(runAndWait(window));
    QCOMPARE(plot->graphCount(), 1);
    QCOMPARE(plot->graphData(0).size(), size_t(201));
    QVERIFY2(largestError(plot->graphData(0), 4.0) < kPositionTolerance,
             qPrintable(QString::number(largestError(plot->graphData(0), 4.0))));

    // Change the stiffness, run again: a second curve, the closed form's for k = 9 (and not
    // the first's: the final values differ by far more than the tolerance).
    QVERIFY(window.applyParameters(parameters(9.0)));
    QVERIFY(runAndWait(window));
    QCOMPARE(plot->graphCount(), 2);
    QVERIFY2(largestError(plot->graphData(1), 9.0) < kPositionTolerance,
             qPrintable(QString::number(largestError(plot->graphData(1), 9.0))));
    QVERIFY(largestError(plot->graphData(1), 4.0) > 100 * kPositionTolerance);

    // Save, close the window, reopen the file in a new one.
    QTemporaryDir dir;
    const QString file = dir.filePath("msd.bgm");
    QVERIFY(window.saveAs(file));
    w.reset();
    w = std::make_unique<editor::test::QuietWindow>();
    QVERIFY(w->open(file));
    MainWindow& again = w->window;
    const model::Component& reopened = again.currentSession()->document();

    // The output, the plot and the parameters came back.
    QCOMPARE(reopened.outputs.size(), size_t(1));
    QCOMPARE(reopened.outputs[0].name, std::string("spring_q"));
    QCOMPARE(reopened.outputs[0].expr, std::string("spring.q"));
    const model::Parameter* k = reopened.findParameter("k");
    QVERIFY(k);
    QCOMPARE(k->value.get<double>(), 9.0);
    QCOMPARE(QString::fromStdString(k->unit), QString("N/m"));
    QCOMPARE(reopened.parameters.size(), size_t(4));
    PlotWidget* back = again.plotArea()->plot(plotName);
    QVERIFY(back);
    QCOMPARE(back->spec().series.size(), size_t(1));
    QCOMPARE(back->spec().series[0].y, std::string("spring_q"));
    QVERIFY(back->message().contains("No run yet"));

    // Run again: the same closed form for k = 9.
    QVERIFY(runAndWait(again));
    QCOMPARE(back->graphCount(), 1);
    QCOMPARE(back->graphData(0).size(), size_t(201));
    QVERIFY2(largestError(back->graphData(0), 9.0) < kPositionTolerance,
             qPrintable(QString::number(largestError(back->graphData(0), 9.0))));
  }
};

QTEST_MAIN(WindowNewUserLoopTest)
#include "window_new_user_loop_test.moc"
