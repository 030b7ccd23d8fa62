#include "canvas/signal_item.h"

#include <QPainter>
#include <QPainterPathStroker>
#include <QStyleOptionGraphicsItem>

#include "canvas/bend_handles.h"
#include "canvas/canvas_style.h"
#include "canvas/line_geometry.h"

namespace ergon::editor {

SignalItem::SignalItem(int index) : index_(index) {
  setFlag(ItemIsSelectable);
  setZValue(0.5);  // under the blocks a link may pass
}

void SignalItem::setLine(std::vector<QPointF> points) {
  if (points == points_) return;
  prepareGeometryChange();
  points_ = std::move(points);

  // The polyline ends at the base of the arrowhead; the head is a filled triangle.
  line_ = QPainterPath();
  head_.clear();
  if (points_.size() >= 2) {
    QPointF tip = points_.back();
    QPointF u = unitVector(points_[points_.size() - 2], tip);
    QPointF base = tip - u * kSignalArrowLength;
    QPointF n = leftNormal(u) * (kSignalArrowLength * 0.4);
    head_ << tip << base + n << base - n;
    line_.moveTo(points_.front());
    for (size_t i = 1; i + 1 < points_.size(); ++i) line_.lineTo(points_[i]);
    line_.lineTo(base);
  }
  QPainterPathStroker stroker;
  stroker.setWidth(kPickWidth);
  pick_ = stroker.createStroke(line_);
  pick_.addPolygon(head_);
  bounds_ = line_.boundingRect().united(head_.boundingRect())
                .adjusted(-kPickWidth, -kPickWidth, kPickWidth, kPickWidth);
  update();
}

QRectF SignalItem::boundingRect() const { return bounds_; }

QPainterPath SignalItem::shape() const { return pick_; }

void SignalItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
  const bool selected = option->state & QStyle::State_Selected;
  QColor color = selected ? kSelectionColor : kSignalColor;
  painter->setPen(QPen(color, selected ? 1.8 : 1.0));
  painter->setBrush(Qt::NoBrush);
  painter->drawPath(line_);
  painter->setBrush(color);
  painter->drawPolygon(head_);

  // A selected link shows its bend points as handles.
  if (selected) paintBendHandles(*painter, points_);
}

}  // namespace ergon::editor
