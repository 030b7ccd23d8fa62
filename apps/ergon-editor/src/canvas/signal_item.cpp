#include "canvas/signal_item.h"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include "canvas/bend_handles.h"
#include "canvas/canvas_style.h"
#include "canvas/line_geometry.h"

namespace ergon::editor {

SignalItem::SignalItem(int index) : LineItem(index, 0.0, 0.5) {}  // under the blocks it passes

void SignalItem::layout(const std::vector<QPointF>& points, QPainterPath* stroked,
                        QPainterPath* filled) {
  // The polyline ends at the base of the arrowhead; the head is a filled triangle.
  QPointF tip = points.back();
  QPointF u = unitVector(points[points.size() - 2], tip);
  QPointF base = tip - u * kSignalArrowLength;
  QPointF n = leftNormal(u) * (kSignalArrowLength * 0.4);
  head_.clear();
  head_ << tip << base + n << base - n;
  stroked->moveTo(points.front());
  for (size_t i = 1; i + 1 < points.size(); ++i)
    stroked->lineTo(points[i]);
  stroked->lineTo(base);
  filled->addPolygon(head_);
}

void SignalItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
  const bool selected = option->state & QStyle::State_Selected;
  QColor color = selected ? kSelectionColor : kSignalColor;
  painter->setPen(QPen(color, selected ? 1.8 : 1.0));
  painter->setBrush(Qt::NoBrush);
  painter->drawPath(path());
  painter->setBrush(color);
  painter->drawPolygon(head_);

  // A selected link shows its bend points as handles.
  if (selected) paintBendHandles(*painter, line());
}

}  // namespace ergon::editor
