#pragma once
// The graphics item of one connection between two bundle ports (model::Connection), by index
// into the component's connections: one thick line, drawn as a cable (a dark band with a light
// core) through its bend points, so that it reads apart from bonds and signal links; its
// tooltip names the two ends and the members it joins.

#include <QGraphicsItem>
#include <QPainterPath>
#include <vector>

namespace ergon::editor {

class ConnectionItem : public QGraphicsItem {
 public:
  enum { Type = UserType + 5 };
  explicit ConnectionItem(int index);

  int index() const { return index_; }
  /// The drawn line in scene coordinates: one end, bend points, the other end.
  void setLine(std::vector<QPointF> points);
  const std::vector<QPointF>& line() const { return points_; }

  int type() const override { return Type; }
  QRectF boundingRect() const override;
  QPainterPath shape() const override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  int index_;
  std::vector<QPointF> points_;
  QPainterPath line_;
  QPainterPath pick_;
  QRectF bounds_;
};

}  // namespace ergon::editor
