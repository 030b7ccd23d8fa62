#pragma once
// The graphics item of one power bond, by index into the component's bonds: a polyline
// through the bend points with a half-arrow at the `to` end (power positive from `from` to
// `to`) and, when causality is known, a causal stroke across the end receiving the effort;
// when selected, square handles at its bend points.

#include <QGraphicsItem>
#include <QPainterPath>
#include <vector>

#include "canvas/bond_decoration.h"

namespace ergon::editor {

class BondItem : public QGraphicsItem {
 public:
  enum { Type = UserType + 2 };
  explicit BondItem(int index);

  int index() const { return index_; }
  /// The line in scene coordinates: the `from` end, the bend points, the `to` end; `route`
  /// is the polyline drawn through them (an orthogonal route), empty to draw `points`.
  void setLine(std::vector<QPointF> points, std::vector<QPointF> route = {});
  const std::vector<QPointF>& line() const { return points_; }
  /// The drawn polyline (line() itself unless a route was given); the half-arrow and the
  /// causal stroke sit on its end segments.
  const std::vector<QPointF>& route() const { return route_.empty() ? points_ : route_; }
  void setDecoration(const BondDecoration& decoration);
  const BondDecoration& decoration() const { return decoration_; }

  /// Tip of the half-arrow (the `to` end) and the free end of its barb.
  QPointF halfArrowTip() const;
  QPointF halfArrowBarb() const;
  /// The causal stroke (empty line when there is none).
  QLineF causalStroke() const;

  int type() const override { return Type; }
  QRectF boundingRect() const override;
  QPainterPath shape() const override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  void rebuildPaths();

  int index_;
  std::vector<QPointF> points_;
  std::vector<QPointF> route_;
  BondDecoration decoration_;
  QPainterPath line_;   ///< the polyline
  QPainterPath marks_;  ///< half-arrow and stroke
  QPainterPath pick_;   ///< hit area
  QRectF bounds_;
};

}  // namespace ergon::editor
