#pragma once
// Editing the bend points of the selected bonds, signal links and connections, for the Select
// tool: drag a handle to move its point (drawn as a preview during the drag, snapped to the
// grid, one command at release), double-click a handle to remove its point, double-click the
// line elsewhere to insert one there. The document stays the only holder of the points.

#include <QPointF>
#include <vector>

#include "canvas/link_points.h"
#include "canvas/tool.h"

namespace ergon::editor {

class BendPointEdit {
 public:
  explicit BendPointEdit(ToolContext& context) : context_(context) {}

  /// A press at `scenePos`: true when it took hold of a selected link's bend handle.
  bool grab(QPointF scenePos);
  bool holding() const { return link_.valid(); }
  /// Moves the held point with the mouse (a preview: the document is unchanged).
  void dragTo(QPointF scenePos);
  /// Ends the drag at `scenePos` with one command when the point moved.
  void drop(QPointF scenePos);
  /// Lets go of the handle; the link is drawn from the document again.
  void cancel();
  /// A double-click at `scenePos`: removes the bend point of a selected link there, or
  /// (when `mayInsert`: the link was selected before the double-click) inserts one where it
  /// is on a selected link's line; true when it did either.
  bool doubleClick(QPointF scenePos, bool mayInsert);

 private:
  /// The selected link with a bend handle at `scenePos`, its document points and the
  /// point's index; false when there is none.
  bool handleAt(QPointF scenePos, LinkRef* link, std::vector<model::Point>* points,
                int* bend) const;
  /// Runs the command giving `link` `points`; on failure redraws it from the document.
  void setPoints(LinkRef link, std::vector<model::Point> points);

  ToolContext& context_;
  LinkRef link_;                      ///< the link whose point is held (invalid: none)
  int bend_ = -1;                     ///< index of the held point
  std::vector<model::Point> before_;  ///< the link's points when the handle was pressed
  std::vector<model::Point> after_;   ///< its points as the drag has made them
  QPointF offset_;                    ///< from the mouse to the point when pressed
};

}  // namespace ergon::editor
