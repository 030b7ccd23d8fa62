#pragma once
// Shared by the main-window tests: windows that ask nothing (decisions injected, autosave
// into a temporary directory), and the mass-spring-damper built through the window.

#include <cmath>

#include <QCoreApplication>
#include <QLineEdit>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "ergon/edit/commands.h"
#include "ergon/model/bgm_file.h"
#include "window/library_panel.h"
#include "window/main_window.h"
#include "window/properties_panel.h"

namespace ergon::editor::test {

/// Settings kept out of the user's files (QSettings and AppDataLocation in test mode).
inline void useTestSettings() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName("ErgonTests");
  QCoreApplication::setApplicationName("ergon-editor-window-test");
}

/// Options of a window that asks nothing: autosave off, errors not in boxes, discard on
/// close, recovery files in `recoveryDir`.
inline WindowOptions quietOptions(const QString& recoveryDir) {
  WindowOptions options;
  options.recoveryDirectory = recoveryDir;
  options.autosaveSeconds = 0;
  options.errorDialogs = false;
  options.askSave = [](const QString&) { return SaveChoice::Discard; };
  options.acceptRecovery = [](const RecoveryEntry&) { return false; };
  return options;
}

/// A window that asks nothing, its recovery files in a temporary directory of its own, shown
/// and exposed (most window tests start with one).
struct QuietWindow {
  QTemporaryDir dir;
  MainWindow window{quietOptions(dir.filePath("recovery"))};
  QuietWindow() {
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) qWarning("the window was not exposed");
  }
  /// Opens `file` (a failure fails the test with the loader's message).
  bool open(const QString& file) {
    if (window.openFile(file)) return true;
    qWarning("%s", qPrintable(window.lastError()));
    return false;
  }
};

/// The library's element of a kind ("Se", "1", ...), as dragged from the library dock.
inline model::Element libraryElement(MainWindow& window, const QString& kind) {
  QTreeWidgetItem* item = window.library()->findItem(kind);
  if (!item) throw std::runtime_error("no library item " + kind.toStdString());
  return *window.library()->elementOf(item);
}

/// Sets a property of an element through the properties dock: select it on the canvas,
/// type into its field, finish the edit (one command).
inline bool setPropertyInDock(MainWindow& window, const std::string& id, const QString& key,
                              const QString& text) {
  DiagramView* view = window.currentView();
  view->selectElement(QString::fromStdString(id));
  if (window.properties()->elementId() != id) return false;
  QLineEdit* field = window.properties()->field(key);
  if (!field) return false;
  field->setText(text);
  Q_EMIT field->editingFinished();
  return true;
}

/// Builds models/examples/mass-spring-damper.bgm in the current tab: elements from the
/// library placed on the canvas, bonds by commands, parameters through the window, ids,
/// labels and properties through the properties dock, outputs and run settings by commands.
inline void buildMassSpringDamper(MainWindow& window) {
  DiagramView* view = window.currentView();
  edit::Session& session = view->session();
  const edit::ComponentPath path = view->component();

  // Name, description and parameters (one command each).
  session.execute(edit::setNameAndDescription(
      path, "mass-spring-damper",
      "A mass on a spring and a damper, pushed by a force step F0 from t = t0."));
  window.applyParameters({{"m", 1.0, "kg", "mass"},
                          {"k", 4.0, "N/m", "spring stiffness"},
                          {"b", 0.4, "N*s/m", "damping coefficient"},
                          {"F0", 2.0, "N", "force after the step"},
                          {"t0", 0.0, "s", "time of the step"}});

  // Elements, placed as a drop from the library places them.
  const std::string force = view->placeElement(libraryElement(window, "Se"), QPointF(0, 100));
  const std::string junction = view->placeElement(libraryElement(window, "1"), QPointF(120, 100));
  const std::string mass = view->placeElement(libraryElement(window, "I"), QPointF(120, 0));
  const std::string spring = view->placeElement(libraryElement(window, "C"), QPointF(240, 100));
  const std::string damper = view->placeElement(libraryElement(window, "R"), QPointF(120, 200));

  // Bonds: the force into the junction, the junction out to the storages and the damper.
  auto bond = [&](const std::string& from, const std::string& to) {
    model::Bond b;
    b.from.element = from;
    b.to.element = to;
    session.execute(edit::addBond(path, b));
  };
  bond(force, junction);
  bond(junction, mass);
  bond(junction, spring);
  bond(junction, damper);

  // Properties, label and ids through the dock.
  auto set = [&](const std::string& id, const QString& key, const QString& text) {
    if (!setPropertyInDock(window, id, key, text))
      throw std::runtime_error("the properties dock did not take " + key.toStdString());
  };
  set(force, "e", "if(t >= t0, F0, 0)");
  set(force, "label", "Se: F");
  set(mass, "I", "m");
  set(spring, "C", "1/k");
  set(damper, "R", "b");
  set(force, "id", "force");
  set(junction, "id", "v");
  set(mass, "id", "mass");
  set(spring, "id", "spring");
  set(damper, "id", "damper");

  // Outputs and run settings.
  session.execute(edit::setOutputs(path, {{"x", "spring.q", "m"},
                                          {"velocity", "mass.f", "m/s"},
                                          {"energy", "mass.p^2/(2*m) + spring.q^2*k/2", "J"}}));
  model::RunSettings run;
  run.tEnd = 20.0;
  run.step = 0.01;
  run.rtol = 1e-8;
  run.atol = 1e-10;
  run.present = true;
  session.execute(edit::setRunSettings(path, run));
}

/// The example file the editor's construction reproduces.
inline QString massSpringDamperExample() {
  return QString(ERGON_MODELS_DIR) + "/examples/mass-spring-damper.bgm";
}

/// The oracle of the window tests' runs: the step response of m x'' + b x' + k x = F0 from rest
/// at t = 0, underdamped (b^2 < 4 m k), by default the example's (m = 1 kg, k = 4 N/m,
/// b = 0.4 N s/m, F0 = 2 N). With a = b/(2m) and wd = sqrt(k/m - a^2):
/// x(t) = F0/k (1 - e^(-a t) (cos wd t + a/wd sin wd t)) [m], v(t) = F0/(m wd) e^(-a t) sin wd t
/// [m/s]; the spring's effort is k x [N].
struct StepResponse {
  double m = 1.0, k = 4.0, b = 0.4, f0 = 2.0;
  double position(double t) const {
    const double a = b / (2.0 * m), wd = std::sqrt(k / m - a * a);
    return f0 / k * (1.0 - std::exp(-a * t) * (std::cos(wd * t) + a / wd * std::sin(wd * t)));
  }
  double velocity(double t) const {
    const double a = b / (2.0 * m), wd = std::sqrt(k / m - a * a);
    return f0 / (m * wd) * std::exp(-a * t) * std::sin(wd * t);
  }
};

/// The output of document `c` named `name`, or null.
inline const model::Output* outputNamed(const model::Component& c, const std::string& name) {
  for (const auto& o : c.outputs)
    if (o.name == name) return &o;
  return nullptr;
}

/// The text of a file.
inline QByteArray fileText(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return f.readAll();
}

}  // namespace ergon::editor::test
