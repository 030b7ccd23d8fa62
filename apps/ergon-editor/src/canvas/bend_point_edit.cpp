#include "canvas/bend_point_edit.h"

#include <QGraphicsItem>

#include "canvas/diagram_scene.h"

namespace ergon::editor {

bool BendPointEdit::handleAt(QPointF scenePos, LinkRef* link, std::vector<model::Point>* points,
                             int* bend) const {
  // Only selected links show handles; their drawn line must match the document's points.
  DiagramScene& scene = context_.scene();
  const model::Component* c = scene.component();
  if (c == nullptr) return false;
  for (QGraphicsItem* item : scene.selectedItems()) {
    LinkRef ref = linkOf(item);
    const std::vector<model::Point>* stored = linkPoints(*c, ref);
    const std::vector<QPointF>* line = drawnLine(item);
    if (stored == nullptr || line == nullptr || line->size() != stored->size() + 2) continue;
    int at = bendHandleAt(*line, scenePos);
    if (at < 0) continue;
    *link = ref;
    *points = *stored;
    *bend = at;
    return true;
  }
  return false;
}

bool BendPointEdit::grab(QPointF scenePos) {
  cancel();
  LinkRef link;
  int bend = -1;
  if (!handleAt(scenePos, &link, &before_, &bend)) return false;
  link_ = link;
  bend_ = bend;
  after_ = before_;
  const model::Point& p = before_[static_cast<size_t>(bend)];
  offset_ = QPointF(p.x, p.y) - scenePos;
  return true;
}

void BendPointEdit::dragTo(QPointF scenePos) {
  // The point keeps its offset from the mouse and lands on the grid when snapping is on.
  if (!holding()) return;
  after_[static_cast<size_t>(bend_)] = toPoint(context_.snapped(scenePos + offset_));
  context_.scene().previewLinkPoints(link_, after_);
}

void BendPointEdit::drop(QPointF scenePos) {
  if (!holding()) return;
  dragTo(scenePos);
  LinkRef link = link_;
  std::vector<model::Point> points = std::move(after_);
  bool moved = points != before_;
  cancel();
  if (moved) setPoints(link, std::move(points));
}

void BendPointEdit::cancel() {
  if (holding()) context_.scene().redrawLink(link_);
  link_ = LinkRef();
  bend_ = -1;
  before_.clear();
  after_.clear();
}

bool BendPointEdit::doubleClick(QPointF scenePos, bool mayInsert) {
  cancel();

  // On a handle: that bend point goes.
  LinkRef link;
  std::vector<model::Point> points;
  int bend = -1;
  if (handleAt(scenePos, &link, &points, &bend)) {
    points.erase(points.begin() + bend);
    setPoints(link, std::move(points));
    return true;
  }

  // On a selected link's line: a new bend point at the nearest place of its nearest segment.
  if (!mayInsert) return false;
  DiagramScene& scene = context_.scene();
  const model::Component* c = scene.component();
  QGraphicsItem* hit = scene.pickAt(scenePos);
  link = linkOf(hit);
  const std::vector<model::Point>* stored = c ? linkPoints(*c, link) : nullptr;
  const std::vector<QPointF>* line = drawnLine(hit);
  const std::vector<QPointF>* route = drawnRoute(hit);
  if (!hit || !hit->isSelected() || stored == nullptr || line == nullptr || route == nullptr ||
      line->size() != stored->size() + 2)
    return false;
  // On the drawn polyline (an orthogonal route has more corners than bend points): the new
  // point goes after the bend points the route passes before that segment.
  QPointF foot;
  int segment = segmentNear(*route, scenePos, &foot);
  if (segment < 0) return false;
  points = *stored;
  points.insert(points.begin() + bendsBefore(*line, *route, segment), toPoint(foot));
  setPoints(link, std::move(points));
  return true;
}

void BendPointEdit::setPoints(LinkRef link, std::vector<model::Point> points) {
  if (!context_.run(setLinkPoints(context_.path(), link, std::move(points))))
    context_.scene().redrawLink(link);
}

}  // namespace ergon::editor
