#include "window/element_drop_filter.h"

#include <QDragEnterEvent>
#include <QDragMoveEvent>
#include <QDropEvent>
#include <QMimeData>

#include "ergon/edit/commands.h"
#include "canvas/diagram_view.h"
#include "window/element_mime.h"

namespace ergon::editor {

ElementDropFilter::ElementDropFilter(DiagramView* view) : QObject(view), view_(view) {
  view->setAcceptDrops(true);
  view->viewport()->setAcceptDrops(true);
  view->viewport()->installEventFilter(this);
}

bool ElementDropFilter::eventFilter(QObject* watched, QEvent* event) {
  // Only element drags are ours; everything else goes on to the view.
  const auto type = event->type();
  if (type != QEvent::DragEnter && type != QEvent::DragMove && type != QEvent::Drop)
    return QObject::eventFilter(watched, event);
  auto* drop = static_cast<QDropEvent*>(event);
  if (!drop->mimeData() || !drop->mimeData()->hasFormat(kElementMimeType))
    return QObject::eventFilter(watched, event);

  // Entering and moving: accept the copy.
  if (type != QEvent::Drop) {
    drop->setDropAction(Qt::CopyAction);
    drop->accept();
    return true;
  }

  // The drop: decode and place at the scene point under the cursor (one command).
  QString error;
  auto element = elementFromJson(drop->mimeData()->data(kElementMimeType), &error);
  if (!element) {
    Q_EMIT message(tr("cannot place the dropped element: %1").arg(error));
    drop->ignore();
    return true;
  }
  try {
    view_->placeElement(*element, view_->mapToScene(drop->pos()));
    drop->setDropAction(Qt::CopyAction);
    drop->accept();
  } catch (const std::exception& e) {
    Q_EMIT message(QString::fromStdString(e.what()));
    drop->ignore();
  }
  return true;
}

}  // namespace ergon::editor
