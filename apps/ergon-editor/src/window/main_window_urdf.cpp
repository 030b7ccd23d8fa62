// File > Import URDF…: a URDF robot imported through libs/urdf (as `ergon import-urdf` does,
// with its defaults: velocity drives held at 0, gravity -9.81 m/s^2 along z) into a directory,
// and the model it writes opened in a new tab (docs/urdf.md, docs/editor.md).

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>

#include "ergon/base/error.h"
#include "ergon/urdf/urdf_import.h"
#include "window/main_window.h"
#include "window/messages_panel.h"

namespace ergon::editor {

bool MainWindow::importUrdf(const QString& urdf, const QString& dir) {
  // The import is made and checked in memory before anything is written; its errors name the
  // URDF file and line ("robot.urdf:12: <joint name=\"j2\">: ...").
  urdf::ImportOutput output;
  std::vector<std::string> notes;
  try {
    output = urdf::importUrdf(urdf.toStdString(), {}, urdf::ImportSettings{});
    notes = urdf::writeImport(output, dir.toStdString());
  } catch (const std::exception& e) {
    showError(tr("Import URDF: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  for (const auto& w : output.warnings)
    messages_->addMessage(QString::fromStdString(w), MessagesPanel::Severity::Warning);
  for (const auto& n : notes)
    messages_->addMessage(QString::fromStdString(n));
  const QString model = QDir(dir).filePath(QString::fromStdString(output.modelFile));
  messages_->addMessage(tr("Imported %1 into %2").arg(urdf, model));
  return openFile(model);
}

void MainWindow::importUrdfWithDialog() {
  // The URDF, then the directory the model, its visual script and meshes go to.
  const QString urdf = QFileDialog::getOpenFileName(this, tr("Import URDF"), {},
                                                    tr("URDF robots (*.urdf);;All files (*)"));
  if (urdf.isEmpty()) return;
  const QString dir = QFileDialog::getExistingDirectory(
      this, tr("Import URDF: the directory for the model"), QFileInfo(urdf).absolutePath());
  if (!dir.isEmpty()) importUrdf(urdf, dir);
}

}  // namespace ergon::editor
