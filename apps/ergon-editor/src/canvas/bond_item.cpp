#include "canvas/bond_item.h"

#include <QPainter>
#include <QPainterPathStroker>
#include <QStyleOptionGraphicsItem>

#include "canvas/bend_handles.h"
#include "canvas/line_geometry.h"

namespace ergon::editor {

BondItem::BondItem(int index) : index_(index) {
  setFlag(ItemIsSelectable);
  setZValue(2.0);  // above the symbols: strokes at instance ports stay visible
}

void BondItem::setLine(std::vector<QPointF> points, std::vector<QPointF> route) {
  if (points == points_ && route == route_) return;
  prepareGeometryChange();
  points_ = std::move(points);
  route_ = std::move(route);
  rebuildPaths();
  update();
}

void BondItem::setDecoration(const BondDecoration& decoration) {
  bool geometry = decoration.stroke != decoration_.stroke;
  if (geometry) prepareGeometryChange();
  decoration_ = decoration;
  if (geometry) rebuildPaths();
  update();
}

QPointF BondItem::halfArrowTip() const {
  return route().empty() ? QPointF() : route().back();
}

QPointF BondItem::halfArrowBarb() const {
  // The barb goes back along the last segment and off to its left (on screen).
  const std::vector<QPointF>& drawn = route();
  if (drawn.size() < 2) return halfArrowTip();
  QPointF tip = drawn.back();
  QPointF u = unitVector(drawn[drawn.size() - 2], tip);
  return tip - u * kHalfArrowLength + leftNormal(u) * (kHalfArrowLength * 0.6);
}

QLineF BondItem::causalStroke() const {
  // Across the bond at the end that receives the effort.
  const std::vector<QPointF>& drawn = route();
  if (drawn.size() < 2 || decoration_.stroke == BondDecoration::Stroke::None) return {};
  bool atTo = decoration_.stroke == BondDecoration::Stroke::AtTo;
  QPointF end = atTo ? drawn.back() : drawn.front();
  QPointF next = atTo ? drawn[drawn.size() - 2] : drawn[1];
  QPointF n = leftNormal(unitVector(next, end)) * (kCausalStrokeLength / 2);
  return QLineF(end - n, end + n);
}

void BondItem::rebuildPaths() {
  // The polyline, the marks at its ends, and a wider outline to pick it with the mouse.
  line_ = QPainterPath();
  marks_ = QPainterPath();
  const std::vector<QPointF>& drawn = route();
  if (drawn.size() >= 2) {
    line_.moveTo(drawn.front());
    for (size_t i = 1; i < drawn.size(); ++i)
      line_.lineTo(drawn[i]);
    marks_.moveTo(halfArrowTip());
    marks_.lineTo(halfArrowBarb());
    QLineF stroke = causalStroke();
    if (!stroke.isNull()) {
      marks_.moveTo(stroke.p1());
      marks_.lineTo(stroke.p2());
    }
  }
  QPainterPathStroker stroker;
  stroker.setWidth(kPickWidth);
  pick_ = stroker.createStroke(line_);
  QPainterPath all = line_;
  all.addPath(marks_);
  bounds_ = all.boundingRect().adjusted(-kPickWidth, -kPickWidth, kPickWidth, kPickWidth);
}

QRectF BondItem::boundingRect() const {
  return bounds_;
}

QPainterPath BondItem::shape() const {
  return pick_;
}

void BondItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
  const bool selected = option->state & QStyle::State_Selected;
  QColor color = selected ? kSelectionColor : decoration_.color;
  painter->setPen(QPen(color, selected || decoration_.finding ? 2.0 : 1.2, Qt::SolidLine,
                       Qt::RoundCap, Qt::RoundJoin));
  painter->setBrush(Qt::NoBrush);
  painter->drawPath(line_);
  painter->drawPath(marks_);

  // A selected bond shows its bend points as handles.
  if (selected) paintBendHandles(*painter, points_);
}

}  // namespace ergon::editor
