#pragma once
// The Select tool: click to select (Ctrl or Shift toggles), drag selected elements (one
// moveElements command per drag, snapped to the grid), drag on empty space for a rubber-band
// selection, double-click an instance to open its component. On selected bonds and signal
// links: drag a bend handle, double-click a handle to remove its point, double-click the line
// of an already selected link to add one.

#include <QGraphicsRectItem>
#include <vector>

#include "canvas/bend_point_edit.h"
#include "canvas/tool.h"

namespace ergon::editor {

class SelectTool : public Tool {
 public:
  explicit SelectTool(ToolContext& context) : Tool(context), bends_(context) {}
  ~SelectTool() override;

  void press(QGraphicsSceneMouseEvent& event) override;
  void move(QGraphicsSceneMouseEvent& event) override;
  void release(QGraphicsSceneMouseEvent& event) override;
  void doubleClick(QGraphicsSceneMouseEvent& event) override;
  void cancel() override;

 private:
  enum class State { Idle, Pressed, Dragging, Banding, HandlePressed, HandleDragging };
  void dragTo(QPointF scenePos);

  State state_ = State::Idle;
  QPointF pressPos_;                    ///< scene position of the press
  QPoint pressScreenPos_;
  std::vector<std::string> dragIds_;    ///< the elements a drag moves
  std::string anchorId_;                ///< the element under the mouse; it snaps to the grid
  QPointF anchorStart_;                 ///< its position when the drag started
  QPointF moved_;                       ///< offset applied so far in this drag
  long dragId_ = 0;
  bool hitWasSelected_ = false;         ///< the item pressed was selected before the press
  QGraphicsRectItem* band_ = nullptr;   ///< rubber band (a temporary scene item)
  BendPointEdit bends_;                 ///< the bend handle being dragged
};

}  // namespace ergon::editor
