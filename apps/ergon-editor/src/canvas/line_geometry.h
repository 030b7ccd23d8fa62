#pragma once
// Small plane-geometry helpers for the canvas lines (scene units, y down).

#include <QLineF>
#include <QPointF>

namespace ergon::editor {

/// Unit vector from `a` to `b` ((1, 0) when they coincide).
QPointF unitVector(QPointF a, QPointF b);
/// `v` turned a quarter turn counter-clockwise on screen: (x, y) -> (y, -x).
QPointF leftNormal(QPointF v);
/// Snaps `p` to the nearest grid point of spacing `step`.
QPointF snapToGrid(QPointF p, double step);

}  // namespace ergon::editor
