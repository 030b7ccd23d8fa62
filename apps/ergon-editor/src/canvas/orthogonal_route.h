#pragma once
// Orthogonal (Manhattan) routes for the canvas lines: a polyline of horizontal and vertical
// segments from one port to another that leaves and enters each port perpendicular to its
// side, passes through the user's bend points in order and goes round element boxes where a
// small visibility grid finds a way (scene units, y down).

#include <QPointF>
#include <QRectF>
#include <vector>

namespace ergon::editor {

/// One end of a route: where it is and the outward normal of the side it sits on (one of
/// (±1, 0), (0, ±1)); the route leaves (or enters) along that normal.
struct RouteEnd {
  QPointF point;
  QPointF normal;
};

/// The route from `from` through `bends` to `to`: its first point is from.point, its last
/// to.point, every bend point is one of its vertices, every segment is horizontal or
/// vertical, the first leaves along from.normal and the last arrives against to.normal.
/// Between two consecutive points the route keeps out of the `obstacles` (element boxes)
/// where it can; where it cannot (a point inside a box, no way round) it takes a simple
/// L- or Z-shaped path instead.
std::vector<QPointF> orthogonalRoute(const RouteEnd& from, const RouteEnd& to,
                                     const std::vector<QPointF>& bends,
                                     const std::vector<QRectF>& obstacles);

/// The axis direction nearest to `v` ((1, 0) for a zero vector).
QPointF nearestAxis(QPointF v);

/// True when every segment of `line` is horizontal or vertical (to `tolerance`).
bool isOrthogonal(const std::vector<QPointF>& line, double tolerance = 1e-9);

}  // namespace ergon::editor
