#include "canvas/line_geometry.h"

#include <cmath>

namespace ergon::editor {

QPointF unitVector(QPointF a, QPointF b) {
  QPointF d = b - a;
  double n = std::hypot(d.x(), d.y());
  if (n < 1e-12) return QPointF(1.0, 0.0);
  return d / n;
}

QPointF leftNormal(QPointF v) { return QPointF(v.y(), -v.x()); }

QPointF snapToGrid(QPointF p, double step) {
  return QPointF(std::round(p.x() / step) * step, std::round(p.y() / step) * step);
}

}  // namespace ergon::editor
