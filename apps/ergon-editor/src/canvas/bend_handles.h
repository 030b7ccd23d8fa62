#pragma once
// The small square handles a selected bond or signal link shows at its bend points.

#include <QPainter>
#include <vector>

namespace ergon::editor {

/// Draws a handle at each bend point of a drawn line (all its points but the two ends).
void paintBendHandles(QPainter& painter, const std::vector<QPointF>& line);

}  // namespace ergon::editor
