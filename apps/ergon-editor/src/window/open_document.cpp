#include "window/open_document.h"

#include <QFileInfo>

namespace ergon::editor {

QString OpenDocument::displayName() const {
  if (session && !session->file().empty())
    return QFileInfo(QString::fromStdString(session->file())).fileName();
  return untitledName.isEmpty() ? QStringLiteral("untitled") : untitledName;
}

}  // namespace ergon::editor
