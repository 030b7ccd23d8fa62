#include "window/open_document.h"

#include <QFileInfo>

namespace ergon::editor {

QString OpenDocument::displayName() const {
  // An instance's inside is named after the instance ("robot.bgm › link2"), not its file.
  if (session && session->readOnly() && !untitledName.isEmpty()) return untitledName;
  if (session && !session->file().empty())
    return QFileInfo(QString::fromStdString(session->file())).fileName();
  return untitledName.isEmpty() ? QStringLiteral("untitled") : untitledName;
}

}  // namespace ergon::editor
