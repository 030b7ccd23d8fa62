#include "canvas/link_points.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "canvas/bond_item.h"
#include "canvas/canvas_style.h"
#include "canvas/connection_item.h"
#include "canvas/signal_item.h"

namespace ergon::editor {

LinkRef linkOf(const QGraphicsItem* item) {
  if (item == nullptr) return {};
  if (item->type() == BondItem::Type)
    return {LinkRef::Kind::Bond, static_cast<const BondItem*>(item)->index()};
  if (item->type() == SignalItem::Type)
    return {LinkRef::Kind::Signal, static_cast<const SignalItem*>(item)->index()};
  if (item->type() == ConnectionItem::Type)
    return {LinkRef::Kind::Connection, static_cast<const ConnectionItem*>(item)->index()};
  return {};
}

const std::vector<QPointF>* drawnLine(const QGraphicsItem* item) {
  if (item == nullptr) return nullptr;
  if (item->type() == BondItem::Type) return &static_cast<const BondItem*>(item)->line();
  if (item->type() == SignalItem::Type) return &static_cast<const SignalItem*>(item)->line();
  if (item->type() == ConnectionItem::Type)
    return &static_cast<const ConnectionItem*>(item)->line();
  return nullptr;
}

const std::vector<QPointF>* drawnRoute(const QGraphicsItem* item) {
  if (item == nullptr) return nullptr;
  if (item->type() == BondItem::Type) return &static_cast<const BondItem*>(item)->route();
  if (item->type() == SignalItem::Type) return &static_cast<const SignalItem*>(item)->route();
  if (item->type() == ConnectionItem::Type)
    return &static_cast<const ConnectionItem*>(item)->route();
  return nullptr;
}

const std::vector<model::Point>* linkPoints(const model::Component& component, LinkRef link) {
  if (!link.valid()) return nullptr;
  auto i = static_cast<size_t>(link.index);
  if (link.kind == LinkRef::Kind::Bond)
    return i < component.bonds.size() ? &component.bonds[i].points : nullptr;
  if (link.kind == LinkRef::Kind::Connection)
    return i < component.connections.size() ? &component.connections[i].points : nullptr;
  return i < component.signals.size() ? &component.signals[i].points : nullptr;
}

std::unique_ptr<edit::Command> setLinkPoints(const edit::ComponentPath& path, LinkRef link,
                                             std::vector<model::Point> points) {
  if (link.kind == LinkRef::Kind::Bond)
    return edit::setBondPoints(path, link.index, std::move(points));
  if (link.kind == LinkRef::Kind::Connection)
    return edit::setConnectionPoints(path, link.index, std::move(points));
  return edit::setSignalPoints(path, link.index, std::move(points));
}

int bendHandleAt(const std::vector<QPointF>& line, QPointF scenePos) {
  // The nearest bend point whose square handle (with a little margin) holds the mouse.
  const double reach = kBendHandleSize / 2 + 1.5;
  int best = -1;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i + 1 < line.size(); ++i) {
    QPointF d = line[i] - scenePos;
    if (std::abs(d.x()) > reach || std::abs(d.y()) > reach) continue;
    double distance = d.x() * d.x() + d.y() * d.y();
    if (distance < bestDistance) {
      bestDistance = distance;
      best = static_cast<int>(i) - 1;
    }
  }
  return best;
}

int segmentNear(const std::vector<QPointF>& line, QPointF scenePos, QPointF* onSegment) {
  // Project the mouse on each segment and keep the closest foot.
  int best = -1;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    QPointF a = line[i], ab = line[i + 1] - a;
    double length2 = ab.x() * ab.x() + ab.y() * ab.y();
    double t = 0.0;
    if (length2 > 1e-12) {
      QPointF ap = scenePos - a;
      t = std::clamp((ap.x() * ab.x() + ap.y() * ab.y()) / length2, 0.0, 1.0);
    }
    QPointF foot = a + ab * t;
    QPointF d = scenePos - foot;
    double distance = d.x() * d.x() + d.y() * d.y();
    if (distance < bestDistance) {
      bestDistance = distance;
      best = static_cast<int>(i);
      *onSegment = foot;
    }
  }
  return best;
}

int bendsBefore(const std::vector<QPointF>& line, const std::vector<QPointF>& route, int segment) {
  // Walk the route's vertices up to the segment's start, passing each bend point as it comes.
  size_t next = 1;  // the next bend point of `line` to meet
  for (size_t r = 0; r <= static_cast<size_t>(std::max(segment, 0)) && r < route.size(); ++r) {
    if (next + 1 >= line.size()) break;
    const QPointF d = route[r] - line[next];
    if (std::abs(d.x()) < 1e-6 && std::abs(d.y()) < 1e-6) ++next;
  }
  return static_cast<int>(next) - 1;
}

}  // namespace ergon::editor
