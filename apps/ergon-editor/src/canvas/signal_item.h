#pragma once
// The graphics item of one signal link, by index into the component's signals: a thin
// polyline through its bend points with a full arrowhead at the destination; when selected,
// square handles at its bend points.

#include <QPolygonF>

#include "canvas/line_item.h"

namespace ergon::editor {

class SignalItem : public LineItem {
 public:
  enum { Type = UserType + 3 };
  explicit SignalItem(int index);

  /// The filled arrowhead at the destination (its first point is the tip).
  const QPolygonF& arrowhead() const { return head_; }

  int type() const override { return Type; }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 protected:
  void layout(const std::vector<QPointF>& points, QPainterPath* stroked,
              QPainterPath* filled) override;

 private:
  QPolygonF head_;
};

}  // namespace ergon::editor
