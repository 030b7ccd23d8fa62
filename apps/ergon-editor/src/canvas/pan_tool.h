#pragma once
// The Pan tool (also the middle mouse button in every tool): dragging scrolls the view.

#include <QPoint>

#include "canvas/tool.h"

namespace ergon::editor {

class PanTool : public Tool {
 public:
  using Tool::Tool;
  void press(QGraphicsSceneMouseEvent& event) override;
  void move(QGraphicsSceneMouseEvent& event) override;
  void release(QGraphicsSceneMouseEvent& event) override;
  void cancel() override { panning_ = false; }
  Qt::CursorShape cursor() const override { return Qt::OpenHandCursor; }

 private:
  bool panning_ = false;
  QPoint last_;   ///< screen position of the last event [pixels]
};

}  // namespace ergon::editor
