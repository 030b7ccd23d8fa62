#include "window/replay_command.h"

#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QStringList>

#include "ergon/base/display.h"
#include "ergon/base/error.h"
#include "ergon/sim/visual_link.h"
#include "run/visual_coupling.h"

namespace ergon::editor {

QString visualScriptOf(const model::Component& document, const QString& file) {
  for (const auto& e : document.elements) {
    if (e.kind != model::ElementKind::Ipc || !e.has("script") || !e.properties.at("script").is_string())
      continue;
    const QString script = QString::fromStdString(e.properties.at("script").get<std::string>());
    return QDir::cleanPath(QFileInfo(file).absoluteDir().absoluteFilePath(script));
  }
  return {};
}

bool replayInVisualizer(const model::Component& document, const QString& file,
                        const sim::ResultTable& table, const QString& csvFile, QString* error) {
  auto fail = [error](const QString& text) {
    if (error) *error = text;
    return false;
  };
  const QString script = visualScriptOf(document, file);
  if (script.isEmpty()) return fail(QObject::tr("the model has no ipc block with a visual script"));
  if (!ergon::displayAvailable()) return fail(QObject::tr("replay in the 3D view needs a display"));
  if (table.rows.empty()) return fail(QObject::tr("the run has no samples to replay"));

  // The table as the CSV ergon-visual replays (joint columns by the script's joint names).
  try {
    sim::writeCsv(table, csvFile.toStdString());
  } catch (const Error& e) {
    return fail(QString::fromStdString(e.what()));
  }
  const sim::VisualLaunch launch = editorVisualLaunch();
  QStringList arguments{script, "--replay", csvFile};
  const std::string root = sim::visualMeshRoot(script.toStdString());
  if (!root.empty()) arguments << "--mesh-root" << QString::fromStdString(root);
  if (!QProcess::startDetached(QString::fromStdString(launch.program), arguments))
    return fail(QObject::tr("cannot start %1").arg(QString::fromStdString(launch.program)));
  return true;
}

}  // namespace ergon::editor
