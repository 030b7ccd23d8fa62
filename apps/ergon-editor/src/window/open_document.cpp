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

const OpenDocument& OpenDocument::layoutOwner() const {
  // Up the chain of insides (an inside shown from an inside) to an editable document.
  const OpenDocument* d = this;
  while (d->insideOf != nullptr)
    d = d->insideOf;
  return *d;
}

bool OpenDocument::orthogonal() const {
  const OpenDocument& owner = layoutOwner();
  return owner.session && owner.session->document().layout.routing == model::Routing::Orthogonal;
}

}  // namespace ergon::editor
