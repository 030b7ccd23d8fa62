#include "canvas/line_item.h"

#include <QPainterPathStroker>

#include "canvas/canvas_style.h"

namespace ergon::editor {

LineItem::LineItem(int index, double width, double z) : index_(index), width_(width) {
  setFlag(ItemIsSelectable);
  setZValue(z);
}

void LineItem::setLine(std::vector<QPointF> points, std::vector<QPointF> route) {
  // The drawn paths, then a band of the pick width (plus the line's own) around them.
  if (points == points_ && route == route_) return;
  prepareGeometryChange();
  points_ = std::move(points);
  route_ = std::move(route);
  line_ = QPainterPath();
  QPainterPath filled;
  if (this->route().size() >= 2) layout(this->route(), &line_, &filled);
  const double band = kPickWidth + width_;
  QPainterPathStroker stroker;
  stroker.setWidth(band);
  pick_ = stroker.createStroke(line_);
  pick_.addPath(filled);
  bounds_ = line_.boundingRect().united(filled.boundingRect()).adjusted(-band, -band, band, band);
  update();
}

void LineItem::layout(const std::vector<QPointF>& points, QPainterPath* stroked, QPainterPath*) {
  // The polyline through every point.
  stroked->moveTo(points.front());
  for (size_t i = 1; i < points.size(); ++i)
    stroked->lineTo(points[i]);
}

}  // namespace ergon::editor
