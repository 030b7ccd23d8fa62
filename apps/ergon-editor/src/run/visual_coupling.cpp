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

}  // namespace ergon::editor
