#pragma once
// Bend points of bonds, signal links and connections: which link a canvas item shows, its points in
// the document, the one command that sets them, and where on its drawn line the mouse is (a bend
// handle, a segment).

#include <QPointF>
#include <memory>
#include <vector>

#include "ergon/edit/commands.h"
#include "ergon/model/document.h"

class QGraphicsItem;

namespace ergon::editor {

/// A bond, a signal link or a connection between bundles of the edited component, by index.
struct LinkRef {
  enum class Kind { Bond, Signal, Connection };
  Kind kind = Kind::Bond;
  int index = -1;
  bool valid() const { return index >= 0; }
};

/// The link `item` draws (invalid when it is no BondItem, SignalItem or ConnectionItem).
LinkRef linkOf(const QGraphicsItem* item);
/// The line `item` draws (nullptr when it is no link item).
const std::vector<QPointF>* drawnLine(const QGraphicsItem* item);
/// The polyline `item` draws: its line, or the orthogonal route through it (nullptr when it
/// is no link item).
const std::vector<QPointF>* drawnRoute(const QGraphicsItem* item);
/// The document's bend points of `link` (nullptr when it does not exist).
const std::vector<model::Point>* linkPoints(const model::Component& component, LinkRef link);
/// The command giving `link` the bend points `points`.
std::unique_ptr<edit::Command> setLinkPoints(const edit::ComponentPath& path, LinkRef link,
                                             std::vector<model::Point> points);

/// Index of the bend point whose handle is at `scenePos` on a drawn line (its ends, then the
/// bend points, then its other end); -1 when none.
int bendHandleAt(const std::vector<QPointF>& line, QPointF scenePos);
/// The segment of a drawn line nearest to `scenePos` (a bend point inserted there gets this
/// index); `onSegment` receives the nearest point on it. -1 for a line without segments.
int segmentNear(const std::vector<QPointF>& line, QPointF scenePos, QPointF* onSegment);

/// How many bend points of `line` (ends and bend points) come before segment `segment` of
/// `route`, a polyline through them that has each bend point as a vertex: the index a bend
/// point inserted on that segment gets.
int bendsBefore(const std::vector<QPointF>& line, const std::vector<QPointF>& route, int segment);

inline model::Point toPoint(QPointF p) {
  return {p.x(), p.y()};
}

}  // namespace ergon::editor
