// RunController: a real model run on the worker thread against its closed-form solution
// (and plotted), run names, refusal while busy, prompt cancel keeping the rows, build
// errors naming the file, and the private copy of the document.

#include "run/run_controller.h"
#include "ergon/base/display.h"
#include "ergon/model/bgm_file.h"
#include "model_run.h"
#include "plot/plot_widget.h"
#include "run/document_copy.h"
#include "run/visual_coupling.h"
#include "signal_checks.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <QElapsedTimer>
#include <QFileInfo>
#include <QSignalSpy>
#include <QtTest>

namespace ergon::editor {

namespace {

using Result = std::shared_ptr<const sim::SimulationResult>;

// A run of a model of models/ by a controller of its own, its signals recorded; `params`
// start from the model's run settings.
struct ModelRun {
  std::string file;
  model::Component document;
  RunController controller;
  QSignalSpy finished{&controller, &RunController::finished};
  QSignalSpy messages{&controller, &RunController::message};
  RunParameters params;
  explicit ModelRun(const char* model)
      : file(test::modelPath(model)),
        document(model::loadComponentFile(file)),
        params(defaultRunParameters(document)) {}
  bool start() { return controller.start(document, QString::fromStdString(file), params); }
};

// Why a coupled run cannot be tested here (null when it can).
const char* visualizerMissing(const sim::VisualLaunch& launch) {
  if (!QFileInfo(QString::fromStdString(launch.program)).isExecutable())
    return "ergon-visual is not built";
  if (!ergon::displayAvailable() && QStandardPaths::findExecutable("xvfb-run").isEmpty())
    return "no display and no xvfb-run";
  return nullptr;
}

// Longest wait for a run's end in these tests [ms] (a limit, not a timing measurement).
constexpr int kRunTimeoutMs = 60000;

// A parameter's numeric value as the model file gives it.
double parameter(const model::Component& document, const std::string& name) {
  const model::Parameter* p = document.findParameter(name);
  return p && p->value.is_number() ? p->value.get<double>() : std::nan("");
}

// One column of a result table by name (empty when missing).
std::vector<double> column(const sim::ResultTable& table, const std::string& name) {
  std::vector<double> values;
  const auto it = std::find(table.columns.begin(), table.columns.end(), name);
  if (it == table.columns.end()) return values;
  const auto c = static_cast<size_t>(it - table.columns.begin());
  for (const auto& row : table.rows)
    values.push_back(row[c]);
  return values;
}

// A finished run as the plots take it: its table, kept alive by the result.
NamedRun namedRun(const QString& name, const Result& result) {
  return {name, std::shared_ptr<const sim::ResultTable>(result, &result->table)};
}

// Whether any of the strings contains `part`.
bool anyContains(const QStringList& lines, const QString& part) {
  for (const QString& line : lines)
    if (line.contains(part)) return true;
  return false;
}

// Every text a QSignalSpy of a QString signal recorded.
QStringList texts(const QSignalSpy& spy) {
  QStringList out;
  for (const auto& args : spy)
    out << args.at(0).toString();
  return out;
}

}  // namespace

class RunControllerTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  // The mass-spring-damper through the controller: counts, a clean run, the plotted
  // series equal to the table, and x(t), v(t) against the closed-form step response.
  void massSpringDamperMatchesClosedForm() {
    const std::string file = test::modelPath("examples/mass-spring-damper.bgm");
    const model::Component document = model::loadComponentFile(file);
    RunController controller;
    QSignalSpy built(&controller, &RunController::built);
    QSignalSpy finished(&controller, &RunController::finished);
    QSignalSpy failed(&controller, &RunController::failed);
    QSignalSpy messages(&controller, &RunController::message);
    const RunParameters params = defaultRunParameters(document);
    QCOMPARE(params.tEnd, 20.0);
    QCOMPARE(params.rtol, 1e-8);

    QString error;
    QCOMPARE(controller.nextRunName(), QStringLiteral("run 1"));
    QVERIFY2(controller.start(document, QString::fromStdString(file), params, &error),
             qPrintable(error));
    QVERIFY(controller.running());
    QVERIFY(finished.wait(kRunTimeoutMs));
    QVERIFY(!controller.running());
    QCOMPARE(failed.count(), 0);

    // Build report: 10 unknowns before reduction, 2 after, structural index 1.
    QCOMPARE(built.count(), 1);
    const QStringList lines = built.front().at(0).toStringList();
    QVERIFY2(anyContains(lines, "unknowns: 10 before reduction, 2 after"),
             qPrintable(lines.join('\n')));
    QVERIFY(anyContains(lines, "structural index: 1"));
    QVERIFY(anyContains(lines, "build time:"));

    // A clean run to t_end, no warnings.
    const Result result = finished.front().at(0).value<Result>();
    QCOMPARE(finished.front().at(1).toString(), QStringLiteral("run 1"));
    QVERIFY(result);
    QCOMPARE(result->run.status, solver::RunStatus::Finished);
    QVERIFY(result->run.warnings.empty());
    QCOMPARE(result->table.rows.size(), size_t{2001});
    QVERIFY(std::abs(result->table.rows.back()[0] - params.tEnd) < 1e-9);
    QVERIFY(anyContains(texts(messages), "run 1 finished"));

    // Plotted: the graphs hold exactly the table's t, x and velocity columns.
    PlotWidget plot;
    model::PlotSpec spec;
    spec.name = "msd";
    spec.series = {{"x", "t", ""}, {"velocity", "t", ""}};
    plot.setSpec(spec);
    plot.addRun(namedRun(finished.front().at(1).toString(), result));
    QCOMPARE(plot.graphCount(), 2);
    const auto t = column(result->table, "t");
    const auto x = column(result->table, "x");
    const auto v = column(result->table, "velocity");
    std::vector<double> plottedT, plottedX, plottedV;
    for (const auto& [pt, px] : plot.graphData(0)) {
      plottedT.push_back(pt);
      plottedX.push_back(px);
    }
    for (const auto& point : plot.graphData(1))
      plottedV.push_back(point.second);
    QVERIFY(plottedT == t);
    QVERIFY(plottedX == x);
    QVERIFY(plottedV == v);

    // Closed form of the under-damped step response, with the file's parameters.
    const double m = parameter(document, "m"), k = parameter(document, "k");
    const double b = parameter(document, "b"), f0 = parameter(document, "F0");
    QCOMPARE(parameter(document, "t0"), 0.0);
    const double w0 = std::sqrt(k / m), zeta = b / (2.0 * std::sqrt(k * m));
    const double wd = w0 * std::sqrt(1.0 - zeta * zeta);
    auto xExact = [&](double s) {
      return f0 / k *
             (1.0 - std::exp(-zeta * w0 * s) *
                        (std::cos(wd * s) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * s)));
    };
    auto vExact = [&](double s) {
      return f0 / k * w0 / std::sqrt(1 - zeta * zeta) * std::exp(-zeta * w0 * s) * std::sin(wd * s);
    };
    // Bound as in tests/examples/mass_spring_damper_test.cpp: 100 (rtol scale + atol).
    const double errX = test::maxAbsError(plottedT, plottedX, xExact);
    const double errV = test::maxAbsError(plottedT, plottedV, vExact);
    const double boundX = 100.0 * (params.rtol * test::maxAbs(x) + params.atol);
    const double boundV = 100.0 * (params.rtol * test::maxAbs(v) + params.atol);
    qInfo("[measured] x max abs error %.3g m (bound %.3g), v %.3g m/s (bound %.3g)", errX, boundX,
          errV, boundV);
    QVERIFY(errX < boundX);
    QVERIFY(errV < boundV);
  }

  // Runs are named in order; a second start while one runs is refused; two runs overlaid
  // give twice the graphs.
  void namesBusyAndOverlay() {
    const std::string file = test::modelPath("examples/mass-spring-damper.bgm");
    const model::Component document = model::loadComponentFile(file);
    RunController controller;
    QSignalSpy finished(&controller, &RunController::finished);
    RunParameters params = defaultRunParameters(document);

    QVERIFY(controller.start(document, QString::fromStdString(file), params));
    QString error;
    QVERIFY(!controller.start(document, QString::fromStdString(file), params, &error));
    QVERIFY(error.contains("already"));
    QVERIFY(finished.wait(kRunTimeoutMs));

    params.rtol = 1e-6;
    params.tEnd = 10.0;
    QVERIFY(controller.start(document, QString::fromStdString(file), params));
    QVERIFY(finished.wait(kRunTimeoutMs));
    QCOMPARE(finished.count(), 2);
    QCOMPARE(finished.at(0).at(1).toString(), QStringLiteral("run 1"));
    QCOMPARE(finished.at(1).at(1).toString(), QStringLiteral("run 2"));
    const Result second = finished.at(1).at(0).value<Result>();
    QCOMPARE(second->table.rows.size(), size_t{1001});

    PlotWidget plot;
    model::PlotSpec spec;
    spec.series = {{"x", "t", ""}, {"energy", "t", ""}};
    plot.setSpec(spec);
    plot.addRun(namedRun("run 1", finished.at(0).at(0).value<Result>()));
    QCOMPARE(plot.graphCount(), 2);
    plot.addRun(namedRun("run 2", second));
    QCOMPARE(plot.graphCount(), 4);
  }

  // Invalid parameters are refused before any thread starts.
  void invalidParametersRefused() {
    RunController controller;
    RunParameters params;
    params.step = 0.0;
    QString error;
    QVERIFY(!controller.start(model::Component{}, "none.bgm", params, &error));
    QVERIFY(error.contains("step"));
    QVERIFY(!controller.running());
  }

  // The robot over a very long time: Cancel ends it promptly, Cancelled, with its rows.
  void cancelLongRun() {
    const std::string file = test::modelPath("robot-rrp/robot.bgm");
    const model::Component document = model::loadComponentFile(file);
    RunController controller;
    QSignalSpy progress(&controller, &RunController::progress);
    QSignalSpy finished(&controller, &RunController::finished);
    QSignalSpy messages(&controller, &RunController::message);
    RunParameters params = defaultRunParameters(document);
    params.tEnd = 1e5;  // [s]: hours of computing at the model's step
    QVERIFY(controller.start(document, QString::fromStdString(file), params));

    // Once it integrates, cancel; the run must end within a few seconds.
    QVERIFY(progress.wait(kRunTimeoutMs));
    QCOMPARE(progress.front().at(1).toDouble(), 1e5);
    controller.cancel();
    QVERIFY(finished.wait(5000));
    const Result result = finished.front().at(0).value<Result>();
    QCOMPARE(result->run.status, solver::RunStatus::Cancelled);
    QVERIFY(!result->table.rows.empty());
    QVERIFY(result->table.rows.back()[0] < params.tEnd);
    QVERIFY2(anyContains(texts(messages), "run 1 cancelled at t = "),
             qPrintable(texts(messages).join('\n')));
    QCOMPARE(result->table.columns.size(), result->table.rows.back().size());
    QVERIFY(!controller.running());
  }

  // An undefined name in an element's property: failed(), naming the file and element;
  // no finished().
  void buildErrorNamesTheFile() {
    model::Component document =
        model::loadComponentFile(test::modelPath("examples/mass-spring-damper.bgm"));
    document.findElement("spring")->properties["C"] = "1/stiffnesss";
    const QString file = QStringLiteral("/tmp/broken-spring.bgm");
    RunController controller;
    QSignalSpy failed(&controller, &RunController::failed);
    QSignalSpy finished(&controller, &RunController::finished);
    QVERIFY(controller.start(document, file, RunParameters{}));
    QVERIFY(failed.wait(kRunTimeoutMs));
    const QString text = failed.front().at(0).toString();
    qInfo("failed: %s", qPrintable(text));
    QVERIFY2(text.contains("broken-spring.bgm"), qPrintable(text));
    QVERIFY2(text.contains("spring"), qPrintable(text));
    QVERIFY(!controller.running());
    QCOMPARE(finished.count(), 0);
  }

  // wait() blocks until the worker is done; the end is still delivered afterwards.
  void waitBlocksUntilDone() {
    const std::string file = test::modelPath("examples/mass-spring-damper.bgm");
    const model::Component document = model::loadComponentFile(file);
    RunController controller;
    QSignalSpy finished(&controller, &RunController::finished);
    QVERIFY(
        controller.start(document, QString::fromStdString(file), defaultRunParameters(document)));
    controller.wait();
    QVERIFY(!controller.running());
    QTRY_COMPARE(finished.count(), 1);
  }

  // The worker's document shares no definition with the editor's.
  void deepCopySharesNothing() {
    model::Component document;
    auto inner = std::make_shared<model::Component>();
    inner->name = "Inner";
    inner->definitions["Deeper"] = std::make_shared<model::Component>();
    document.definitions["Inner"] = inner;
    const model::Component copy = deepCopy(document);
    QVERIFY(copy.definitions.at("Inner") != inner);
    QCOMPARE(copy.definitions.at("Inner")->name, std::string("Inner"));
    QVERIFY(copy.definitions.at("Inner")->definitions.at("Deeper") !=
            inner->definitions.at("Deeper"));
  }

  // Cancel right after start (during the build or at the first sample): Cancelled.
  void cancelAtOnce() {
    const std::string file = test::modelPath("robot-rrp/robot.bgm");
    const model::Component document = model::loadComponentFile(file);
    RunController controller;
    QSignalSpy finished(&controller, &RunController::finished);
    RunParameters params = defaultRunParameters(document);
    params.tEnd = 1e5;
    QVERIFY(controller.start(document, QString::fromStdString(file), params));
    controller.cancel();
    QVERIFY(finished.wait(kRunTimeoutMs));
    const Result result = finished.front().at(0).value<Result>();
    QCOMPARE(result->run.status, solver::RunStatus::Cancelled);
    QVERIFY(result->table.rows.size() <= 1);
    QCOMPARE(result->table.columns.front(), std::string("t"));
  }

  // The 3D view asked for on a model without an IPC block: said, and the run goes on.
  void visualWithoutIpcBlock() {
    ModelRun r("examples/mass-spring-damper.bgm");
    r.params.visual = true;
    QVERIFY(r.start());
    QVERIFY(r.finished.wait(kRunTimeoutMs));
    QVERIFY(anyContains(texts(r.messages), "no ipc block"));
    QCOMPARE(r.finished.front().at(0).value<Result>()->run.status, solver::RunStatus::Finished);
  }

  // The robot coupled to ergon-visual: the visual model's tip (pxv, pyv, pzv, returned over
  // the pipes) matches the model's own tip (px, py, pz) at every sample; without the 3D view
  // those columns are left out.
  void robotCoupledToTheVisualizer() {
    const sim::VisualLaunch launch = editorVisualLaunch();
    if (const char* why = visualizerMissing(launch)) QSKIP(why);
    QVERIFY(launch.offscreen);  // the tests run on the offscreen platform

    ModelRun r("robot-rrp/robot.bgm");
    r.params.tEnd = 0.5;
    r.params.visual = true;
    QVERIFY(r.start());
    QVERIFY(r.finished.wait(kRunTimeoutMs));
    const Result coupled = r.finished.front().at(0).value<Result>();
    QVERIFY2(!anyContains(texts(r.messages), "without it"),
             qPrintable(texts(r.messages).join('\n')));
    QCOMPARE(coupled->run.status, solver::RunStatus::Finished);
    QCOMPARE(coupled->table.rows.size(), size_t{51});
    double worst = 0.0;
    for (const char* axis : {"x", "y", "z"}) {
      const auto model = column(coupled->table, std::string("p") + axis);
      const auto visual = column(coupled->table, std::string("p") + axis + "v");
      QCOMPARE(visual.size(), model.size());
      for (size_t i = 0; i < model.size(); ++i)
        worst = std::max(worst, std::abs(visual[i] - model[i]));
    }
    qInfo("[measured] |visual tip - model tip| max %.3g m", worst);
    QVERIFY(worst < 1e-6);

    // The same run without the 3D view: no visual columns.
    r.params.visual = false;
    QVERIFY(r.start());
    QVERIFY(r.finished.wait(kRunTimeoutMs));
    const Result alone = r.finished.at(1).at(0).value<Result>();
    QVERIFY(column(alone->table, "pxv").empty());
    QVERIFY(!column(alone->table, "px").empty());
  }

  // The run dialog's 3D view fields: the program started instead of ergon-visual (here
  // ergon-visual named explicitly), the exchanges paced at the speed: the rows, made as the
  // viewer's answers come, arrive in the window their model time apart within 10 % (from the
  // row at t >= 0.3 s to the row at t >= 1.8 s); a program that is not there is named in the
  // messages and the run goes on without it.
  void visualizerAndSpeed() {
    const sim::VisualLaunch launch = editorVisualLaunch();
    if (const char* why = visualizerMissing(launch)) QSKIP(why);
    ModelRun r("robot-rrp/robot.bgm");
    QCOMPARE(r.params.speed, 0.0);  // offscreen: as fast as possible by default
    r.params.tEnd = 2.0;
    r.params.visual = true;
    r.params.visualizer = QString::fromStdString(launch.program);
    r.params.speed = 1.0;
    // When each row came [s of wall time], with its model time [s].
    QElapsedTimer clock;
    std::shared_ptr<const sim::ResultTable> table;
    std::vector<std::pair<double, double>> arrivals;  // (model time, wall time) [s]
    QObject::connect(&r.controller, &RunController::started,
                     [&](std::shared_ptr<const sim::ResultTable> t, const QString&) { table = t; });
    QObject::connect(&r.controller, &RunController::rowsAdded, [&](std::size_t, const QString&) {
      if (table && !table->rows.empty())
        arrivals.emplace_back(table->rows.back()[0], clock.elapsed() / 1000.0);
    });
    clock.start();
    QVERIFY(r.start());
    QVERIFY(r.finished.wait(kRunTimeoutMs));
    QVERIFY2(anyContains(texts(r.messages), "paced at 1x real time"),
             qPrintable(texts(r.messages).join('\n')));
    QCOMPARE(r.finished.front().at(0).value<Result>()->run.status, solver::RunStatus::Finished);
    QVERIFY(!column(r.finished.front().at(0).value<Result>()->table, "pxv").empty());
    const auto firstFrom = [&](double t) {
      return *std::find_if(arrivals.begin(), arrivals.end(),
                           [&](const std::pair<double, double>& a) { return a.first >= t; });
    };
    QVERIFY(!arrivals.empty() && arrivals.back().first >= 1.8);
    const auto [t1, w1] = firstFrom(0.3);
    const auto [t2, w2] = firstFrom(1.8);
    qInfo("[measured] rows at t = %.3f s and %.3f s at 1x: %.3f s of wall time apart", t1, t2,
          w2 - w1);
    QVERIFY2(std::fabs((w2 - w1) - (t2 - t1)) <= 0.1 * (t2 - t1),
             qPrintable(QString::number(w2 - w1)));

    // A program that is not there: named, and the run goes on.
    r.messages.clear();
    r.params.visualizer = "/nonexistent/ergon-peer";
    QVERIFY(r.start());
    QVERIFY(r.finished.wait(kRunTimeoutMs));
    QVERIFY2(anyContains(texts(r.messages), "ergon-peer"),
             qPrintable(texts(r.messages).join('\n')));
    QCOMPARE(r.finished.at(1).at(0).value<Result>()->run.status, solver::RunStatus::Finished);
  }

  // Destroying a controller mid-run cancels and joins its worker.
  void destroyWhileRunning() {
    const std::string file = test::modelPath("robot-rrp/robot.bgm");
    const model::Component document = model::loadComponentFile(file);
    RunParameters params = defaultRunParameters(document);
    params.tEnd = 1e5;
    auto controller = std::make_unique<RunController>();
    QSignalSpy progress(controller.get(), &RunController::progress);
    QVERIFY(controller->start(document, QString::fromStdString(file), params));
    QVERIFY(progress.wait(kRunTimeoutMs));
    controller.reset();
  }
};

}  // namespace ergon::editor

QTEST_MAIN(ergon::editor::RunControllerTest)
#include "run_controller_test.moc"
