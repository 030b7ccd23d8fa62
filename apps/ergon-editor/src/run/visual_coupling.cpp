#include "run/visual_coupling.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QGuiApplication>

namespace ergon::editor {

sim::VisualLaunch editorVisualLaunch() {
  sim::VisualLaunch launch;
  // The program: beside the editor, else the one this build made, else a PATH search.
  launch.program = sim::visualProgramBeside(QCoreApplication::applicationFilePath().toStdString());
  const QFileInfo built(QStringLiteral(ERGON_BUILD_BIN_DIR "/ergon-visual"));
  if (launch.program == "ergon-visual" && built.isExecutable())
    launch.program = built.absoluteFilePath().toStdString();

  // Offscreen with an offscreen (or no) GUI: no window would be seen.
  const auto* gui = qobject_cast<QGuiApplication*>(QCoreApplication::instance());
  launch.offscreen = !gui || QGuiApplication::platformName() == QLatin1String("offscreen");
  return launch;
}

sim::VisualLaunch runVisualLaunch(const sim::VisualLaunch& base, const RunParameters& params) {
  sim::VisualLaunch launch = base;
  if (!params.visualizer.trimmed().isEmpty())
    launch.program = params.visualizer.trimmed().toStdString();
  sim::addPowerViewArguments(params.power, launch);
  return launch;
}

QStringList visualInputsOf(const model::Component& document) {
  QStringList names;
  for (const model::Element& e : document.elements) {
    if (e.kind != model::ElementKind::Ipc || !e.has("script")) continue;
    for (const std::string& input : e.inputs)
      if (!names.contains(QString::fromStdString(input))) names << QString::fromStdString(input);
  }
  return names;
}

}  // namespace ergon::editor
