#pragma once
// The PlaceElement tool: each left click places the view's element prototype there
// (snapped), one addElement command per click.

#include "canvas/tool.h"

namespace ergon::editor {

class PlaceElementTool : public Tool {
 public:
  using Tool::Tool;
  void press(QGraphicsSceneMouseEvent& event) override;
  Qt::CursorShape cursor() const override { return Qt::CrossCursor; }
};

}  // namespace ergon::editor
