#pragma once
// The Select tool: click to select (Ctrl or Shift toggles), drag selected elements (one
// moveElements command per drag, snapped to the grid), drag on empty space for a rubber-band
// selection, double-click an instance to open its component.

#include <QGraphicsRectItem>
#include <vector>

#include "canvas/tool.h"

namespace ergon::editor {

class SelectTool : public Tool {
 public:
  using Tool::Tool;
  ~SelectTool() override;

  void press(QGraphicsSceneMouseEvent& event) override;
  void move(QGraphicsSceneMouseEvent& event) override;
  void release(QGraphicsSceneMouseEvent& event) override;
  void doubleClick(QGraphicsSceneMouseEvent& event) override;
  void cancel() override;

 private:
  enum class State { Idle, Pressed, Dragging, Banding };
  void dragTo(QPointF scenePos);

  State state_ = State::Idle;
  QPointF pressPos_;                    ///< scene position of the press
  QPoint pressScreenPos_;
  std::vector<std::string> dragIds_;    ///< the elements a drag moves
  std::string anchorId_;                ///< the element under the mouse; it snaps to the grid
  QPointF anchorStart_;                 ///< its position when the drag started
  QPointF moved_;                       ///< offset applied so far in this drag
  long dragId_ = 0;
  QGraphicsRectItem* band_ = nullptr;   ///< rubber band (a temporary scene item)
};

}  // namespace ergon::editor
