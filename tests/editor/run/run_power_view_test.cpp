// The run dialog's power view: the efforts, rates and range chosen in the dialog (from the
// values the run sends to the 3D view, with its Add menus) become ergon-visual's --power,
// --power-rates and --power-range (docs/visual-script.md, "Power view in a coupled run"), as
// `ergon run --visual-power` passes them; wrong choices keep the dialog open. Then one
// coupled run of the editor's run part on a copy of the robot whose ipc block also sends
// the drives' efforts and rates: it finishes with the 3D view answering, and a power name the
// block does not send is refused by ergon-visual, named in the run's notes (so the arguments
// did reach it). The coupled run needs an X server (xvfb-run -a, as tests/visual).

#include <QAction>
#include <QCheckBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QToolButton>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "ergon/base/display.h"
#include "ergon/model/bgm_file.h"
#include "run/run_dialog.h"
#include "run/visual_coupling.h"

namespace ergon::editor {

namespace {

const QStringList kSent = {"theta1", "theta2", "d3", "tau1", "tau2", "F3", "w1", "w2", "v3"};

// Picks `name` from the Add menu of the dialog's button `button` (as a click on the entry).
bool pick(RunDialog& dialog, const char* button, const QString& name) {
  auto* add = dialog.findChild<QToolButton*>(QString::fromLatin1(button));
  if (!add || !add->menu()) return false;
  for (QAction* a : add->menu()->actions())
    if (a->text() == name) {
      a->trigger();
      return true;
    }
  return false;
}

QLineEdit* field(RunDialog& dialog, const char* name) {
  return dialog.findChild<QLineEdit*>(QString::fromLatin1(name));
}

// The robot with an ipc block that also sends each drive's effort and rate (as
// tests/visual/power_run_test.cpp makes it), written to `dir`; its script the repository's.
QString writeRobotWithEfforts(const QTemporaryDir& dir) {
  const std::string robot = std::string(ERGON_MODELS_DIR) + "/robot-rrp";
  model::Component doc = model::loadComponentFile(robot + "/robot.bgm");
  const char* drives[3] = {"drive1", "drive2", "drive3"};
  const char* efforts[3] = {"tau1", "tau2", "F3"};
  const char* rates[3] = {"w1", "w2", "v3"};
  for (model::Element& e : doc.elements) {
    if (e.id != "visual") continue;
    e.properties["script"] = robot + "/robot.visual";
    for (int j = 0; j < 3; ++j) {
      e.inputs.emplace_back(efforts[j]);
      doc.signals.push_back({{drives[j], "e"}, {"visual", efforts[j]}, {}});
    }
    for (int j = 0; j < 3; ++j) {
      e.inputs.emplace_back(rates[j]);
      doc.signals.push_back({{drives[j], "f"}, {"visual", rates[j]}, {}});
    }
  }
  const QString file = dir.filePath("robot-power.bgm");
  model::saveComponentFile(doc, file.toStdString());
  return file;
}

// Runs `document` with `params` through the editor's run part: the result (null when the
// run failed or did not end within 120 s) and every message it gave.
std::shared_ptr<const sim::SimulationResult> runAndWait(const model::Component& document,
                                                        const QString& file,
                                                        const RunParameters& params,
                                                        QStringList* messages) {
  RunController controller;
  QObject::connect(&controller, &RunController::message,
                   [messages](const QString& text) { messages->append(text); });
  std::shared_ptr<const sim::SimulationResult> result;
  QObject::connect(
      &controller, &RunController::finished,
      [&result](std::shared_ptr<const sim::SimulationResult> r, const QString&) { result = r; });
  QSignalSpy ended(&controller, &RunController::finished);
  QSignalSpy failed(&controller, &RunController::failed);
  QString error;
  if (!controller.start(document, file, params, &error)) {
    messages->append(error);
    return nullptr;
  }
  if (!ended.wait(120000)) return nullptr;
  for (const QList<QVariant>& f : failed)
    messages->append(f.first().toString());
  return result;
}

}  // namespace

class RunPowerViewTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  // Efforts and rates picked from the Add menus, the range typed: the launch gets exactly
  // ergon-visual's power arguments, after the program typed in the dialog.
  void dialogChoicesBecomeErgonVisualArguments() {
    RunParameters defaults;
    defaults.visual = true;
    RunDialog dialog(defaults);
    dialog.setPowerChoices(kSent);
    for (const char* e : {"tau1", "tau2", "F3"})
      QVERIFY(pick(dialog, "addPowerEffort", e));
    for (const char* r : {"w1", "w2", "v3"})
      QVERIFY(pick(dialog, "addPowerRate", r));
    QCOMPARE(field(dialog, "powerEfforts")->text(), QString("tau1,tau2,F3"));
    field(dialog, "powerRange")->setText("0.05");
    field(dialog, "visualizer")->setText("/opt/peer");
    dialog.accept();
    QCOMPARE(dialog.result(), int(QDialog::Accepted));
    const RunParameters p = dialog.parameters();

    sim::VisualLaunch base;
    base.program = "ergon-visual";
    base.arguments = {"--trail"};
    const sim::VisualLaunch launch = runVisualLaunch(base, p);
    QCOMPARE(launch.program, std::string("/opt/peer"));
    const std::vector<std::string> expected = {
        "--trail", "--power", "tau1,tau2,F3", "--power-rates", "w1,w2,v3", "--power-range", "0.05"};
    QCOMPARE(launch.arguments, expected);

    // Efforts alone: --power only; no power view: no argument, the program ergon-visual.
    RunDialog alone(defaults);
    alone.setPowerChoices(kSent);
    field(alone, "powerEfforts")->setText(" tau1 , tau2,F3 ");
    alone.accept();
    QCOMPARE(alone.result(), int(QDialog::Accepted));
    QCOMPARE(runVisualLaunch({}, alone.parameters()).arguments,
             (std::vector<std::string>{"--power", "tau1,tau2,F3"}));
    RunDialog off(defaults);
    off.accept();
    QVERIFY(runVisualLaunch({}, off.parameters()).arguments.empty());
    QCOMPARE(runVisualLaunch({}, off.parameters()).program, std::string("ergon-visual"));

    // Without the 3D view the power fields are off and pass nothing.
    RunParameters noVisual = defaults;
    noVisual.visual = false;
    noVisual.power = {"tau1,tau2,F3", "", ""};
    RunDialog without(noVisual);
    QVERIFY(!field(without, "powerEfforts")->isEnabled());
    without.accept();
    QVERIFY(without.parameters().power.efforts.empty());
  }

  // Each wrong choice keeps the dialog open and says what is wrong.
  void wrongChoicesAreRefused() {
    RunParameters defaults;
    defaults.visual = true;
    struct Case {
      QString efforts, rates, range, says;
    };
    const Case cases[] = {
        {"tau1,tau9", "", "", "\"tau9\" is not among the values the run sends"},
        {"tau1,tau2,F3", "w1,w2", "", "one rate per effort: 3 efforts, 2 rates"},
        {"", "w1", "", "rates and range go with its efforts"},
        {"tau1", "", "-2", "range must be a positive number of watts"},
        {"tau1", "", "many", "range must be a positive number of watts"},
    };
    for (const Case& c : cases) {
      RunDialog dialog(defaults);
      dialog.setPowerChoices(kSent);
      field(dialog, "powerEfforts")->setText(c.efforts);
      field(dialog, "powerRates")->setText(c.rates);
      field(dialog, "powerRange")->setText(c.range);
      dialog.accept();
      QVERIFY2(dialog.result() != QDialog::Accepted, qPrintable(c.efforts));
      QVERIFY2(dialog.errorText().contains(c.says), qPrintable(dialog.errorText()));
    }
  }

  // The choices are the inputs of the model's ipc block.
  void choicesAreTheIpcBlocksInputs() {
    QTemporaryDir dir;
    const QString file = writeRobotWithEfforts(dir);
    QCOMPARE(visualInputsOf(model::loadComponentFile(file.toStdString())), kSent);
    const model::Component msd = model::loadComponentFile(std::string(ERGON_MODELS_DIR) +
                                                          "/examples/mass-spring-damper.bgm");
    QVERIFY(visualInputsOf(msd).isEmpty());
  }

  // A coupled run with the power view finishes with ergon-visual answering; a name the
  // block does not send is refused by ergon-visual, which the run's notes name.
  void coupledRunWithThePowerView() {
    if (!displayAvailable()) QSKIP("no X display (run under xvfb-run -a)");
    QTemporaryDir dir;
    const QString file = writeRobotWithEfforts(dir);
    ::setenv("ERGON_LIBRARY_PATH", ERGON_MODELS_DIR "/library", 1);
    const model::Component document = model::loadComponentFile(file.toStdString());
    RunParameters params = defaultRunParameters(document);
    params.tEnd = 1.0;
    params.visual = true;
    params.speed = 0.0;  // as fast as possible
    params.power = {"tau1,tau2,F3", "w1,w2,v3", ""};
    QStringList messages;
    auto result = runAndWait(document, file, params, &messages);
    QVERIFY2(result, qPrintable(messages.join('\n')));
    QCOMPARE(result->run.status, solver::RunStatus::Finished);
    QVERIFY2(messages.filter("3D view: ").filter("started for 1 ipc block(s)").size() == 1,
             qPrintable(messages.join('\n')));
    for (const std::string& note : result->notes)
      QVERIFY2(note.find("tau") == std::string::npos && note.find("visual") == std::string::npos,
               note.c_str());
    // The visual tip came back: pxv follows the model's own tip px (to the tip of the
    // joints sent at that output time or the one before).
    const auto& columns = result->table.columns;
    const auto column = [&](const char* name) {
      return static_cast<size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
    };
    const size_t px = column("px"), pxv = column("pxv");
    QVERIFY(px < columns.size() && pxv < columns.size());
    QVERIFY(!result->table.rows.empty());
    const auto& rows = result->table.rows;
    const size_t last = rows.size() - 1;
    const double d = std::min(std::abs(rows[last][pxv] - rows[last][px]),
                              std::abs(rows[last][pxv] - rows[last - 1][px]));
    QVERIFY2(d < 1e-6, qPrintable(QString("pxv %1, px %2 / %3")
                                      .arg(rows[last][pxv])
                                      .arg(rows[last][px])
                                      .arg(rows[last - 1][px])));

    // A name the block does not send: ergon-visual refuses the handshake, naming it.
    params.power = {"tau1,tau2,tau9", "", ""};
    messages.clear();
    result = runAndWait(document, file, params, &messages);
    QVERIFY2(result, qPrintable(messages.join('\n')));
    bool named = false;
    for (const std::string& note : result->notes)
      named = named || note.find("tau9") != std::string::npos;
    for (const QString& m : messages)
      named = named || m.contains("tau9");
    QVERIFY2(named, qPrintable(messages.join('\n')));
  }
};

}  // namespace ergon::editor

QTEST_MAIN(ergon::editor::RunPowerViewTest)
#include "run_power_view_test.moc"
