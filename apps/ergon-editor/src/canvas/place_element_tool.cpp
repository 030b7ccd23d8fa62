#include "canvas/place_element_tool.h"

namespace ergon::editor {

void PlaceElementTool::press(QGraphicsSceneMouseEvent& event) {
  if (event.button() == Qt::LeftButton) context_.placePrototype(event.scenePos());
}

}  // namespace ergon::editor
