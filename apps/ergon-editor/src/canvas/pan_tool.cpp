#include "canvas/pan_tool.h"

#include <QGraphicsView>
#include <QScrollBar>

namespace ergon::editor {

void PanTool::press(QGraphicsSceneMouseEvent& event) {
  panning_ = true;
  last_ = event.screenPos();
  context_.graphicsView().viewport()->setCursor(Qt::ClosedHandCursor);
}

void PanTool::move(QGraphicsSceneMouseEvent& event) {
  // Scroll by the mouse's movement in pixels (screen positions do not move with the scene).
  if (!panning_) return;
  QPoint d = event.screenPos() - last_;
  last_ = event.screenPos();
  QGraphicsView& view = context_.graphicsView();
  view.horizontalScrollBar()->setValue(view.horizontalScrollBar()->value() - d.x());
  view.verticalScrollBar()->setValue(view.verticalScrollBar()->value() - d.y());
}

void PanTool::release(QGraphicsSceneMouseEvent&) {
  panning_ = false;
  context_.resetCursor();
}

}  // namespace ergon::editor
