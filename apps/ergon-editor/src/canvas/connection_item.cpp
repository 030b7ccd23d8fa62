#include "canvas/connection_item.h"

#include <QPainter>
#include <QPainterPathStroker>
#include <QStyleOptionGraphicsItem>

#include "canvas/bend_handles.h"
#include "canvas/canvas_style.h"

namespace ergon::editor {

namespace {
constexpr double kCableWidth = 4.0;  ///< [scene units] the dark band
constexpr double kCoreWidth = 1.4;   ///< the light core inside it
}  // namespace

ConnectionItem::ConnectionItem(int index) : index_(index) {
  setFlag(ItemIsSelectable);
  setZValue(0.4);  // under the elements, like bonds and links
}

void ConnectionItem::setLine(std::vector<QPointF> points) {
  if (points == points_) return;
  prepareGeometryChange();
  points_ = std::move(points);
  line_ = QPainterPath();
  if (points_.size() >= 2) {
    line_.moveTo(points_.front());
    for (size_t i = 1; i < points_.size(); ++i)
      line_.lineTo(points_[i]);
  }
  QPainterPathStroker stroker;
  stroker.setWidth(kPickWidth + kCableWidth);
  pick_ = stroker.createStroke(line_);
  const double margin = kPickWidth + kCableWidth;
  bounds_ = line_.boundingRect().adjusted(-margin, -margin, margin, margin);
  update();
}

QRectF ConnectionItem::boundingRect() const {
  return bounds_;
}

QPainterPath ConnectionItem::shape() const {
  return pick_;
}

void ConnectionItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
  const bool selected = option->state & QStyle::State_Selected;
  painter->setBrush(Qt::NoBrush);
  painter->setPen(QPen(selected ? kSelectionColor : kInkColor, kCableWidth, Qt::SolidLine,
                       Qt::RoundCap, Qt::RoundJoin));
  painter->drawPath(line_);
  painter->setPen(QPen(Qt::white, kCoreWidth));
  painter->drawPath(line_);
  if (selected) paintBendHandles(*painter, points_);
}

}  // namespace ergon::editor
