#pragma once
// The graphics item of one signal link, by index into the component's signals: a thin
// polyline through its bend points with a full arrowhead at the destination; when selected,
// square handles at its bend points.

#include <QGraphicsItem>
#include <QPainterPath>
#include <QPolygonF>
#include <vector>

namespace ergon::editor {

class SignalItem : public QGraphicsItem {
 public:
  enum { Type = UserType + 3 };
  explicit SignalItem(int index);

  int index() const { return index_; }
  /// The drawn line in scene coordinates: source end, bend points, destination end.
  void setLine(std::vector<QPointF> points);
  const std::vector<QPointF>& line() const { return points_; }
  /// The filled arrowhead at the destination (its first point is the tip).
  const QPolygonF& arrowhead() const { return head_; }

  int type() const override { return Type; }
  QRectF boundingRect() const override;
  QPainterPath shape() const override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  int index_;
  std::vector<QPointF> points_;
  QPainterPath line_;
  QPolygonF head_;
  QPainterPath pick_;
  QRectF bounds_;
};

}  // namespace ergon::editor
