#pragma once
// The common part of the canvas's line items (signal links, connections between bundles): an
// item that refers to its document object by index, draws a path through its ends and bend
// points, and is picked within a band around that path.

#include <QGraphicsItem>
#include <QPainterPath>
#include <vector>

namespace ergon::editor {

class LineItem : public QGraphicsItem {
 public:
  int index() const { return index_; }
  /// The line in scene coordinates: one end, the bend points, the other end; `route` is the
  /// polyline drawn from the one end to the other through the bend points (an orthogonal
  /// route), empty to draw `points` themselves.
  void setLine(std::vector<QPointF> points, std::vector<QPointF> route = {});
  const std::vector<QPointF>& line() const { return points_; }
  /// The drawn polyline (line() itself unless a route was given).
  const std::vector<QPointF>& route() const { return route_.empty() ? points_ : route_; }

  QRectF boundingRect() const override { return bounds_; }
  QPainterPath shape() const override { return pick_; }

 protected:
  /// `index` into the component's list; `width` [scene units] of the drawn line beyond a
  /// hairline (its hit area and bounds grow by it); `z` its stacking order.
  LineItem(int index, double width, double z);
  /// Lays out what is drawn through `points` (at least two): the stroked path (by default the
  /// polyline) and filled areas that belong to the hit area too (an arrowhead).
  virtual void layout(const std::vector<QPointF>& points, QPainterPath* stroked,
                      QPainterPath* filled);
  /// The stroked path of the last layout.
  const QPainterPath& path() const { return line_; }

 private:
  int index_;
  double width_;
  std::vector<QPointF> points_;
  std::vector<QPointF> route_;
  QPainterPath line_;
  QPainterPath pick_;
  QRectF bounds_;
};

}  // namespace ergon::editor
